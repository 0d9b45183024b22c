// The customization panel: the worker's preferences, stored in the profile through the API
// (PATCH /api/workers/{id}/preferences) and applied at once on this device.

import { h } from "./dom.js";

const LANGUAGE_NAMES = { en: "English", it: "Italiano", de: "Deutsch", fr: "Français",
  es: "Español" };

function radios(name, legend, options, current, onChange) {
  return h("fieldset", { class: "choice", "data-pref": name },
    h("legend", {}, legend),
    options.map(([value, label]) => {
      const id = `pref-${name}-${value}`;
      return h("label", { for: id, class: "option" },
        h("input", { id, type: "radio", name, value, checked: current === value,
          onchange: () => onChange({ [name]: value }) }),
        h("span", {}, label));
    }));
}

/** Open the customization panel; `languages`: the languages instructions exist in. */
export function settingsDialog(app, { languages }) {
  if (!app.me?.worker) {
    app.toast("Only a worker has preferences to change", "info");
    return;
  }
  const prefs = app.prefs;
  const status = h("p", { class: "save-status", role: "status", "aria-live": "polite" });
  const save = async (change) => {
    status.textContent = "Saving…";
    try {
      await app.savePrefs(change);
      status.textContent = "Saved to your profile";
    } catch (error) {
      status.textContent = `Not saved: ${error.detail}`;
    }
  };
  const langs = [...new Set([...languages, prefs.language])];
  const label = (code) => `${LANGUAGE_NAMES[code] || code}${languages.includes(code) ? ""
    : " (no instructions yet: English is shown)"}`;
  const audio = h("input", { id: "pref-audio", type: "checkbox", checked: prefs.audio,
    onchange: () => save({ audio: audio.checked }) });
  const language = h("select", { id: "pref-language", onchange: () => save({ language:
    language.value }) }, langs.map((code) => h("option", { value: code, selected:
    code === prefs.language }, label(code))));
  const dialog = h("dialog", { class: "settings-dialog", "aria-labelledby": "settings-title" },
    h("h2", { id: "settings-title" }, "Settings"),
    radios("instruction_detail", "Instructions", [["plain", "One line"],
      ["extended", "Every step"]], prefs.instruction_detail, save),
    radios("handedness", "Big buttons on the", [["left", "Left (left-handed)"],
      ["right", "Right (right-handed)"]], prefs.handedness, save),
    radios("robot_information", "Robot information", [["minimal", "Status only"],
      ["standard", "Status, tasks, path"], ["detailed", "Everything"]],
    prefs.robot_information, save),
    radios("text_size", "Text size", [["small", "Small"], ["normal", "Normal"],
      ["large", "Large"], ["x-large", "Extra large"]], prefs.text_size, save),
    h("div", { class: "field" }, h("label", { for: "pref-audio", class: "option" }, audio,
      h("span", {}, "Beep when the robot starts moving"))),
    h("div", { class: "field" }, h("label", { for: "pref-language" }, "Language of the instructions"),
      language),
    status,
    h("div", { class: "dialog-buttons" },
      h("button", { type: "button", class: "primary", onclick: () => dialog.close() }, "Close")));
  dialog.addEventListener("close", () => dialog.remove());
  document.body.append(dialog);
  dialog.showModal();
}
