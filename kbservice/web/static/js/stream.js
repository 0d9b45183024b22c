// A session's live event stream over a WebSocket that survives dropped connections: it
// reconnects with ?after=<last sequence number seen>, so nothing is missed or seen twice.

const FIRST_RETRY_MS = 200;
/** The kinds after which the service ends the stream. */
const FINAL = new Set(["shift_finished", "shift_stopped", "session_failed", "session_stopped",
  "session_interrupted"]);
const MAX_RETRY_MS = 3000;

/**
 * Follow `/api/sessions/{id}/events`. `onEvent(event)` gets every EventPublic once, in
 * sequence order; `onState(state)` gets "connecting", "live", "reconnecting" or "ended".
 */
export class EventStream {
  constructor(sessionId, { onEvent, onState }) {
    this.sessionId = sessionId;
    this.onEvent = onEvent;
    this.onState = onState;
    this.lastSeq = 0;
    this.socket = null;
    this.retryMs = FIRST_RETRY_MS;
    this.timer = null;
    this.stopped = false;
    this.ended = false;
    this.finalSeen = false;
    this.reconnects = 0;
  }

  start() {
    this.stopped = false;
    this.#open("connecting");
    window.addEventListener("online", this.#onOnline);
  }

  stop() {
    this.stopped = true;
    clearTimeout(this.timer);
    window.removeEventListener("online", this.#onOnline);
    if (this.socket) this.socket.close(1000);
    this.socket = null;
  }

  #onOnline = () => {
    if (this.stopped || this.ended || this.socket) return;
    clearTimeout(this.timer);
    this.retryMs = FIRST_RETRY_MS;
    this.#open("reconnecting");
  };

  #open(state) {
    this.onState(state);
    const scheme = location.protocol === "https:" ? "wss" : "ws";
    const path = `/api/sessions/${encodeURIComponent(this.sessionId)}/events?after=${this.lastSeq}`;
    let socket;
    try {
      socket = new WebSocket(`${scheme}://${location.host}${path}`);
    } catch {
      this.#retry();
      return;
    }
    this.socket = socket;
    socket.onopen = () => {
      this.retryMs = FIRST_RETRY_MS;
      this.onState("live");
    };
    socket.onmessage = (message) => {
      let event;
      try {
        event = JSON.parse(message.data);
      } catch {
        return;
      }
      if (event.error) return; // a refusal; the close code below says what to do
      if (typeof event.seq !== "number" || event.seq <= this.lastSeq) return;
      this.lastSeq = event.seq;
      if (FINAL.has(event.kind)) this.finalSeen = true;
      this.onEvent(event);
    };
    socket.onclose = (close) => {
      if (this.socket === socket) this.socket = null;
      if (this.stopped) return;
      // 1000 ends the stream only after a final event; before, it is a connection that a
      // proxy or a restarting service closed, so the stream goes on from where it was.
      if (close.code === 1000 && this.finalSeen) {
        this.ended = true;
        this.onState("ended");
        return;
      }
      if (close.code === 1008) {
        // No right to follow (logged out elsewhere): the page's next API call says why.
        this.ended = true;
        this.onState("refused");
        return;
      }
      this.#retry();
    };
  }

  #retry() {
    if (this.stopped) return;
    this.reconnects += 1;
    this.onState("reconnecting");
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.#open("reconnecting"), this.retryMs);
    this.retryMs = Math.min(this.retryMs * 2, MAX_RETRY_MS);
  }
}
