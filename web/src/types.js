// The messages of /v1/track as the library hands them over: the JSON mirror's objects
// (docs/ws-schema.json is their schema; docs/api.md their meaning). Types only.

/**
 * @typedef {[number, number, number]} Vec3 metres (or m/s^2 for acceleration)
 * @typedef {[number, number, number, number]} Quat x, y, z, w
 * @typedef {"hmd" | "hmd-2imu" | "hmd-3imu"} Scenario
 * @typedef {"openxr" | "unity" | "zup"} Convention
 *
 * @typedef {object} DevicePose
 * @property {Vec3 | number[]} position
 * @property {Quat | number[]} orientation
 * @property {boolean} [tracked] false: tracking lost, the server holds the last pose
 *
 * @typedef {object} Imu
 * @property {Quat | number[]} orientation
 * @property {Vec3 | number[]} acceleration
 *
 * @typedef {object} Frame one device sample
 * @property {number} time_s capture time, seconds, strictly increasing
 * @property {number} [seq] echoed as the pose's input_seq
 * @property {DevicePose} head
 * @property {DevicePose} [left_hand]
 * @property {DevicePose} [right_hand]
 * @property {Imu} [left_leg_imu]
 * @property {Imu} [right_leg_imu]
 * @property {Imu} [pelvis_imu]
 *
 * @typedef {object} OutputSelection
 * @property {Convention} [convention]
 * @property {boolean} [pose6d]
 * @property {boolean} [global_rotations]
 * @property {boolean} [joint_positions]
 * @property {boolean} [betas]
 * @property {"smpl" | "vrm" | "unity-humanoid"} [rig] also send that avatar rig's bones (`rig_quats`)
 * @property {string} [vmc_target] the name of one of the server's `--vmc-target`s
 * @property {{min_cutoff: number, beta: number}} [smoothing] One Euro filter knobs (Hz; per rad/s)
 *
 * @typedef {object} DeviceOffset
 * @property {Vec3 | number[]} position
 * @property {Quat | number[]} orientation
 *
 * @typedef {object} SessionStart
 * @property {Scenario} [scenario]
 * @property {Convention} [input_convention]
 * @property {"specific-force" | "world-linear"} [acceleration_input]
 * @property {number} [expected_input_rate_hz]
 * @property {OutputSelection} [output]
 * @property {number[]} [fixed_betas]
 * @property {string} [client_session_id]
 * @property {string} [device_profile]
 * @property {"grip" | "aim"} [controller_pose]
 * @property {{head?: DeviceOffset, left_hand?: DeviceOffset, right_hand?: DeviceOffset}} [device_offsets]
 * @property {boolean} [track_imu_headings]
 * @property {string} [resume_token]
 * @property {string} [resume_id]
 * @property {boolean} [record] on a recording server: false opts out, true consents
 *
 * @typedef {{standing: {}} | {t_pose: {}} | {offsets: {left_leg_imu?: number[], right_leg_imu?: number[], pelvis_imu?: number[]}}} Calibrate
 *
 * @typedef {{start: SessionStart} | {frame: Frame} | {end: {}} | {calibrate: Calibrate} | {checkpoint: {}}} ClientMessage
 *
 * @typedef {object} BodyInfo
 * @property {string} file
 * @property {string} provenance
 * @property {number} joint_count
 * @property {string[]} joint_names
 * @property {number[]} parents
 *
 * @typedef {object} ModelInfo
 * @property {string} architecture
 * @property {string} feature_layout
 * @property {number} frame_rate_hz
 * @property {number} hidden_size
 * @property {Array<Scenario | undefined>} scenarios
 * @property {string} provenance
 * @property {string} onnx_sha256
 * @property {BodyInfo} body
 * @property {string} runtime
 * @property {string[]} device_profiles
 * @property {string} auth
 * @property {string} [kernel]
 * @property {RigInfo[]} rigs
 *
 * @typedef {object} RigInfo
 * @property {"vrm" | "unity-humanoid"} name
 * @property {"openxr" | "unity"} convention the world of the rig's hips and of every position
 * @property {string[]} bones 22 names: bone i stands for SMPL joint i
 *
 * @typedef {object} SessionAccepted
 * @property {string} session_id
 * @property {string} client_session_id
 * @property {Scenario | null | undefined} scenario
 * @property {ModelInfo} model
 * @property {boolean} [resumed]
 * @property {number} [tick_index]
 * @property {string} [resume_id]
 * @property {number} [input_time_s]
 *
 * @typedef {object} Timings
 * @property {number} queue_us
 * @property {number} inference_us
 * @property {number} total_us
 *
 * @typedef {object} PoseUpdate
 * @property {number} tick_index
 * @property {number} tick_time_s
 * @property {number} [input_seq]
 * @property {number[][]} local_quats 22 x [x, y, z, w]
 * @property {number[]} root_position
 * @property {number[][]} [pose6d]
 * @property {number[][]} [global_quats]
 * @property {number[][]} [joints] 22 x [x, y, z] metres
 * @property {number[]} [betas]
 * @property {number[][]} [rig_quats] 22 x [x, y, z, w]: the selected rig's bones (`ModelInfo.rigs`)
 * @property {Timings} timings
 *
 * @typedef {"invalid_frame" | "invalid_message" | "invalid_start" | "resource_exhausted" | "internal" | "slow_consumer" | "rate_limited" | "timeout" | "permission_denied" | "resume_refused"} ErrorCode
 *
 * @typedef {object} ServerError
 * @property {ErrorCode} code
 * @property {string} message
 * @property {string} [field]
 *
 * @typedef {object} Notice
 * @property {"draining" | "idle-timeout" | "calibrated" | "scenario" | "migrate" | "checkpoint"} kind
 * @property {string} message
 * @property {string} [resume_token]
 * @property {number} [tick_index]
 * @property {number} [expires_unix_ms]
 * @property {number} [input_time_s]
 *
 * @typedef {{accepted: SessionAccepted} | {pose: PoseUpdate} | {error: ServerError} | {notice: Notice}} ServerMessage
 */

export {};
