// The heads-up display: connection, model, tick rate, server and round-trip latency
// percentiles, frame counts and the newest errors.

/** A bounded window of recent samples with percentiles. */
export class Window {
  /** @param {number} size */
  constructor(size) {
    this.size = size;
    /** @type {number[]} */
    this.values = [];
  }
  /** @param {number} value */
  push(value) {
    this.values.push(value);
    if (this.values.length > this.size) this.values.shift();
  }
  /** @param {number} p in [0, 1] */
  percentile(p) {
    if (!this.values.length) return undefined;
    const sorted = [...this.values].sort((a, b) => a - b);
    return sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))];
  }
}

/** @param {string} id */
const el = (id) => /** @type {HTMLElement} */ (document.getElementById(id));
/** @param {number | undefined} v */
const ms = (v) => (v === undefined ? "–" : `${v.toFixed(1)} ms`);

export class Hud {
  constructor() {
    this.server = new Window(600);
    this.rtt = new Window(600);
    /** Arrival times of the last second's poses. @type {number[]} */
    this.arrivals = [];
    this.poses = 0;
  }
  /** @param {string} state */
  setState(state) {
    el("state").textContent = state;
  }
  /** @param {string} source */
  setSource(source) {
    el("source").textContent = source;
  }
  /** @param {any} model ModelInfo */
  setModel(model) {
    const kernel = model.kernel ? ` / ${model.kernel}` : "";
    el("model").textContent = `${model.provenance}, hidden ${model.hidden_size}, ${model.runtime}${kernel}, auth ${model.auth}`;
  }
  /** @param {import("../src/types.js").PoseUpdate} pose @param {number | undefined} rttMs */
  pose(pose, rttMs) {
    this.poses++;
    this.server.push(pose.timings.total_us / 1000);
    if (rttMs !== undefined) this.rtt.push(rttMs);
    const now = performance.now();
    this.arrivals.push(now);
    while (this.arrivals.length && this.arrivals[0] < now - 1000) this.arrivals.shift();
  }
  /** @param {string} text */
  error(text) {
    const item = document.createElement("li");
    item.textContent = text;
    const list = el("errors");
    list.prepend(item);
    while (list.children.length > 5) list.lastElementChild?.remove();
  }
  /** @param {{framesSent: number, framesDropped: number}} [stats] */
  render(stats) {
    const now = performance.now();
    while (this.arrivals.length && this.arrivals[0] < now - 1000) this.arrivals.shift();
    el("rate").textContent = `${this.arrivals.length} Hz`;
    el("server-latency").textContent = `${ms(this.server.percentile(0.5))} / ${ms(this.server.percentile(0.99))}`;
    el("rtt").textContent = `${ms(this.rtt.percentile(0.5))} / ${ms(this.rtt.percentile(0.99))}`;
    if (stats) el("frames").textContent = `${stats.framesSent} / ${stats.framesDropped}`;
    el("poses").textContent = String(this.poses);
  }
}
