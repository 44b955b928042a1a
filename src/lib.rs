//! hmdposer: streaming full-body pose from a headset, two controllers and optional IMUs.
//!
//! Data flows one way through modules named after their stage:
//!
//! ```text
//! frame (raw device sample)
//!   -> frame::ValidFrame         validated at the edge, in the session's convention; head and
//!                                hands moved to their joints (`device_profile`), IMUs mounted
//!                                and turned into the XR world (`calibration`), both by the
//!                                session's `mounts`
//!   -> convention                converted into the model's z-up world
//!   -> resample                  device timeline -> exact 60 Hz model ticks
//!   -> features                  the 135-value HMD-Poser input vector
//!   -> session                   per-session resampler, feature history, LSTM state (and all
//!                                of it as plain values, `SessionState`, for snapshots)
//!   -> model                     manifest + native (weights.npz; fp32 on AVX-512, AVX2 or
//!                                portable kernels, bf16 on AMX or int8 on AVX-512 VNNI,
//!                                AVX-512BW or AVX2) or
//!                                tract (ONNX) runtime (`model::Precision` picks one by its
//!                                arithmetic on this CPU), batched stateful step
//!   -> kinematics (body)         6D local rotations + betas -> joints, head-anchored
//!   -> pose                      what a client receives: SMPL joints, optionally smoothed
//!                                (`smoothing`: One Euro) and with an avatar rig's bones
//!                                (`rig`: VRM, Unity humanoid)
//! ```
//!
//! `names` gives every core enum its one name per variant. `replay` drives that same path
//! offline (recordings, feature matrices). `checkpoint` turns an official PyTorch checkpoint
//! into a model directory without PyTorch (a restricted pickle reader: nothing is executed). Everything above is synchronous and knows nothing
//! of threads, sockets or async runtimes. Above it:
//!
//! ```text
//! protocol   the wire (protobuf + JSON mirror, error and close codes), for server and client;
//!            session snapshots sealed into resume tokens (`protocol::snapshot`)
//! service    session store, batcher, model worker threads; gRPC and HTTP/WebSocket servers,
//!            with TLS, API-key tenants, rate limits and connection bounds (docs/security.md);
//!            the avatar page (web/, built and committed) embedded and served at `/`;
//!            session recording (`--record-dir`, `protocol::recording`, replayed by `replay`)
//!            and the VMC sender (`--vmc-target`: poses as OSC over UDP for avatar apps)
//! client     the other end of the protocol: a command-line client that follows its session
//!            across a `migrate`, and the relay client
//! ```
//!
//! `unsafe` is denied crate-wide and allowed only where it is documented: the SIMD and AMX
//! kernels (`model::native`) and the thread CPU clock (`service::cpu`).

#![deny(unsafe_code)]

pub mod body;
pub mod calibration;
pub mod checkpoint;
pub mod cli;
pub mod client;
pub mod convention;
pub mod device_profile;
pub mod eval;
pub mod features;
pub mod frame;
pub mod kinematics;
pub mod model;
pub mod mounts;
pub mod names;
pub mod npy;
pub mod pose;
pub mod protocol;
pub mod replay;
pub mod resample;
pub mod rig;
pub mod rotation;
pub mod service;
pub mod session;
pub mod smoothing;
