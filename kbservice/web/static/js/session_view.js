// The session screen: the worker's current task with its instructions and the big buttons,
// the robot's status and planned path on the station's top view, what comes next, the live
// Gantt. Every device following the session renders the same event stream.

import { get, post } from "./api.js";
import { cuesPlayed, playRobotCue, unlockAudio } from "./audio.js";
import { fill, h, localName, seconds } from "./dom.js";
import { gantt } from "./gantt.js";
import { header } from "./header.js";
import { SessionModel } from "./model.js";
import { EventStream } from "./stream.js";
import { placeLabel, topView } from "./topview.js";
import { settingsDialog } from "./settings.js";
import { VoiceCommands, voiceSupported } from "./voice.js";

const UPCOMING_SHOWN = 6;
const ROBOT_ONLY = new Set(["robot_status", "task_progress", "trajectory_planned"]);
/** Below this speed override the robot is shown as slowed down for the worker's safety. */
const FULL_SPEED = 0.99;
const STATUS_TEXT = {
  planning: "Planning…",
  running: "Running",
  stopping: "Stopping…",
  finished: "Finished",
  stopped: "Stopped",
  failed: "Failed",
  interrupted: "Interrupted",
};

/** Return the instruction in `language` (else English, else the first) of a function. */
export function pickInstruction(fn, language) {
  const list = fn?.instructions || [];
  return list.find((i) => i.language === language) || list.find((i) => i.language === "en")
    || list[0] || null;
}

function isTyping(target) {
  return target instanceof HTMLElement &&
    (target.isContentEditable || ["INPUT", "SELECT", "TEXTAREA"].includes(target.tagName));
}

export class SessionView {
  constructor(app, sessionId) {
    this.app = app;
    this.id = sessionId;
    this.model = new SessionModel(sessionId);
    this.stream = new EventStream(sessionId, {
      onEvent: (event) => this.onEvent(event),
      onState: (state) => this.onConnection(state),
    });
    this.refreshing = false;
    this.dirty = false;
    this.pending = new Set();
    this.keys = {};
    this.voice = null;
    this.showSteps = false;
    this.durations = new Map();
    this.build();
  }

  // --- skeleton -----------------------------------------------------------------------------
  build() {
    const app = this.app;
    this.connection = h("span", { class: "chip connection", "data-connection": "connecting",
      role: "status" }, "Connecting…");
    this.statusChip = h("span", { class: "chip status", "data-testid": "session-status" }, "…");
    this.stopButton = h("button", { type: "button", class: "quiet", onclick: () => this.stop() },
      "Stop session");
    this.settingsButton = h("button", { type: "button", class: "quiet", "aria-keyshortcuts": "O",
      onclick: () => this.openSettings() }, "Settings");
    this.taskPanel = h("section", { class: "card task-panel", "aria-labelledby": "task-title",
      "aria-live": "polite" });
    this.robotPanel = h("section", { class: "card robot-panel", "aria-label": "Robot" });
    this.topPanel = h("figure", { class: "card top-panel" });
    this.upcomingPanel = h("section", { class: "card upcoming-panel",
      "aria-label": "Remaining tasks" });
    this.ganttPanel = h("figure", { class: "card gantt-panel" });
    this.endBanner = h("div", { class: "end-banner", hidden: true });
    this.doneButton = h("button", { type: "button", class: "big done", "data-action": "done",
      "aria-keyshortcuts": "D", onclick: () => this.complete() },
    h("span", {}, "Task completed"), h("kbd", {}, "D"));
    this.startButton = h("button", { type: "button", class: "big start", "data-action": "start",
      "aria-keyshortcuts": "S", onclick: () => this.startTask() },
    h("span", {}, "Start task"), h("kbd", {}, "S"));
    this.problemButton = h("button", { type: "button", class: "big problem",
      "data-action": "problem", "aria-keyshortcuts": "P", onclick: () => this.openProblem() },
    h("span", {}, "Problem"), h("kbd", {}, "P"));
    this.voiceButton = voiceSupported()
      ? h("button", { type: "button", class: "voice", "aria-pressed": "false",
        onclick: () => this.toggleVoice() }, "Voice commands")
      : null;
    this.actions = h("nav", { class: "actions", "aria-label": "Task actions" },
      this.doneButton, this.startButton, this.problemButton, this.voiceButton);
    this.el = h("div", { class: "screen session" },
      header(app, this.statusChip, this.connection, this.stopButton, this.settingsButton),
      this.endBanner,
      h("main", { class: "workspace" },
        this.actions, this.taskPanel, this.robotPanel, this.topPanel, this.upcomingPanel),
      this.ganttPanel);
  }

  start() {
    this.unsubscribe = this.app.onPrefs(() => this.render(true));
    this.keyHandler = (event) => this.onKey(event);
    document.addEventListener("keydown", this.keyHandler);
    this.clockTimer = setInterval(() => this.renderGantt(), 1000);
    this.refresh();
    this.stream.start();
  }

  close() {
    this.stream.stop();
    document.removeEventListener("keydown", this.keyHandler);
    clearInterval(this.clockTimer);
    if (this.unsubscribe) this.unsubscribe();
    if (this.voice) this.voice.stop();
  }

  // --- data ---------------------------------------------------------------------------------
  onEvent(event) {
    const { cue } = this.model.apply(event);
    if (cue && this.app.prefs.audio) {
      playRobotCue();
      document.body.dataset.cues = String(cuesPlayed());
    }
    document.body.dataset.lastSeq = String(event.seq);
    this.render();
    // The robot's own reports change nothing in the session's tasks: no need to ask again.
    if (!ROBOT_ONLY.has(event.kind)) this.refresh();
  }

  onConnection(state) {
    const text = { connecting: "Connecting…", live: "Live", reconnecting: "Reconnecting…",
      ended: "Ended", refused: "No access" }[state] || state;
    this.connection.dataset.connection = state;
    fill(this.connection, text);
    if (state === "live" && this.stream.reconnects) this.refresh();
  }

  /** Fetch the session's detail; while one is in flight, one more follows it. */
  async refresh() {
    if (this.refreshing) {
      this.dirty = true;
      return;
    }
    this.refreshing = true;
    try {
      do {
        this.dirty = false;
        const detail = await get(`/api/sessions/${encodeURIComponent(this.id)}`);
        this.model.setDetail(this.#withoutClosed(detail));
        this.render();
        this.#loadFunctions(detail);
      } while (this.dirty);
    } catch (error) {
      if (error.status !== 401) this.app.toast(error.detail, "error");
    } finally {
      this.refreshing = false;
    }
  }

  // A detail fetched just before an event was applied may still list a task that ended.
  // Its upcoming tasks may still list a token just dispatched.
  #withoutClosed(detail) {
    const done = this.model.done;
    const current = detail.current.filter((t) => !done.has(t.id));
    const version = detail.plan_version;
    const dispatched = new Set([...this.model.dispatched.values()]
      .filter((d) => d.plan_version === version).map((d) => d.token));
    return { ...detail, current, upcoming: detail.upcoming.filter((u) => !dispatched.has(u.token)) };
  }

  #loadFunctions(detail) {
    for (const t of [...detail.current, ...detail.upcoming]) this.fnSync(t.function?.id);
  }

  // --- whose task ---------------------------------------------------------------------------
  mine(task) {
    if (!task.human) return false;
    const me = this.app.me?.worker;
    return !me || task.agent?.iri === me.iri || task.agent?.id === me.id;
  }

  myTask() {
    const detail = this.model.detail;
    if (!detail) return null;
    return detail.current.find((t) => this.mine(t) && !this.model.done.has(t.id)) || null;
  }

  // --- actions ------------------------------------------------------------------------------
  async startTask() {
    unlockAudio();
    const task = this.myTask();
    if (!task || task.status !== "requested" || this.pending.has(task.id)) return;
    this.pending.add(task.id);
    try {
      await post(`/api/tasks/${encodeURIComponent(task.id)}/started`);
    } catch (error) {
      this.#reportError(error);
    } finally {
      this.pending.delete(task.id);
      this.refresh();
    }
  }

  async complete() {
    unlockAudio();
    const task = this.myTask();
    if (!task || this.pending.has(task.id)) return;
    this.pending.add(task.id);
    this.render(true);
    try {
      if (task.status === "requested") {
        await post(`/api/tasks/${encodeURIComponent(task.id)}/started`);
      }
      const answer = await post(`/api/tasks/${encodeURIComponent(task.id)}/completed`, {});
      if (answer.accepted) {
        this.app.announce("Task completed");
      } else {
        // Another device confirmed it first: it counts once, nothing is wrong.
        this.app.toast("Already confirmed on another device", "info");
      }
      this.model.done.add(task.id);
    } catch (error) {
      if (error.code === "session-ended" && this.model.done.has(task.id)) {
        // The other device's confirmation was the session's last: it ended meanwhile.
        this.app.toast("Already confirmed on another device", "info");
      } else {
        this.#reportError(error);
      }
    } finally {
      this.pending.delete(task.id);
      this.render(true);
      this.refresh();
    }
  }

  async fail(task, { reason, cannotDo }) {
    try {
      const answer = await post(`/api/tasks/${encodeURIComponent(task.id)}/failed`,
        { reason, cannot_do: cannotDo });
      this.app.toast(answer.accepted ? (cannotDo ? "Reported: the plan is changed for you"
        : "Reported: the task will be asked again") : "Already reported on another device",
      "info");
    } catch (error) {
      this.#reportError(error);
    } finally {
      this.refresh();
    }
  }

  #reportError(error) {
    if (error.code === "task-withdrawn") {
      this.app.toast("The plan changed: this task was withdrawn", "info");
    } else if (error.code === "session-ended") {
      this.app.toast("The session has ended", "info");
    } else {
      this.app.toast(`${error.detail}${error.hint ? ` (${error.hint})` : ""}`, "error");
    }
  }

  async stop() {
    if (!window.confirm("Stop the session? The robot halts first.")) return;
    try {
      await post(`/api/sessions/${encodeURIComponent(this.id)}/stop`);
    } catch (error) {
      this.#reportError(error);
    }
    this.refresh();
  }

  openProblem() {
    const task = this.myTask();
    if (!task) return;
    const reason = h("textarea", { id: "problem-reason", rows: 2, maxlength: 500,
      placeholder: "What happened? (optional)" });
    const dialog = h("dialog", { class: "problem-dialog", "aria-labelledby": "problem-title" });
    const choose = (cannotDo) => () => {
      dialog.close();
      this.fail(task, { reason: reason.value.trim() || (cannotDo ? "cannot do it" : "mistake"),
        cannotDo });
    };
    dialog.append(
      h("h2", { id: "problem-title" }, "Problem with this task"),
      h("label", { for: "problem-reason" }, "Reason"), reason,
      h("div", { class: "dialog-buttons" },
        h("button", { type: "button", class: "big", "data-choice": "redo", onclick: choose(false) },
          "I made a mistake: ask again"),
        h("button", { type: "button", class: "big problem", "data-choice": "cannot",
          onclick: choose(true) }, "I cannot do it: give it to someone else"),
        h("button", { type: "button", class: "quiet", onclick: () => dialog.close() }, "Cancel")));
    dialog.addEventListener("close", () => dialog.remove());
    document.body.append(dialog);
    dialog.showModal();
    reason.focus();
  }

  openSettings() {
    settingsDialog(this.app, { languages: this.#languages() });
  }

  #languages() {
    const found = new Set(["en"]);
    for (const entry of this.resolvedFunctions()) {
      for (const i of entry.instructions || []) found.add(i.language);
    }
    return [...found];
  }

  toggleVoice() {
    if (this.voice) {
      this.voice.stop();
      this.voice = null;
      return;
    }
    this.voice = new VoiceCommands({
      language: this.app.prefs.language,
      onCommand: (command) => {
        if (command === "done") this.complete();
        else if (command === "start") this.startTask();
        else if (command === "problem") this.openProblem();
      },
      onState: (state) => {
        if (!this.voiceButton) return;
        this.voiceButton.setAttribute("aria-pressed", String(state === "listening"));
        if (state === "unavailable") {
          this.voiceButton.hidden = true; // degrade silently: the buttons still work
          this.voice = null;
        }
      },
    });
    this.voice.start();
  }

  onKey(event) {
    if (event.ctrlKey || event.metaKey || event.altKey) return;
    if (document.querySelector("dialog[open]") || isTyping(event.target)) return;
    const key = event.key.toLowerCase();
    const action = { d: () => this.complete(), s: () => this.startTask(),
      p: () => this.openProblem(), o: () => this.openSettings() }[key];
    if (action) {
      event.preventDefault();
      action();
    }
  }

  // --- rendering ----------------------------------------------------------------------------
  /** Return every function detail fetched so far (resolved). */
  resolvedFunctions() {
    return [...(this.resolved || new Map()).values()];
  }

  fnSync(id) {
    if (!id) return null;
    if (!this.resolved) this.resolved = new Map();
    if (this.resolved.has(id)) return this.resolved.get(id);
    this.app.fn(id).then((fn) => {
      if (fn && !this.resolved.has(id)) {
        this.resolved.set(id, fn);
        this.durations.set(id, fn.duration_s);
        this.render();
      }
    });
    return null;
  }

  render(force = false) {
    if (force) this.signatures = {};
    const detail = this.model.detail;
    fill(this.statusChip, detail ? `${STATUS_TEXT[detail.status] || detail.status} · plan v${
      this.model.planVersion}` : "…");
    this.renderTask();
    this.renderRobot();
    this.renderTop();
    this.renderUpcoming();
    this.renderGantt();
    this.renderEnd();
  }

  #changed(part, value) {
    this.signatures = this.signatures || {};
    const key = JSON.stringify(value);
    if (this.signatures[part] === key) return false;
    this.signatures[part] = key;
    return true;
  }

  renderTask() {
    const task = this.myTask();
    const prefs = this.app.prefs;
    const fn = task ? this.fnSync(task.function?.id) : null;
    const busy = task ? this.pending.has(task.id) : false;
    this.doneButton.disabled = !task || busy;
    this.problemButton.disabled = !task || busy;
    this.startButton.hidden = !task || task.status !== "requested";
    this.startButton.disabled = busy;
    const signature = [task?.id, task?.status, Boolean(fn), prefs.instruction_detail,
      prefs.language, this.showSteps, this.model.ended, this.nextForMe()?.token];
    if (!this.#changed("task", signature)) return;
    this.taskPanel.dataset.taskId = task ? task.id : "";
    if (!task) {
      const next = this.nextForMe();
      const nextFn = next ? this.fnSync(next.function?.id) : null;
      fill(this.taskPanel,
        h("h2", { id: "task-title" }, this.model.ended ? "No more tasks" : "No task for you now"),
        this.model.ended ? h("p", {}, "The session has ended.")
          : h("p", { class: "muted" }, next
            ? `Next for you: ${nextFn?.description || next.value}`
            : "Wait for the next task; the robot may be working."));
      return;
    }
    const instruction = pickInstruction(fn, prefs.language);
    const extended = prefs.instruction_detail === "extended";
    const steps = instruction?.extended || [];
    const where = fn ? placeText(fn, this.app.station) : "";
    const stepsList = h("ol", { class: "steps", "data-testid": "steps" },
      steps.map((step) => h("li", {}, step)));
    let body;
    if (!instruction) {
      body = h("p", { class: "instruction" }, fn?.description || task.value);
    } else if (extended || this.showSteps) {
      body = [h("p", { class: "instruction plain" }, instruction.plain), stepsList];
    } else {
      body = [h("p", { class: "instruction plain" }, instruction.plain),
        steps.length ? h("button", { type: "button", class: "link", "aria-expanded": "false",
          onclick: () => {
            this.showSteps = true;
            this.renderTask();
          } }, `Show all ${steps.length} steps`) : null];
    }
    this.showSteps = this.showSteps && task.id === this.stepsFor;
    this.stepsFor = task.id;
    fill(this.taskPanel,
      h("p", { class: "eyebrow" }, "Your task ",
        h("code", { class: "task-id", "data-testid": "task-id" }, task.value),
        h("span", { class: `badge ${task.status}` }, task.status === "started" ? "in progress"
          : "to do")),
      h("h2", { id: "task-title", class: "task-name" }, fn?.description || task.value),
      where ? h("p", { class: "where" }, where) : null,
      h("div", { class: "instructions", "data-detail": extended || this.showSteps ? "extended"
        : "plain", lang: instruction?.language || "en" }, body),
      h("p", { class: "muted" }, `About ${seconds(task.expected_s)}`));
  }

  nextForMe() {
    const detail = this.model.detail;
    if (!detail) return null;
    return detail.upcoming.find((u) => this.mine(u)) || null;
  }

  renderRobot() {
    const prefs = this.app.prefs;
    const level = prefs.robot_information || "standard";
    const activity = this.model.robotActivity();
    const robot = this.model.robot;
    const detail = this.model.detail;
    const openId = this.model.robotTask();
    const open = detail?.current.find((t) => t.id === openId) ||
      (openId ? this.model.dispatched.get(openId) : null);
    const openFnId = open?.function?.id || localName(open?.function || "");
    const openFn = openFnId ? this.fnSync(openFnId) : null;
    const next = detail?.upcoming.find((u) => !u.human);
    const nextFn = next ? this.fnSync(next.function?.id) : null;
    const place = robot.location ? placeLabel(this.app.station.locations
      .find((l) => l.iri === robot.location)) : "";
    const speed = Math.round((robot.speed ?? 1) * 100);
    const signature = [level, activity, place, speed, robot.step, openId, Boolean(openFn),
      next?.token, Boolean(nextFn)];
    if (!this.#changed("robot", signature)) return;
    const text = {
      idle: "Idle",
      busy: "Preparing its motion",
      moving: place ? `Moving to ${place}` : "Moving",
      working: place ? `Working at ${place}` : "Working",
      stopped: "Stopped by safety: you are close",
      halted: "Halted",
    }[activity] || activity;
    this.robotPanel.dataset.activity = activity;
    fill(this.robotPanel,
      h("h2", {}, "Robot"),
      h("p", { class: `robot-status ${activity}`, "data-testid": "robot-status",
        role: "status" }, text),
      activity === "moving" && robot.speed < FULL_SPEED
        ? h("p", { class: "slowed" }, "Slowed down for safety (someone is near)") : null,
      level === "minimal" ? null : h("div", { class: "speed", "data-testid": "speed" },
        h("span", {}, "Speed "),
        h("span", { class: "meter", role: "meter", "aria-valuemin": 0, "aria-valuemax": 100,
          "aria-valuenow": speed, "aria-label": "speed override" },
        h("span", { class: "meter-fill", style: null, "data-speed": speed })),
        h("strong", {}, `${speed} %`)),
      level === "minimal" ? null : h("dl", { class: "robot-tasks" },
        h("dt", {}, "Now"), h("dd", {}, open ? openFn?.description || open.value : "–"),
        h("dt", {}, "Next"), h("dd", {}, next ? nextFn?.description || next.value : "–")),
      level === "detailed" && robot.step ? h("p", { class: "muted" }, `Step: ${robot.step}`)
        : null);
    // The CSP forbids inline styles in markup, not through the CSSOM.
    const fillBar = this.robotPanel.querySelector(".meter-fill");
    if (fillBar) fillBar.style.width = `${speed}%`;
  }

  renderTop() {
    const task = this.myTask();
    const fn = task ? this.fnSync(task.function?.id) : null;
    const highlight = fn ? [fn.location, fn.start_location, fn.end_location]
      .filter(Boolean).map((l) => l.iri) : [];
    const level = this.app.prefs.robot_information || "standard";
    const trajectory = level === "minimal" ? null : this.model.trajectory;
    const activity = this.model.robotActivity();
    const robotAt = ["working", "stopped", "moving"].includes(activity)
      ? this.model.robot.location : null;
    const signature = [highlight, robotAt, trajectory?.task, activity === "moving"];
    if (!this.#changed("top", signature) || !this.app.station) return;
    fill(this.topPanel,
      topView(this.app.station, { highlight, robotAt, path: trajectory?.points,
        moving: activity === "moving" }),
      h("figcaption", {},
        h("span", { class: "key here" }, "your task"),
        h("span", { class: "key robot-here" }, "robot"),
        trajectory ? h("span", { class: "key trajectory" }, "robot's planned path") : null));
  }

  renderUpcoming() {
    const detail = this.model.detail;
    if (!detail) return;
    const now = this.model.clock() ?? 0;
    const items = detail.upcoming.slice(0, UPCOMING_SHOWN);
    const signature = [items.map((u) => [u.token, Boolean(this.fnSync(u.function?.id))]),
      detail.upcoming.length];
    if (!this.#changed("upcoming", signature)) return;
    fill(this.upcomingPanel,
      h("h2", {}, `Remaining tasks (${detail.upcoming.length})`),
      items.length ? h("ol", { class: "upcoming" }, items.map((u) => {
        const fn = this.fnSync(u.function?.id);
        return h("li", { class: u.human ? "human" : "robot" },
          h("span", { class: "who-tag" }, u.human ? "You" : "Robot"),
          h("span", {}, fn?.description || u.value),
          h("span", { class: "muted" }, u.start_s > now ? ` in ${seconds(u.start_s - now)}` : ""));
      })) : h("p", { class: "muted" }, "Nothing left after the current tasks."));
  }

  renderGantt() {
    const detail = this.model.detail;
    if (!detail) return;
    const names = { worker: detail.worker?.name || "Worker", robot: "Robot" };
    const now = this.model.clock();
    fill(this.ganttPanel,
      h("figcaption", {}, h("h2", {}, "Plan"),
        h("span", { class: "muted" }, `version ${this.model.planVersion}`,
          this.model.replans ? `, ${this.model.replans} replan${this.model.replans > 1 ? "s" : ""}`
            : ""),
        detail.plan_id ? h("a", { href: `/api/plans/${encodeURIComponent(detail.plan_id)}/gantt.svg`,
          target: "_blank", rel: "noopener" }, "planner's chart") : null),
      gantt(detail, { durations: this.durations, now, names }));
  }

  renderEnd() {
    const detail = this.model.detail;
    const ended = detail && !["planning", "running", "stopping"].includes(detail.status);
    this.endBanner.hidden = !ended;
    this.stopButton.hidden = Boolean(ended);
    if (!ended || !this.#changed("end", [detail.status, detail.tasks_completed])) return;
    const human = detail.executed.filter((t) => t.human && t.status === "completed").length;
    fill(this.endBanner,
      h("p", { "data-testid": "session-end" }, `Session ${STATUS_TEXT[detail.status] || detail.status
      }`.trim(), detail.reason ? `: ${detail.reason}` : "", ` · ${human} of your tasks done`),
      h("button", { type: "button", class: "primary", onclick: () => this.app.showGoals() },
        "New batch"));
  }
}

/** Return where a function happens ("At P2", "From P0 to P2"). */
export function placeText(fn, station) {
  const label = (ref) => {
    if (!ref) return "";
    const loc = station?.locations.find((l) => l.iri === ref.iri);
    return loc ? placeLabel(loc) : ref.name;
  };
  if (fn.start_location && fn.end_location) {
    return `From ${label(fn.start_location)} to ${label(fn.end_location)}`;
  }
  if (fn.location) return `At ${label(fn.location)}`;
  return "";
}
