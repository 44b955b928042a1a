// The built-in demo motion (the same as `hmdposer client --demo`, src/client/demo.rs): a
// standing user in the OpenXR convention who sways, looks around and swings both controllers.

const TAU = 2 * Math.PI;

/**
 * Quaternion [x, y, z, w] for `angle` radians about the unit `axis`.
 * @param {number[]} axis
 * @param {number} angle
 * @returns {[number, number, number, number]}
 */
function axisAngle(axis, angle) {
  const s = Math.sin(angle / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
}

/**
 * The demo's device sample at `t` seconds; `offset` moves the user on the floor (x, z).
 * @param {number} t
 * @param {number} [seq]
 * @param {[number, number]} [offset]
 * @returns {import("./types.js").Frame}
 */
export function demoFrame(t, seq, offset = [0, 0]) {
  // Slow sway (0.25 Hz), head turns (0.2 Hz), arm swing (0.5 Hz): smooth and within a
  // plausible standing range.
  const sway = 0.05 * Math.sin(TAU * 0.25 * t);
  const yaw = 0.5 * Math.sin(TAU * 0.2 * t);
  const swing = Math.sin(TAU * 0.5 * t);
  const [ox, oz] = offset;
  /** @param {number} side @param {number} phase */
  const hand = (side, phase) => ({
    position: [ox + sway + 0.25 * side, 1.0 + 0.1 * phase, oz - 0.25 - 0.15 * phase],
    orientation: axisAngle([1, 0, 0], -0.6 * phase),
  });
  return {
    time_s: t,
    ...(seq === undefined ? {} : { seq }),
    head: {
      position: [ox + sway, 1.62 + 0.01 * Math.sin(TAU * 0.5 * t), oz],
      orientation: axisAngle([0, 1, 0], yaw),
    },
    left_hand: hand(-1, swing),
    right_hand: hand(1, -swing),
  };
}

/**
 * `seconds` of demo motion sampled at `rateHz`, times and sequence numbers from 0.
 * @param {number} seconds
 * @param {number} rateHz
 */
export function demoFrames(seconds, rateHz) {
  const count = Math.round(seconds * rateHz);
  return Array.from({ length: count }, (_, seq) => demoFrame(seq / rateHz, seq));
}
