// A test-only WebXR device, injected into the page before its scripts run (playwright's
// addInitScript): `navigator.xr` offers an immersive-vr session whose frames carry a headset
// and two controllers moving like the demo user, at 72 Hz, with the surface three.js's
// WebXRManager uses (an XRWebGLLayer drawing into the page's canvas).

export function installMockXr() {
  const RATE_HZ = 72;
  const TAU = 2 * Math.PI;
  /** @param {number[]} axis @param {number} angle */
  const axisAngle = (axis, angle) => {
    const s = Math.sin(angle / 2);
    return { x: axis[0] * s, y: axis[1] * s, z: axis[2] * s, w: Math.cos(angle / 2) };
  };
  /** A rigid transform as WebXR gives it (column-major matrix). @param {number[]} p @param {{x: number, y: number, z: number, w: number}} q */
  const transform = (p, q) => {
    const { x, y, z, w } = q;
    const matrix = new Float32Array([
      1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0,
      2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0,
      2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0,
      p[0], p[1], p[2], 1,
    ]);
    return { position: { x: p[0], y: p[1], z: p[2], w: 1 }, orientation: q, matrix };
  };
  const projection = (() => {
    const f = 1 / Math.tan(0.6), near = 0.05, far = 50;
    return new Float32Array([f, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) / (near - far), -1, 0, 0, (2 * far * near) / (near - far), 0]);
  })();
  /** Head and grips at `t` seconds: the demo motion, 1.7 m tall, facing -z. @param {number} t */
  const devices = (t) => {
    const sway = 0.05 * Math.sin(TAU * 0.25 * t);
    const swing = Math.sin(TAU * 0.5 * t);
    /** @param {number} side @param {number} phase */
    const hand = (side, phase) => transform([sway + 0.25 * side, 1.0 + 0.1 * phase, -0.25 - 0.15 * phase], axisAngle([1, 0, 0], -0.6 * phase));
    return {
      head: transform([sway, 1.68, 0.05], axisAngle([0, 1, 0], 0.5 * Math.sin(TAU * 0.2 * t))),
      left: hand(-1, swing),
      right: hand(1, -swing),
    };
  };

  const frames = { count: 0 };
  class MockSession extends EventTarget {
    constructor() {
      super();
      this.renderState = { depthNear: 0.1, depthFar: 1000, baseLayer: null };
      this.enabledFeatures = ["local-floor"];
      this.environmentBlendMode = "opaque";
      this.frameRate = RATE_HZ;
      this.inputSources = ["left", "right"].map((handedness) => ({
        handedness,
        targetRayMode: "tracked-pointer",
        gripSpace: { hand: handedness },
        targetRaySpace: { ray: handedness },
        profiles: ["generic-trigger"],
      }));
      this.ended = false;
      this.t0 = performance.now();
    }
    /** @param {object} state */
    updateRenderState(state) {
      Object.assign(this.renderState, state);
    }
    /** @param {string} type */
    async requestReferenceSpace(type) {
      return { type, getOffsetReferenceSpace: () => ({ type }) };
    }
    /** @param {(time: number, frame: object) => void} callback */
    requestAnimationFrame(callback) {
      return setTimeout(() => {
        if (this.ended) return;
        const now = performance.now();
        const pose = devices((now - this.t0) / 1000);
        frames.count++;
        callback(now, {
          session: this,
          predictedDisplayTime: now,
          getViewerPose: () => ({
            transform: pose.head,
            views: [{ eye: "none", projectionMatrix: projection, transform: pose.head }],
          }),
          /** @param {any} space */
          getPose: (space) => (space?.hand ? { transform: pose[/** @type {"left" | "right"} */ (space.hand)] } : null),
        });
      }, 1000 / RATE_HZ);
    }
    /** @param {number} id */
    cancelAnimationFrame(id) {
      clearTimeout(id);
    }
    async end() {
      this.ended = true;
      this.dispatchEvent(new Event("end"));
    }
  }
  class MockLayer {
    /** @param {unknown} session @param {WebGL2RenderingContext} gl */
    constructor(session, gl) {
      /** @type {WebGLFramebuffer | null} */
      this.framebuffer = null;
      this.framebufferWidth = gl.drawingBufferWidth;
      this.framebufferHeight = gl.drawingBufferHeight;
      this.ignoreDepthValues = true;
    }
    getViewport() {
      return { x: 0, y: 0, width: this.framebufferWidth, height: this.framebufferHeight };
    }
  }
  const w = /** @type {any} */ (window);
  w.XRWebGLLayer = MockLayer;
  w.XRWebGLBinding = undefined;
  w.WebGL2RenderingContext.prototype.makeXRCompatible = async () => {};
  w.WebGLRenderingContext.prototype.makeXRCompatible = async () => {};
  w.mockXrFrames = frames;
  Object.defineProperty(navigator, "xr", {
    configurable: true,
    value: {
      isSessionSupported: async (/** @type {string} */ mode) => mode === "immersive-vr",
      requestSession: async () => new MockSession(),
      addEventListener() {},
    },
  });
}
