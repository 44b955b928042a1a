//! Generates the gRPC code and the reflection descriptor set from proto/ with protox, a
//! pure-Rust protobuf compiler, so building never needs a system `protoc`.

use std::path::PathBuf;

const PROTO: &str = "proto/hmdposer/v1/pose_tracker.proto";

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!("cargo:rerun-if-changed={PROTO}");
    let out_dir = PathBuf::from(std::env::var("OUT_DIR")?);
    let mut compiler = protox::Compiler::new(["proto"])?;
    compiler.include_source_info(true).include_imports(true);
    compiler.open_files([PROTO])?;
    // Server reflection serves this set, so `grpcurl list` works without the .proto file.
    std::fs::write(
        out_dir.join("hmdposer_descriptor.bin"),
        compiler.encode_file_descriptor_set(),
    )?;
    tonic_prost_build::configure()
        .build_client(true)
        .build_server(true)
        .compile_fds(compiler.file_descriptor_set())?;
    Ok(())
}
