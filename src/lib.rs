//! hmdposer: streaming full-body pose from a headset, two controllers and optional IMUs.
//!
//! Data flows one way through modules named after their stage:
//!
//! ```text
//! frame (raw device sample)
//!   -> frame::ValidFrame         validated at the edge, in the session's convention
//!                                (IMU mount offsets from `calibration`)
//!   -> convention                converted into the model's z-up world
//!   -> resample                  device timeline -> exact 60 Hz model ticks
//!   -> features                  the 135-value HMD-Poser input vector
//!   -> session                   per-session resampler, feature history, LSTM state
//!   -> model                     manifest + native (weights.npz; fp32, or bf16 on AMX) or
//!                                tract (ONNX) runtime, batched stateful step
//!   -> kinematics (body)         6D local rotations + betas -> joints, head-anchored
//!   -> pose                      what a client receives
//! ```
//!
//! `replay` drives that same path offline (recordings, feature matrices). Everything above is
//! synchronous and knows nothing of threads, sockets or async runtimes; the front ends adapt
//! it.

pub mod body;
pub mod calibration;
pub mod client;
pub mod convention;
pub mod eval;
pub mod features;
pub mod frame;
pub mod kinematics;
pub mod model;
pub mod npy;
pub mod pose;
pub mod replay;
pub mod resample;
pub mod rotation;
pub mod service;
pub mod session;
