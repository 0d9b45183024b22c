// The bar on top of every screen after login: who is logged in, extra items, log out.

import { h } from "./dom.js";

/** Return the top bar: the brand, the worker's name, `extra` elements, a Log out button. */
export function header(app, ...extra) {
  const name = app.me?.worker?.name || app.me?.username || "";
  return h("header", { class: "topbar" },
    h("span", { class: "brand" }, "soho-cell"),
    h("span", { class: "who", "data-testid": "who" }, name),
    ...extra,
    h("button", { class: "quiet", type: "button", onclick: () => app.logout() }, "Log out"));
}
