// The two encodings of /v1/track: the JSON mirror (text frames) and protobuf (binary frames).
// The library's messages are the JSON mirror's objects (docs/ws-schema.json); the binary
// encoding converts them to and from the classes generated from proto/ (src/gen/).

import { create, fromBinary, toBinary } from "@bufbuild/protobuf";
import {
  AccelerationInput,
  ClientMessageSchema,
  Convention,
  ErrorCode,
  NoticeKind,
  Rig,
  Scenario,
  ServerMessageSchema,
} from "./gen/hmdposer/v1/pose_tracker_pb.js";

/** @typedef {import("./types.js").ClientMessage} ClientMessage */
/** @typedef {import("./types.js").ServerMessage} ServerMessage */
/** @typedef {import("./types.js").Frame} Frame */
/** @typedef {import("./types.js").PoseUpdate} PoseUpdate */
/** @typedef {import("./types.js").ModelInfo} ModelInfo */

/** Which frames carry the session: `json` text frames or `protobuf` binary frames. */
export const ENCODINGS = /** @type {const} */ (["json", "protobuf"]);

// Each enum's JSON names, in one place: [JSON name, protobuf value].
/** @type {Array<[string, number]>} */
const SCENARIOS = [
  ["hmd", Scenario.HMD],
  ["hmd-2imu", Scenario.HMD_2IMU],
  ["hmd-3imu", Scenario.HMD_3IMU],
];
/** @type {Array<[string, number]>} */
const CONVENTIONS = [
  ["openxr", Convention.OPENXR],
  ["unity", Convention.UNITY],
  ["zup", Convention.Z_UP],
];
/** @type {Array<[string, number]>} */
const RIGS = [
  ["smpl", Rig.SMPL],
  ["vrm", Rig.VRM],
  ["unity-humanoid", Rig.UNITY_HUMANOID],
];
/** @type {Array<[string, number]>} */
const ACCELERATIONS = [
  ["specific-force", AccelerationInput.SPECIFIC_FORCE],
  ["world-linear", AccelerationInput.WORLD_LINEAR],
];
/** @type {Array<[string, number]>} */
const ERROR_CODES = [
  ["invalid_frame", ErrorCode.INVALID_FRAME],
  ["invalid_message", ErrorCode.INVALID_MESSAGE],
  ["invalid_start", ErrorCode.INVALID_START],
  ["resource_exhausted", ErrorCode.RESOURCE_EXHAUSTED],
  ["internal", ErrorCode.INTERNAL],
  ["slow_consumer", ErrorCode.SLOW_CONSUMER],
  ["rate_limited", ErrorCode.RATE_LIMITED],
  ["timeout", ErrorCode.TIMEOUT],
  ["permission_denied", ErrorCode.PERMISSION_DENIED],
  ["resume_refused", ErrorCode.RESUME_REFUSED],
];
/** @type {Array<[string, number]>} */
const NOTICE_KINDS = [
  ["draining", NoticeKind.DRAINING],
  ["idle-timeout", NoticeKind.IDLE_TIMEOUT],
  ["calibrated", NoticeKind.CALIBRATED],
  ["scenario", NoticeKind.SCENARIO],
  ["migrate", NoticeKind.MIGRATE],
  ["checkpoint", NoticeKind.CHECKPOINT],
];

/**
 * @param {Array<[string, number]>} table
 * @param {string | undefined} name
 * @param {string} what
 */
function toEnum(table, name, what) {
  if (name === undefined) return 0;
  const row = table.find(([n]) => n === name);
  if (!row) throw new TypeError(`unknown ${what} ${JSON.stringify(name)}`);
  return row[1];
}

/**
 * @param {Array<[string, number]>} table
 * @param {number} value
 */
function fromEnum(table, value) {
  return table.find(([, v]) => v === value)?.[0];
}

/** @param {number[] | undefined} v */
const vec3 = (v) => (v ? { x: v[0], y: v[1], z: v[2] } : undefined);
/** @param {number[] | undefined} q */
const quat = (q) => (q ? { x: q[0], y: q[1], z: q[2], w: q[3] } : undefined);

/** @param {import("./types.js").DevicePose | undefined} pose */
function devicePose(pose) {
  if (!pose) return undefined;
  return {
    position: vec3(pose.position),
    orientation: quat(pose.orientation),
    tracked: pose.tracked,
  };
}

/** @param {import("./types.js").Imu | undefined} imu */
function imu(imu) {
  return imu ? { orientation: quat(imu.orientation), acceleration: vec3(imu.acceleration) } : undefined;
}

/** @param {import("./types.js").DeviceOffset | undefined} offset */
function deviceOffset(offset) {
  return offset ? { position: vec3(offset.position), orientation: quat(offset.orientation) } : undefined;
}

/** @param {Frame} f */
function protoFrame(f) {
  return {
    timeS: f.time_s,
    seq: f.seq === undefined ? undefined : BigInt(f.seq),
    head: devicePose(f.head),
    leftHand: devicePose(f.left_hand),
    rightHand: devicePose(f.right_hand),
    leftLegImu: imu(f.left_leg_imu),
    rightLegImu: imu(f.right_leg_imu),
    pelvisImu: imu(f.pelvis_imu),
  };
}

/** @param {import("./types.js").SessionStart} s */
function protoStart(s) {
  const out = s.output ?? {};
  return {
    scenario: toEnum(SCENARIOS, s.scenario, "scenario"),
    inputConvention: toEnum(CONVENTIONS, s.input_convention, "convention"),
    expectedInputRateHz: s.expected_input_rate_hz ?? 0,
    output: {
      convention: toEnum(CONVENTIONS, out.convention, "convention"),
      pose6d: out.pose6d ?? false,
      globalRotations: out.global_rotations ?? false,
      jointPositions: out.joint_positions ?? false,
      betas: out.betas ?? false,
      rig: toEnum(RIGS, out.rig, "rig"),
      vmcTarget: out.vmc_target ?? "",
      smoothing: out.smoothing && { minCutoff: out.smoothing.min_cutoff, beta: out.smoothing.beta },
    },
    fixedBetas: s.fixed_betas ?? [],
    clientSessionId: s.client_session_id ?? "",
    accelerationInput: toEnum(ACCELERATIONS, s.acceleration_input, "acceleration_input"),
    deviceProfile: s.device_profile ?? "",
    controllerPose: s.controller_pose ?? "",
    deviceOffsets: s.device_offsets && {
      head: deviceOffset(s.device_offsets.head),
      leftHand: deviceOffset(s.device_offsets.left_hand),
      rightHand: deviceOffset(s.device_offsets.right_hand),
    },
    trackImuHeadings: s.track_imu_headings ?? false,
    resumeToken: s.resume_token ?? "",
    resumeId: s.resume_id ?? "",
    record: s.record,
  };
}

/** @param {import("./types.js").Calibrate} c */
function protoCalibrate(c) {
  if ("standing" in c) return { method: { case: "standing", value: {} } };
  if ("t_pose" in c) return { method: { case: "tPose", value: {} } };
  const o = c.offsets;
  return {
    method: {
      case: "offsets",
      value: {
        leftLegImu: quat(o.left_leg_imu),
        rightLegImu: quat(o.right_leg_imu),
        pelvisImu: quat(o.pelvis_imu),
      },
    },
  };
}

/**
 * The protobuf `ClientMessage` of a JSON-mirror message.
 * @param {ClientMessage} msg
 * @returns {Uint8Array}
 */
export function encodeBinary(msg) {
  /** @type {any} */
  let message;
  if ("frame" in msg) message = { case: "frame", value: protoFrame(msg.frame) };
  else if ("start" in msg) message = { case: "start", value: protoStart(msg.start) };
  else if ("end" in msg) message = { case: "end", value: {} };
  else if ("calibrate" in msg) message = { case: "calibrate", value: protoCalibrate(msg.calibrate) };
  else if ("checkpoint" in msg) message = { case: "checkpoint", value: {} };
  else throw new TypeError("not a client message");
  return toBinary(ClientMessageSchema, create(ClientMessageSchema, { message }));
}

/**
 * Rows of `width` from a flat array (the protobuf pose's layout) as the JSON mirror's nested
 * arrays.
 * @param {number[]} flat
 * @param {number} width
 */
function rows(flat, width) {
  const out = [];
  for (let i = 0; i + width <= flat.length; i += width) out.push(flat.slice(i, i + width));
  return out;
}

/** @param {any} m */
function jsonModel(m) {
  return {
    architecture: m.architecture,
    feature_layout: m.featureLayout,
    frame_rate_hz: m.frameRateHz,
    hidden_size: m.hiddenSize,
    scenarios: m.scenarios.map((/** @type {number} */ s) => fromEnum(SCENARIOS, s)),
    provenance: m.provenance,
    onnx_sha256: m.onnxSha256,
    body: m.body && {
      file: m.body.file,
      provenance: m.body.provenance,
      joint_count: m.body.jointCount,
      joint_names: m.body.jointNames,
      parents: m.body.parents,
    },
    runtime: m.runtime,
    device_profiles: m.deviceProfiles,
    auth: m.auth,
    ...(m.kernel ? { kernel: m.kernel } : {}),
    rigs: m.rigs.map((/** @type {any} */ r) => ({ name: r.name, convention: r.convention, bones: r.bones })),
  };
}

/** @param {any} p */
function jsonPose(p) {
  /** @type {PoseUpdate} */
  const pose = {
    tick_index: Number(p.tickIndex),
    tick_time_s: p.tickTimeS,
    local_quats: rows(p.localQuats, 4),
    root_position: p.rootPosition,
    timings: {
      queue_us: Number(p.timings?.queueUs ?? 0),
      inference_us: Number(p.timings?.inferenceUs ?? 0),
      total_us: Number(p.timings?.totalUs ?? 0),
    },
  };
  if (p.inputSeq !== undefined) pose.input_seq = Number(p.inputSeq);
  if (p.pose6d.length) pose.pose6d = rows(p.pose6d, 6);
  if (p.globalQuats.length) pose.global_quats = rows(p.globalQuats, 4);
  if (p.joints.length) pose.joints = rows(p.joints, 3);
  if (p.betas.length) pose.betas = p.betas;
  if (p.rigQuats.length) pose.rig_quats = rows(p.rigQuats, 4);
  return pose;
}

/**
 * The JSON-mirror object of a protobuf `ServerMessage`.
 * @param {Uint8Array} bytes
 * @returns {ServerMessage}
 */
export function decodeBinary(bytes) {
  const { message } = fromBinary(ServerMessageSchema, bytes);
  switch (message.case) {
    case "pose":
      return { pose: jsonPose(message.value) };
    case "accepted": {
      const a = message.value;
      return {
        accepted: {
          session_id: a.sessionId,
          client_session_id: a.clientSessionId,
          scenario: /** @type {any} */ (fromEnum(SCENARIOS, a.scenario) ?? null),
          model: jsonModel(a.model),
          resumed: a.resumed,
          tick_index: Number(a.tickIndex),
          ...(a.resumeId ? { resume_id: a.resumeId } : {}),
          ...(a.inputTimeS !== undefined ? { input_time_s: a.inputTimeS } : {}),
        },
      };
    }
    case "error": {
      const e = message.value;
      return {
        error: {
          code: /** @type {any} */ (fromEnum(ERROR_CODES, e.code) ?? "internal"),
          message: e.message,
          ...(e.field ? { field: e.field } : {}),
        },
      };
    }
    case "notice": {
      const n = message.value;
      return {
        notice: {
          kind: /** @type {any} */ (fromEnum(NOTICE_KINDS, n.kind) ?? "unknown"),
          message: n.message,
          ...(n.resumeToken
            ? {
                resume_token: n.resumeToken,
                tick_index: Number(n.tickIndex),
                expires_unix_ms: Number(n.expiresUnixMs),
              }
            : {}),
          ...(n.inputTimeS !== undefined ? { input_time_s: n.inputTimeS } : {}),
        },
      };
    }
    default:
      throw new TypeError("empty server message");
  }
}

/**
 * A server message from either kind of WebSocket frame.
 * @param {string | ArrayBuffer | Uint8Array} data
 * @returns {ServerMessage}
 */
export function decode(data) {
  if (typeof data === "string") return JSON.parse(data);
  return decodeBinary(data instanceof Uint8Array ? data : new Uint8Array(data));
}

/**
 * The WebSocket payload of a client message in the session's encoding.
 * @param {ClientMessage} msg
 * @param {"json" | "protobuf"} encoding
 */
export function encode(msg, encoding) {
  return encoding === "json" ? JSON.stringify(msg) : encodeBinary(msg);
}
