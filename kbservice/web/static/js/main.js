// The worker interface: log in, choose a batch, follow the session. Plain ES modules, no
// build step; the page talks to the service's API with the session cookie.

import { api, get, onUnauthorized, post } from "./api.js";
import { unlockAudio } from "./audio.js";
import { fill, h } from "./dom.js";
import { header } from "./header.js";
import { SessionView } from "./session_view.js";

const ACTIVE = new Set(["planning", "running", "stopping"]);
const TOAST_MS = 4000;

/** What every screen shares: who is logged in, their preferences, the station, lookups. */
class App {
  constructor(root) {
    this.root = root;
    this.me = null;
    this.profile = null;
    this.station = null;
    this.functions = new Map();
    this.screen = null;
    this.listeners = new Set();
  }

  get prefs() {
    return this.profile?.preferences || {
      handedness: "right", instruction_detail: "extended", language: "en", audio: true,
      text_size: "normal", robot_information: "standard",
    };
  }

  /** Return a function's details (cached; GET /api/functions/{id}). */
  fn(id) {
    if (!id) return Promise.resolve(null);
    if (!this.functions.has(id)) {
      const pending = get(`/api/functions/${encodeURIComponent(id)}`).catch(() => {
        this.functions.delete(id);
        return null;
      });
      this.functions.set(id, pending);
    }
    return this.functions.get(id);
  }

  /** Show the preferences on the page: side of the big buttons and the text size. */
  applyPrefs() {
    const prefs = this.prefs;
    document.documentElement.dataset.hand = prefs.handedness === "left" ? "left" : "right";
    document.documentElement.dataset.textSize = prefs.text_size || "normal";
    for (const listener of this.listeners) listener(prefs);
  }

  onPrefs(listener) {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  async savePrefs(change) {
    const workerId = this.me?.worker?.id;
    if (!workerId) return;
    const answer = await api("PATCH", `/api/workers/${encodeURIComponent(workerId)}/preferences`,
      change);
    this.profile = { ...this.profile, preferences: answer.preferences || answer };
    this.applyPrefs();
  }

  toast(message, kind = "info") {
    const box = document.getElementById("toasts");
    const el = h("div", { class: `toast ${kind}`, role: kind === "error" ? "alert" : "status" },
      message);
    box.append(el);
    setTimeout(() => el.remove(), TOAST_MS);
  }

  announce(message) {
    fill(document.getElementById("announcer"), message);
  }

  show(screen) {
    if (this.screen && this.screen.close) this.screen.close();
    this.screen = screen;
    fill(this.root, screen.el);
    if (screen.start) screen.start();
  }

  async boot() {
    onUnauthorized(() => this.showLogin("Your session has ended; please log in again."));
    try {
      this.me = await get("/api/me", { quiet401: true });
    } catch (error) {
      if (error.status === 401) {
        this.showLogin();
        return;
      }
      fill(this.root, h("p", { class: "notice error" }, error.detail, " ", error.hint));
      return;
    }
    if (this.me.password_change_required) {
      // the one-time password is needed to replace it: ask for it again
      this.showLogin("Log in with your one-time password to choose your own.");
      return;
    }
    await this.home();
  }

  showPasswordChange(username, current) {
    this.show(passwordScreen(this, username, current));
  }

  async home() {
    const workerId = this.me.worker?.id;
    this.profile = workerId ? await get(`/api/workers/${encodeURIComponent(workerId)}`) : null;
    this.applyPrefs();
    if (!this.station) this.station = await get("/api/station");
    const sessions = await get("/api/sessions");
    const active = sessions.find((x) => ACTIVE.has(x.status) &&
      (!workerId || x.worker.id === workerId));
    if (active) this.showSession(active.id);
    else this.showGoals(sessions);
  }

  showLogin(message = "") {
    this.me = null;
    this.show(loginScreen(this, message));
  }

  showGoals(sessions = []) {
    this.show(goalScreen(this, sessions));
  }

  showSession(id) {
    this.show(new SessionView(this, id));
  }

  async logout() {
    try {
      await post("/api/auth/logout", {}, { quiet401: true });
    } catch {
      // logged out already
    }
    this.showLogin();
  }
}

function loginScreen(app, message) {
  const error = h("p", { class: "form-error", role: "alert" }, message);
  const user = h("input", { id: "username", name: "username", autocomplete: "username",
    required: true, autocapitalize: "none" });
  const password = h("input", { id: "password", name: "password", type: "password",
    autocomplete: "current-password", required: true });
  const form = h("form", { class: "login card", "aria-labelledby": "login-title",
    onsubmit: async (event) => {
      event.preventDefault();
      unlockAudio();
      fill(error);
      try {
        await post("/api/auth/login", { username: user.value.trim(), password: password.value },
          { quiet401: true });
        app.me = await get("/api/me");
        if (app.me.password_change_required) {
          app.showPasswordChange(user.value.trim(), password.value);
          return;
        }
        await app.home();
      } catch (e) {
        fill(error, e.detail || "Login failed", e.hint ? ` (${e.hint})` : "");
      }
    } },
  h("h1", { id: "login-title" }, "soho-cell"),
  h("p", {}, "Log in to see your tasks."),
  h("label", { for: "username" }, "User name"), user,
  h("label", { for: "password" }, "Password"), password,
  error,
  h("button", { class: "primary big", type: "submit" }, "Log in"));
  return { el: h("main", { class: "center" }, form), start: () => user.focus() };
}

function passwordScreen(app, username, current) {
  const error = h("p", { class: "form-error", role: "alert" });
  const fresh = h("input", { id: "new-password", name: "new-password", type: "password",
    autocomplete: "new-password", required: true, minlength: 10 });
  const again = h("input", { id: "repeat-password", name: "repeat-password", type: "password",
    autocomplete: "new-password", required: true });
  const form = h("form", { class: "login card", "aria-labelledby": "password-title",
    onsubmit: async (event) => {
      event.preventDefault();
      fill(error);
      if (fresh.value !== again.value) {
        fill(error, "The two passwords differ; type the same one twice.");
        again.focus();
        return;
      }
      try {
        await post("/api/auth/password", { current_password: current,
          new_password: fresh.value }, { quiet401: true });
        // a password change ends every session: log in again with the new one
        await post("/api/auth/login", { username, password: fresh.value }, { quiet401: true });
        app.me = await get("/api/me");
        await app.home();
      } catch (e) {
        fill(error, e.detail || "The password could not be changed", e.hint ? ` (${e.hint})` : "");
      }
    } },
  h("h1", { id: "password-title" }, "Choose your password"),
  h("p", {}, `Hello ${username}: you logged in with a one-time password. Choose your own ` +
    "(at least 10 characters; a few unrelated words work well)."),
  h("label", { for: "new-password" }, "New password"), fresh,
  h("label", { for: "repeat-password" }, "New password again"), again,
  error,
  h("button", { class: "primary big", type: "submit" }, "Save and continue"),
  h("button", { class: "link", type: "button", onclick: () => app.logout() }, "Log out"));
  return { el: h("main", { class: "center" }, form), start: () => fresh.focus() };
}

function goalScreen(app, sessions) {
  const list = h("div", { class: "goals", "aria-live": "polite" }, h("p", {}, "Loading goals…"));
  const startButton = h("button", { class: "primary big", type: "button", disabled: true },
    "Start");
  const counts = new Map();
  const total = () => [...counts.values()].reduce((a, b) => a + b, 0);
  const refreshStart = () => {
    const n = total();
    startButton.disabled = n === 0 || !app.me.worker;
    fill(startButton, n ? `Start ${n} pallet${n > 1 ? "s" : ""}` : "Choose pallets");
  };
  startButton.addEventListener("click", async () => {
    unlockAudio();
    const goals = [...counts].filter(([, n]) => n > 0).map(([goal, count]) => ({ goal, count }));
    startButton.disabled = true;
    try {
      const session = await post("/api/sessions", { worker: app.me.worker.id, goals });
      app.showSession(session.id);
    } catch (e) {
      app.toast(`${e.detail}${e.hint ? ` (${e.hint})` : ""}`, "error");
      refreshStart();
    }
  });
  let poll = null;
  const el = h("div", { class: "screen" },
    header(app),
    h("main", { class: "goal-screen" },
      h("h1", {}, "Choose the batch"),
      h("p", {}, "Pallet types you can work on; how many of each."),
      list,
      h("div", { class: "actions-row" }, startButton),
      followList(app, sessions)));
  async function load() {
    const goals = await get("/api/goals");
    const workerId = app.me.worker?.id;
    const usable = [];
    for (const goal of goals) {
      if (!workerId) {
        usable.push(goal);
        continue;
      }
      const fns = await get(`/api/agents/${encodeURIComponent(workerId)}/functions?goal=${
        encodeURIComponent(goal.id)}`).catch(() => []);
      if ((fns.functions || fns).length) usable.push(goal);
    }
    fill(list, usable.length ? usable.map((goal) => goalCard(goal, counts, refreshStart))
      : h("p", {}, "There is no goal you can take part in."));
    refreshStart();
  }
  return {
    el,
    start() {
      load().catch((e) => app.toast(e.detail, "error"));
      // Another device of the same worker may start the session: join it.
      poll = setInterval(async () => {
        const now = await get("/api/sessions").catch(() => []);
        const active = now.find((x) => ACTIVE.has(x.status) &&
          (!app.me.worker || x.worker.id === app.me.worker.id));
        if (active && app.me.worker) app.showSession(active.id);
      }, 1500);
    },
    close() {
      clearInterval(poll);
    },
  };
}

function goalCard(goal, counts, changed) {
  const key = goal.label || goal.id;
  counts.set(key, 0);
  const id = `count-${goal.id}`;
  const input = h("input", { id, type: "number", min: 0, max: 50, value: 0, inputmode: "numeric",
    class: "count", "data-goal": key,
    oninput: () => {
      const n = Math.max(0, Math.min(50, parseInt(input.value || "0", 10) || 0));
      counts.set(key, n);
      changed();
    } });
  const step = (d) => () => {
    input.value = String(Math.max(0, Math.min(50, (parseInt(input.value, 10) || 0) + d)));
    input.dispatchEvent(new Event("input"));
  };
  return h("section", { class: "card goal", "data-goal": key },
    h("h2", {}, h("label", { for: id }, goal.label ? `Pallet ${goal.label}` : goal.name)),
    h("p", { class: "muted" }, goal.name),
    h("div", { class: "stepper" },
      h("button", { type: "button", class: "step", "aria-label": `one ${goal.label} fewer`,
        onclick: step(-1) }, "−"),
      input,
      h("button", { type: "button", class: "step", "aria-label": `one ${goal.label} more`,
        onclick: step(1) }, "+")));
}

function followList(app, sessions) {
  const active = sessions.filter((x) => ACTIVE.has(x.status));
  if (!active.length || app.me.worker) return null;
  return h("section", { class: "card" }, h("h2", {}, "Running sessions"),
    h("ul", {}, active.map((x) => h("li", {}, `${x.worker.name}: ${x.status} `,
      h("button", { type: "button", onclick: () => app.showSession(x.id) }, "Follow")))));
}

const app = new App(document.getElementById("app"));
window.soho = app; // for the browser console (diagnostics)
app.boot();
