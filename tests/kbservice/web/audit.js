// Run in a page by test_personalization: the controls smaller than 48 px and the texts
// under 4.5:1 contrast (WCAG relative luminance) against their effective background.
() => {
  const rgb = (s) => (s.match(/[\d.]+/g) || []).map(Number);
  const lum = ([r, g, b]) => {
    const f = (c) => { c /= 255; return c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4; };
    return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
  };
  const background = (el) => {
    for (let e = el; e; e = e.parentElement) {
      const c = rgb(getComputedStyle(e).backgroundColor);
      if (c.length === 3 || (c.length === 4 && c[3] > 0.5)) return c.slice(0, 3);
    }
    return [255, 255, 255];
  };
  const visible = (el) => {
    const r = el.getBoundingClientRect();
    return r.width > 0 && r.height > 0 && getComputedStyle(el).visibility !== 'hidden';
  };
  const small = [];
  for (const el of document.querySelectorAll('button, select, input:not([type=radio]):not([type=checkbox]), textarea')) {
    if (!visible(el)) continue;
    const r = el.getBoundingClientRect();
    if (r.height < 48 || r.width < 48) small.push(`${el.tagName} ${el.textContent.trim()} ${r.width}x${r.height}`);
  }
  const weak = [];
  for (const el of document.querySelectorAll('body *')) {
    if (!visible(el) || el.closest('svg') || el.matches(':disabled, :disabled *')) continue;
    const own = [...el.childNodes].some((n) => n.nodeType === 3 && n.textContent.trim());
    if (!own) continue;
    const style = getComputedStyle(el);
    const fg = lum(rgb(style.color).slice(0, 3));
    const bg = lum(background(el));
    const ratio = (Math.max(fg, bg) + 0.05) / (Math.min(fg, bg) + 0.05);
    if (ratio < 4.5) weak.push(`${el.tagName}.${el.className} "${el.textContent.trim().slice(0, 30)}" ${ratio.toFixed(2)}`);
  }
  return { small, weak };
}
