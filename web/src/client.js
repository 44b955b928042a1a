// One tracking session over /v1/track: start, frames out, poses in, and the session's life
// across lost connections and server drains (reconnect with back-off, resume by token or id,
// the frames the resumed session has not seen sent again, poses never delivered twice).

import { decode, encode, ENCODINGS } from "./codec.js";

/** @typedef {import("./types.js").SessionStart} SessionStart */
/** @typedef {import("./types.js").SessionAccepted} SessionAccepted */
/** @typedef {import("./types.js").Frame} Frame */
/** @typedef {import("./types.js").PoseUpdate} PoseUpdate */
/** @typedef {import("./types.js").ServerError} ServerError */
/** @typedef {import("./types.js").Notice} Notice */
/** @typedef {import("./types.js").ClientMessage} ClientMessage */

/** WebSocket close codes the server uses (docs/api.md, "Close codes"). */
export const CLOSE = Object.freeze({
  NORMAL: 1000,
  GOING_AWAY: 1001,
  ABNORMAL: 1006,
  INVALID_PAYLOAD: 1007,
  POLICY: 1008,
  TOO_BIG: 1009,
  INTERNAL: 1011,
  TRY_AGAIN_LATER: 1013,
});

/** The subprotocol the server selects; a browser sends its key as a second one. */
export const SUBPROTOCOL = "hmdposer.v1";
const BEARER_SUBPROTOCOL = "hmdposer.bearer.";

/** A refusal or an error close, with the server's error code when it sent one. */
export class HmdposerError extends Error {
  /**
   * @param {string} message
   * @param {{code?: string, field?: string, closeCode?: number}} [detail]
   */
  constructor(message, detail = {}) {
    super(message);
    this.name = "HmdposerError";
    this.code = detail.code;
    this.field = detail.field;
    this.closeCode = detail.closeCode;
  }
}

/**
 * @typedef {object} ReconnectOptions
 * @property {number} [attempts] connection attempts per outage before giving up (0: never reconnect); default 8
 * @property {number} [baseDelayMs] first back-off; doubles per attempt, with jitter; default 100
 * @property {number} [maxDelayMs] default 5000
 *
 * @typedef {object} ConnectOptions
 * @property {string | (() => string)} url ws:// or wss:// URL of /v1/track; a function is asked again on every (re)connect
 * @property {SessionStart} [start] the session's parameters
 * @property {"json" | "protobuf"} [encoding] text frames with the JSON mirror (default) or binary protobuf
 * @property {string} [token] API key or JWT, sent as the subprotocol `hmdposer.bearer.TOKEN` (browsers cannot set headers on a WebSocket)
 * @property {any} [WebSocket] a WebSocket class (Node < 22: the `ws` package); default globalThis.WebSocket
 * @property {number} [maxBufferedBytes] a frame is dropped (sendFrame returns false) while this much is unsent; default 65536
 * @property {number} [resendFrames] frames kept to send again after a resume; default 4096
 * @property {number} [maxQueuedPoses] poses the async iterator holds for a slow reader (oldest dropped); default 600
 * @property {ReconnectOptions} [reconnect]
 * @property {number} [connectTimeoutMs] from opening the socket to `accepted`; default 10000
 */

/**
 * @typedef {"connecting" | "open" | "reconnecting" | "closing" | "closed"} SessionState
 *
 * @typedef {object} SessionEvents
 * @property {(pose: PoseUpdate, meta: {rttMs: number | undefined}) => void} pose
 * @property {(error: ServerError) => void} error an in-band error; the session goes on unless a close follows
 * @property {(notice: Notice) => void} notice
 * @property {(state: SessionState, detail: {reason?: string, attempt?: number}) => void} state
 * @property {(accepted: SessionAccepted) => void} accepted every accepted, resumes included
 * @property {(info: {error?: HmdposerError}) => void} close the session is over
 */

/**
 * Opens a session and resolves once the server has accepted it.
 * @param {ConnectOptions} options
 * @returns {Promise<Session>}
 */
export async function connect(options) {
  const session = new Session(options);
  await session.opened;
  return session;
}

export class Session {
  /** @param {ConnectOptions} options */
  constructor(options) {
    const encoding = options.encoding ?? "json";
    if (!ENCODINGS.includes(encoding)) throw new TypeError(`unknown encoding ${encoding}`);
    this.encoding = encoding;
    this.options = options;
    this.WebSocket = options.WebSocket ?? globalThis.WebSocket;
    if (!this.WebSocket) throw new TypeError("no WebSocket class: pass options.WebSocket (the ws package in Node)");
    this.maxBufferedBytes = options.maxBufferedBytes ?? 65536;
    this.resendLimit = options.resendFrames ?? 4096;
    this.maxQueuedPoses = options.maxQueuedPoses ?? 600;
    this.reconnect = { attempts: 8, baseDelayMs: 100, maxDelayMs: 5000, ...options.reconnect };
    /** @type {SessionState} */
    this.state = "connecting";
    /** @type {SessionAccepted | undefined} */
    this.accepted = undefined;
    this.stats = { framesSent: 0, framesDropped: 0, poses: 0, posesDropped: 0, duplicates: 0, reconnects: 0, resumes: 0 };
    /** @type {{[K in keyof SessionEvents]?: Set<SessionEvents[K]>}} */
    this.listeners = {};
    /** The next tick the client wants: poses below it were delivered already. */
    this.nextTick = 0;
    /** Frames sent (or held while reconnecting), newest last, for a resume. @type {Frame[]} */
    this.sent = [];
    /** Send time (ms) by frame seq, for round-trip times. @type {Map<number, number>} */
    this.sentAt = new Map();
    /** Ways back after a lost connection: the tokens the server gave (a migrate notice's, the
     * newest checkpoint's), the newest frame they cover, and the snapshot store's id. */
    this.resume = /** @type {{migrate?: string, checkpoint?: string, id?: string, inputTimeS?: number}} */ ({});
    /** @type {PoseUpdate[]} */
    this.poseQueue = [];
    /** @type {Array<(r: IteratorResult<PoseUpdate>) => void>} */
    this.poseWaiters = [];
    this.ended = false;
    /** Connection attempts in the current outage. */
    this.attempt = 0;
    /** The server said it drains (a going-away close after it is an outage, not an end). */
    this.draining = false;
    /** @type {import("./types.js").ServerError | undefined} */
    this.lastError = undefined;
    /** @type {ReturnType<typeof setTimeout> | undefined} */
    this.retryTimer = undefined;
    this.iterating = false;
    /** @type {any} */
    this.socket = undefined;
    /** @type {(value: Session) => void} */
    let resolveOpen = () => {};
    /** @type {(error: Error) => void} */
    let rejectOpen = () => {};
    this.opened = new Promise((resolve, reject) => {
      resolveOpen = resolve;
      rejectOpen = reject;
    });
    this.resolveOpen = resolveOpen;
    this.rejectOpen = rejectOpen;
    /** @type {Promise<{error?: HmdposerError}>} */
    this.closed = new Promise((resolve) => this.on("close", resolve));
    this.open(this.options.start ?? {});
  }

  /**
   * @template {keyof SessionEvents} K
   * @param {K} event
   * @param {SessionEvents[K]} listener
   * @returns {() => void} removes the listener
   */
  on(event, listener) {
    const set = /** @type {Set<SessionEvents[K]>} */ (this.listeners[event] ??= /** @type {any} */ (new Set()));
    set.add(listener);
    return () => set.delete(listener);
  }

  /**
   * @template {keyof SessionEvents} K
   * @param {K} event
   * @param {Parameters<SessionEvents[K]>} args
   */
  emit(event, ...args) {
    for (const listener of this.listeners[event] ?? []) /** @type {any} */ (listener)(...args);
  }

  /** @param {SessionState} state @param {{reason?: string, attempt?: number}} [detail] */
  setState(state, detail = {}) {
    this.state = state;
    this.emit("state", state, detail);
  }

  /** @param {SessionStart} start */
  open(start) {
    const url = typeof this.options.url === "function" ? this.options.url() : this.options.url;
    const protocols = [SUBPROTOCOL];
    if (this.options.token) protocols.push(BEARER_SUBPROTOCOL + this.options.token);
    const socket = new this.WebSocket(url, protocols);
    socket.binaryType = "arraybuffer";
    this.socket = socket;
    let acceptedHere = false;
    const timer = setTimeout(() => socket.close(CLOSE.NORMAL, "no accepted in time"), this.options.connectTimeoutMs ?? 10000);
    socket.onopen = () => this.sendNow({ start });
    socket.onmessage = (/** @type {{data: any}} */ event) => {
      let msg;
      try {
        msg = decode(event.data);
      } catch (error) {
        this.emit("error", { code: "invalid_message", message: `undecodable server message: ${error}` });
        return;
      }
      if ("accepted" in msg) {
        clearTimeout(timer);
        acceptedHere = true;
        this.onAccepted(msg.accepted);
      } else if ("pose" in msg) this.onPose(msg.pose);
      else if ("notice" in msg) this.onNotice(msg.notice);
      else if ("error" in msg) {
        this.lastError = msg.error;
        this.emit("error", msg.error);
      }
    };
    socket.onclose = (/** @type {{code: number, reason: string}} */ event) => {
      clearTimeout(timer);
      this.onSocketClosed(event.code, event.reason, acceptedHere);
    };
    socket.onerror = () => {};
  }

  /** @param {SessionAccepted} accepted */
  onAccepted(accepted) {
    const first = this.accepted === undefined;
    if (accepted.resume_id) this.resume.id = accepted.resume_id;
    this.accepted = accepted;
    if (accepted.resumed) {
      this.stats.resumes++;
      // The session stands where its snapshot stood: the frames after it are sent again.
      const after = accepted.input_time_s ?? this.resume.inputTimeS ?? -Infinity;
      for (const frame of this.sent) if (frame.time_s > after) this.sendNow({ frame });
    } else if (!first) {
      // Nothing to resume from: a new session, its ticks counted from 0 again.
      this.nextTick = 0;
      this.sent = [];
    }
    this.resume.migrate = undefined;
    this.lastError = undefined;
    this.attempt = 0;
    this.setState("open");
    this.emit("accepted", accepted);
    if (first) this.resolveOpen(this);
  }

  /** @param {PoseUpdate} pose */
  onPose(pose) {
    if (pose.tick_index < this.nextTick) {
      this.stats.duplicates++;
      return;
    }
    this.nextTick = pose.tick_index + 1;
    this.stats.poses++;
    const sentAt = pose.input_seq === undefined ? undefined : this.sentAt.get(pose.input_seq);
    const rttMs = sentAt === undefined ? undefined : now() - sentAt;
    this.emit("pose", pose, { rttMs });
    const waiter = this.poseWaiters.shift();
    if (waiter) waiter({ value: pose, done: false });
    else if (this.iterating) {
      this.poseQueue.push(pose);
      if (this.poseQueue.length > this.maxQueuedPoses) {
        this.poseQueue.shift();
        this.stats.posesDropped++;
      }
    }
  }

  /** @param {Notice} notice */
  onNotice(notice) {
    if (notice.resume_token && notice.kind === "migrate") {
      this.resume.migrate = notice.resume_token;
      this.resume.inputTimeS = notice.input_time_s;
    } else if (notice.resume_token && notice.kind === "checkpoint") {
      this.resume.checkpoint = notice.resume_token;
      this.resume.inputTimeS = notice.input_time_s;
    } else if (notice.kind === "draining") {
      this.draining = true;
    }
    this.emit("notice", notice);
  }

  /**
   * @param {number} code
   * @param {string} reason
   * @param {boolean} acceptedHere
   */
  onSocketClosed(code, reason, acceptedHere) {
    this.socket = undefined;
    if (this.state === "closed") return;
    // An error close sends its `error` first; normal and going-away closes are never for an
    // error, whatever in-band errors (a bad frame, a dropped one) the session had.
    const clean = code === CLOSE.NORMAL || code === CLOSE.GOING_AWAY;
    const error = clean ? undefined : this.lastError;
    this.lastError = undefined;
    if (this.ended && clean) return this.finish();
    if (this.ended) {
      const message = error ? `${error.code}: ${error.message}` : `connection closed (${code}${reason ? `: ${reason}` : ""})`;
      return this.finish(new HmdposerError(message, { code: error?.code, field: error?.field, closeCode: code }));
    }
    // A session handed over by a draining server goes on elsewhere; one that ended normally
    // (an idle time-out, the server's own end) is over.
    if (clean && !this.resume.migrate && !(this.draining && code === CLOSE.GOING_AWAY)) return this.finish();
    this.draining = false;
    // Refusals another attempt would meet again: bad parameters, quota, a protocol error.
    const final = ["invalid_start", "permission_denied", "invalid_message"].includes(error?.code ?? "")
      || (!acceptedHere && code === CLOSE.POLICY && error?.code !== "resume_refused");
    if (error?.code === "resume_refused") {
      // That token or id cannot be used (expired, another model): a fresh session instead.
      this.resume = {};
    }
    const attempt = this.attempt + 1;
    if (final || attempt > this.reconnect.attempts) {
      const message = error ? `${error.code}: ${error.message}` : `connection closed (${code}${reason ? `: ${reason}` : ""})`;
      return this.finish(new HmdposerError(message, { code: error?.code, field: error?.field, closeCode: code }));
    }
    this.attempt = attempt;
    this.stats.reconnects++;
    this.setState("reconnecting", { reason: reason || String(code), attempt });
    // A migrating server hands over at once; otherwise back off (with jitter, so that the
    // sessions of a failed replica do not all return in the same millisecond).
    const base = this.resume.migrate && attempt === 1 ? 0 : this.reconnect.baseDelayMs * 2 ** (attempt - 1);
    const delay = Math.min(this.reconnect.maxDelayMs, base) * (0.5 + Math.random() / 2);
    this.retryTimer = setTimeout(() => this.open(this.resumeStart()), delay);
  }

  /** The start message of the next connection: resume if the server gave us a way. */
  resumeStart() {
    const token = this.resume.migrate ?? this.resume.checkpoint;
    if (token) return { resume_token: token };
    if (this.resume.id) return { resume_id: this.resume.id };
    return this.options.start ?? {};
  }

  /** @param {HmdposerError} [error] */
  finish(error) {
    clearTimeout(this.retryTimer);
    this.setState("closed", { reason: error?.message });
    if (!this.accepted) this.rejectOpen(error ?? new HmdposerError("closed before the session was accepted"));
    for (const waiter of this.poseWaiters.splice(0)) waiter({ value: undefined, done: true });
    this.emit("close", error ? { error } : {});
  }

  /** @param {ClientMessage} msg */
  sendNow(msg) {
    const socket = this.socket;
    if (!socket || socket.readyState !== 1) return false;
    socket.send(encode(msg, this.encoding));
    return true;
  }

  /**
   * Sends one device sample. Returns false when it was dropped: the socket holds more than
   * `maxBufferedBytes` unsent (a slow network never makes the client queue without bound; a
   * tracking client should send the next sample instead), or the session is closed. While
   * reconnecting, frames are kept (up to `resendFrames`) and sent once the session resumes.
   * @param {Frame} frame
   */
  sendFrame(frame) {
    if (this.ended || this.state === "closed") return false;
    const open = this.state === "open" && this.socket?.readyState === 1;
    if (open && this.socket.bufferedAmount > this.maxBufferedBytes) {
      this.stats.framesDropped++;
      return false;
    }
    if (open) this.sendNow({ frame });
    this.sent.push(frame);
    if (this.sent.length > this.resendLimit) this.sent.shift();
    if (frame.seq !== undefined) {
      this.sentAt.set(frame.seq, now());
      if (this.sentAt.size > 1024) this.sentAt.delete(this.sentAt.keys().next().value ?? 0);
    }
    this.stats.framesSent++;
    return true;
  }

  /** @param {import("./types.js").Calibrate} how answered by a `calibrated` notice or an error */
  calibrate(how) {
    return this.sendNow({ calibrate: how });
  }

  /** Asks for a resume token of the session as it stands (a `checkpoint` notice). */
  checkpoint() {
    return this.sendNow({ checkpoint: {} });
  }

  /**
   * Ends the session: the server sends the poses of every complete tick, then closes.
   * @returns {Promise<{error?: HmdposerError}>}
   */
  end() {
    if (!this.ended) {
      this.ended = true;
      if (this.state !== "closed") {
        this.setState("closing");
        if (!this.sendNow({ end: {} })) {
          this.socket?.close(CLOSE.NORMAL);
          if (!this.socket) this.finish();
        }
      }
    }
    return this.closed;
  }

  /** Drops the connection without `end` (as a crashed client would); no reconnect. */
  abort() {
    this.ended = true;
    this.reconnect.attempts = 0;
    this.socket?.close(CLOSE.NORMAL, "aborted");
    if (!this.socket) this.finish();
  }

  /**
   * The poses, in tick order, as an async iterator (ends when the session closes). A reader
   * slower than the poses loses the oldest beyond `maxQueuedPoses`.
   * @returns {AsyncIterableIterator<PoseUpdate>}
   */
  poses() {
    this.iterating = true;
    const self = this;
    return {
      [Symbol.asyncIterator]() {
        return this;
      },
      next() {
        const pose = self.poseQueue.shift();
        if (pose) return Promise.resolve({ value: pose, done: false });
        if (self.state === "closed") return Promise.resolve({ value: undefined, done: true });
        return new Promise((resolve) => self.poseWaiters.push(resolve));
      },
      return() {
        self.iterating = false;
        self.poseQueue = [];
        return Promise.resolve({ value: undefined, done: true });
      },
    };
  }
}

const now = () => (globalThis.performance ?? Date).now();
