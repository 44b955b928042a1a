//! Generates the protobuf types, the gRPC client and the reflection descriptor set from proto/
//! with protox, a pure-Rust protobuf compiler, so building never needs a system `protoc`; and
//! the server stub of `PoseTracker` by hand (tonic-build's manual builder), so that `Track`
//! can read a message it cannot decode as an in-band error instead of a broken stream. And the
//! table of the web page's built files (web/dist/, committed) that `service::web` serves.

use std::path::PathBuf;

use tonic_build::manual::{Builder, Method, Service};

const PROTO: &str = "proto/hmdposer/v1/pose_tracker.proto";
/// Not part of the service: what resume tokens and the snapshot store carry.
const SNAPSHOT_PROTO: &str = "proto/hmdposer/v1/session_snapshot.proto";
const PB: &str = "crate::protocol::proto";
/// The avatar page, built by `npm run build` in web/ and committed, so cargo never needs Node.
const WEB_DIST: &str = "web/dist";

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!("cargo:rerun-if-changed={PROTO}");
    println!("cargo:rerun-if-changed={SNAPSHOT_PROTO}");
    let out_dir = PathBuf::from(std::env::var("OUT_DIR")?);
    let mut compiler = protox::Compiler::new(["proto"])?;
    compiler.include_source_info(true).include_imports(true);
    compiler.open_files([PROTO, SNAPSHOT_PROTO])?;
    // Server reflection serves this set, so `grpcurl list` works without the .proto file.
    std::fs::write(
        out_dir.join("hmdposer_descriptor.bin"),
        compiler.encode_file_descriptor_set(),
    )?;
    tonic_prost_build::configure()
        // A relay message's entries are boxed: a 256 KB message of empty entries would
        // otherwise decode into ~48 MB (an entry is as large as its largest variant).
        .boxed(".hmdposer.v1.ChannelClientMessage.message")
        .build_client(true)
        .build_server(false)
        .compile_fds(compiler.file_descriptor_set())?;

    // The same service and routes as the proto's (clients and reflection cannot tell), with
    // `Track`'s client messages decoded leniently (`protocol::lenient`).
    let method = |name: &str, route: &str, input: &str, output: &str, codec: &str| {
        Method::builder()
            .name(name)
            .route_name(route)
            .input_type(input)
            .output_type(output)
            .codec_path(codec)
    };
    let prost = "tonic_prost::ProstCodec";
    let service = Service::builder()
        .name("PoseTracker")
        .package("hmdposer.v1")
        .method(
            method(
                "track",
                "Track",
                &format!("crate::protocol::lenient::Lenient<{PB}::ClientMessage>"),
                &format!("{PB}::ServerMessage"),
                "crate::protocol::lenient::LenientCodec",
            )
            .client_streaming()
            .server_streaming()
            .build(),
        )
        .method(
            method(
                "track_many",
                "TrackMany",
                &format!("{PB}::RelayClientMessage"),
                &format!("{PB}::RelayServerMessage"),
                prost,
            )
            .client_streaming()
            .server_streaming()
            .build(),
        )
        .method(
            method(
                "get_model_info",
                "GetModelInfo",
                &format!("{PB}::GetModelInfoRequest"),
                &format!("{PB}::ModelInfo"),
                prost,
            )
            .build(),
        )
        .build();
    let stub_dir = out_dir.join("server_stub");
    std::fs::create_dir_all(&stub_dir)?;
    Builder::new()
        .build_client(false)
        .build_server(true)
        .out_dir(&stub_dir)
        .compile(&[service]);
    web_assets(&out_dir)
}

/// `web_assets.rs`: one `(url path, file)` row per file of web/dist, each embedded with
/// `include_bytes!`; `service::web` gives them their headers.
fn web_assets(out_dir: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    println!("cargo:rerun-if-changed={WEB_DIST}");
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR")?).join(WEB_DIST);
    let mut files = Vec::new();
    let mut pending = vec![root.clone()];
    while let Some(dir) = pending.pop() {
        for entry in std::fs::read_dir(&dir)? {
            let path = entry?.path();
            if path.is_dir() {
                println!("cargo:rerun-if-changed={}", path.display());
                pending.push(path);
            } else {
                files.push(path);
            }
        }
    }
    files.sort();
    let mut table = String::from("&[\n");
    for file in files {
        let url = file
            .strip_prefix(&root)?
            .to_str()
            .ok_or("web/dist: a file name that is not UTF-8")?
            .replace('\\', "/");
        table.push_str(&format!(
            "    (\"/{url}\", include_bytes!({:?}) as &[u8]),\n",
            file.display().to_string()
        ));
    }
    table.push(']');
    std::fs::write(out_dir.join("web_assets.rs"), table)?;
    Ok(())
}
