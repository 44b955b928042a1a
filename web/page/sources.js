// Where the page's device frames come from: the built-in demo motion, a recorded session
// (.jsonl, the replay format) played in real time, or a WebXR headset and its controllers.

import { demoFrame } from "../src/demo.js";

/** @typedef {import("../src/types.js").Frame} Frame */
/** @typedef {import("../src/types.js").SessionStart} SessionStart */
/** @typedef {(frame: Frame) => void} Send */

/** The demo user, sampled at 90 Hz like a headset. */
export class DemoSource {
  name = "demo";
  /** @type {SessionStart} */
  start = { input_convention: "openxr", expected_input_rate_hz: 90, device_profile: "joints" };
  /** @param {Send} send */
  run(send) {
    const t0 = performance.now();
    let seq = 0;
    const timer = setInterval(() => send(demoFrame((performance.now() - t0) / 1000, seq++)), 1000 / 90);
    return () => clearInterval(timer);
  }
}

/**
 * A recording: one frame object per line (as `hmdposer client --frames` reads them), or a
 * server recording's session.jsonl (`--record-dir`): a `{"start": ...}` line with the
 * session's parameters, then `{"frame": ...}` and `{"calibrate": ...}` lines.
 */
export class ReplaySource {
  name = "replay";
  /** @param {string} text @param {() => void} [onDone] */
  constructor(text, onDone) {
    /** @type {SessionStart} */
    this.start = { input_convention: "openxr" };
    /** Frames, and calibrations sent right after the frame before them. @type {Array<{frame: Frame} | {calibrate: import("../src/types.js").Calibrate}>} */
    this.items = [];
    text.split("\n").forEach((line, i) => {
      if (!line.trim()) return;
      let value;
      try {
        value = JSON.parse(line);
      } catch (error) {
        throw new Error(`line ${i + 1} is not JSON: ${error}`);
      }
      if (value.start) this.start = value.start;
      else if (value.calibrate) this.items.push({ calibrate: value.calibrate });
      else this.items.push({ frame: value.frame ?? value });
    });
    const frames = this.items.flatMap((item) => ("frame" in item ? [item.frame] : []));
    if (!frames.length) throw new Error("the recording holds no frames");
    if (frames.some((f) => typeof f.time_s !== "number")) throw new Error("every frame needs a numeric time_s");
    this.firstTime = frames[0].time_s;
    this.onDone = onDone;
  }
  /**
   * Sends each frame when its time has come (the recording's own clock, from its first
   * frame), and each calibration after the frame before it.
   * @param {Send} send
   * @param {(how: import("../src/types.js").Calibrate) => void} [calibrate]
   */
  run(send, calibrate) {
    const t0 = performance.now();
    let next = 0;
    const timer = setInterval(() => {
      const elapsed = (performance.now() - t0) / 1000;
      while (next < this.items.length) {
        const item = this.items[next];
        if ("calibrate" in item) calibrate?.(item.calibrate);
        else if (item.frame.time_s - this.firstTime <= elapsed) send(item.frame);
        else break;
        next++;
      }
      if (next === this.items.length) {
        clearInterval(timer);
        this.onDone?.();
      }
    }, 4);
    return () => clearInterval(timer);
  }
}

/** Whether this browser can enter an immersive VR session. */
export async function xrSupported() {
  const xr = /** @type {any} */ (navigator).xr;
  if (!xr) return false;
  try {
    return await xr.isSessionSupported("immersive-vr");
  } catch {
    return false;
  }
}

/**
 * The headset's view pose and its controllers' grip poses, one frame per XR frame (the
 * device's display rate), in the OpenXR convention from a `local-floor` space.
 */
export class XrSource {
  name = "xr";
  /** @param {import("./scene.js").AvatarScene} scene @param {any} xrSession */
  constructor(scene, xrSession) {
    this.scene = scene;
    this.xrSession = xrSession;
    /** @type {SessionStart} */
    this.start = {
      input_convention: "openxr",
      device_profile: "openxr-grip",
      controller_pose: "grip",
      expected_input_rate_hz: xrSession.frameRate ?? 72,
    };
    /** @type {Send | undefined} */
    this.send = undefined;
    this.seq = 0;
    /** @type {number | undefined} */
    this.t0 = undefined;
    this.lastTime = -1;
    this.mirrored = false;
  }

  /** @param {Send} send */
  run(send) {
    this.send = send;
    return () => {
      this.send = undefined;
      this.scene.setMirror(null);
      this.xrSession.end().catch(() => {});
    };
  }

  /**
   * Called from the render loop with each XR frame.
   * @param {number} time
   * @param {any} frame XRFrame
   */
  sample(time, frame) {
    const space = this.scene.renderer.xr.getReferenceSpace();
    const viewer = space && frame.getViewerPose(space);
    if (!this.send || !viewer) return;
    /** @type {number} */
    const at = frame.predictedDisplayTime ?? time;
    if (this.t0 === undefined) this.t0 = at;
    const timeS = (at - this.t0) / 1000;
    if (timeS <= this.lastTime) return;
    this.lastTime = timeS;
    /** @param {any} transform */
    const pose = (transform) => ({
      position: [transform.position.x, transform.position.y, transform.position.z],
      orientation: [transform.orientation.x, transform.orientation.y, transform.orientation.z, transform.orientation.w],
    });
    /** @type {Frame} */
    const out = { time_s: timeS, seq: this.seq++, head: pose(viewer.transform) };
    for (const source of frame.session.inputSources ?? []) {
      const grip = source.gripSpace && frame.getPose(source.gripSpace, space);
      const key = source.handedness === "left" ? "left_hand" : source.handedness === "right" ? "right_hand" : undefined;
      if (key) out[key] = grip ? pose(grip.transform) : { ...pose(viewer.transform), tracked: false };
    }
    if (!this.mirrored) {
      this.scene.setMirror(out.head);
      this.mirrored = true;
    }
    this.send(out);
  }
}
