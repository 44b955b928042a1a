//! hmdposer-loadtest: real-time load on the streaming service (sessions paced at the device
//! rate, measured send->pose) and a model benchmark of every runtime (native, native-bf16,
//! tract) beside onnxruntime.

pub mod cli;
pub mod error;
pub mod model_bench;
pub mod ramp;
pub mod run;
pub mod server;
pub mod server_cpu;
pub mod session;
pub mod stats;
pub mod svg;

pub use error::LoadtestError;
