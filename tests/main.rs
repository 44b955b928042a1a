//! Every integration test, as modules of one test crate: one binary to link instead of one per
//! file (each links the whole dependency tree). `cargo test --test integration NAME` runs a
//! subset, e.g. `server_ws`.

// Each test module uses its own subset of the shared helpers.
#[allow(dead_code)]
mod model_support;
#[allow(dead_code)]
mod server_support;

mod auth;
mod balancer;
mod client_errors;
mod device_profiles;
mod docs_drift;
mod embedded_model;
mod eval_golden;
mod features_golden;
mod front_door;
mod import_official;
mod jwt;
mod kinematics_golden;
mod model_fixture;
mod native_runtime;
mod precision;
mod properties;
mod recording;
mod replicas;
mod rig;
mod server_grpc;
mod server_lifecycle;
mod server_load;
mod server_relay;
mod server_resume;
mod server_ws;
mod session_replay;
mod session_resume;
mod snapshot_store;
mod store_paused_time;
mod tls;
mod vmc;
mod web_page;
