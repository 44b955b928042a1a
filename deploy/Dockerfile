# hmdposer server image: the release binary with the embedded default model, nothing else.
# Build from the repository root:  docker build -f deploy/Dockerfile -t hmdposer .
# Official weights + your SMPL-H body: mount them and set HMDPOSER_MODEL / HMDPOSER_BODY_MODEL.
FROM rust:1.91-bookworm AS build
WORKDIR /src
COPY . .
# protox compiles the .proto in build.rs: no protoc needed in the image. The tract runtime
# (model directories without weights.npz) is left out; build with --features tract to add it.
# The registry and target/ are BuildKit cache mounts (docker and podman): a rebuild after a
# source change recompiles the crate, not its dependencies.
RUN --mount=type=cache,target=/usr/local/cargo/registry \
    --mount=type=cache,target=/src/target \
    cargo build --release --locked --bin hmdposer \
    && strip -o /hmdposer target/release/hmdposer

FROM debian:bookworm-slim
RUN useradd --system --uid 10001 --no-create-home hmdposer
COPY --from=build /hmdposer /usr/local/bin/hmdposer
USER 10001
# gRPC (PoseTracker, health, reflection) and HTTP (WebSocket /v1/track, /metrics, probes)
EXPOSE 50051 8080
ENV HMDPOSER_LOG_FORMAT=json
ENTRYPOINT ["hmdposer", "serve"]
