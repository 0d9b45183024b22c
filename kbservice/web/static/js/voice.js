// Voice commands where the browser offers speech recognition; silently nothing elsewhere.

const WORDS = {
  done: ["done", "completed", "complete", "finished", "task completed", "fatto", "finito",
    "completato", "terminato"],
  start: ["start", "begin", "starting", "inizia", "inizio", "comincia", "avvia"],
  problem: ["problem", "help", "issue", "problema", "aiuto"],
};

/** Return the command a transcript says ("done", "start", "problem") or null. */
export function parseCommand(transcript) {
  const text = String(transcript || "").toLowerCase().replace(/[.,!?]/g, " ").trim();
  if (!text) return null;
  for (const command of ["problem", "done", "start"]) {
    if (WORDS[command].some((word) => ` ${text} `.includes(` ${word} `))) return command;
  }
  return null;
}

/** Return whether this browser has a speech recognizer at all. */
export function voiceSupported() {
  return Boolean(window.SpeechRecognition || window.webkitSpeechRecognition);
}

/**
 * Listen for commands until stopped. `onCommand(name)` gets each recognized command;
 * `onState(state)` gets "listening", "off" or "unavailable" (permission refused, no
 * recognition service: the page then simply goes on without voice).
 */
export class VoiceCommands {
  constructor({ language = "en", onCommand, onState }) {
    this.language = language;
    this.onCommand = onCommand;
    this.onState = onState;
    this.recognizer = null;
    this.wanted = false;
    this.failures = 0;
  }

  start() {
    const Recognizer = window.SpeechRecognition || window.webkitSpeechRecognition;
    if (!Recognizer) {
      this.onState("unavailable");
      return;
    }
    this.wanted = true;
    try {
      const recognizer = new Recognizer();
      recognizer.lang = this.language === "it" ? "it-IT" : "en-US";
      recognizer.continuous = true;
      recognizer.interimResults = false;
      recognizer.onresult = (event) => {
        this.failures = 0;
        for (let i = event.resultIndex; i < event.results.length; i += 1) {
          const result = event.results[i];
          if (!result.isFinal) continue;
          const command = parseCommand(result[0].transcript);
          if (command) this.onCommand(command);
        }
      };
      recognizer.onerror = (event) => {
        const fatal = ["not-allowed", "service-not-allowed", "network", "audio-capture",
          "language-not-supported"];
        if (fatal.includes(event.error)) {
          this.wanted = false;
          this.onState("unavailable");
        }
      };
      recognizer.onend = () => {
        // Recognition stops after silence: keep listening while wanted, but give up on a
        // recognizer that ends at once again and again.
        if (!this.wanted) return;
        this.failures += 1;
        if (this.failures > 5) {
          this.wanted = false;
          this.onState("unavailable");
          return;
        }
        setTimeout(() => this.wanted && this.#restart(), 300);
      };
      this.recognizer = recognizer;
      recognizer.start();
      this.onState("listening");
    } catch {
      this.wanted = false;
      this.onState("unavailable");
    }
  }

  #restart() {
    try {
      this.recognizer.start();
    } catch {
      this.wanted = false;
      this.onState("unavailable");
    }
  }

  stop() {
    this.wanted = false;
    try {
      if (this.recognizer) this.recognizer.abort();
    } catch {
      // already stopped
    }
    this.recognizer = null;
    this.onState("off");
  }
}
