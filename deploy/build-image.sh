#!/bin/sh
# Builds the server image from deploy/Dockerfile with podman (Debian: apt install podman), from
# any directory:
#   deploy/build-image.sh [TAG]        TAG defaults to hmdposer:<version in Cargo.toml>
# Extra podman options go in PODMAN_BUILD_ARGS (e.g. "--platform linux/arm64").
# The Dockerfile's base images (rust:1.91-bookworm, debian:bookworm-slim) come from the
# registries podman is configured with (/etc/containers/registries.conf).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
if ! command -v podman >/dev/null 2>&1; then
    echo "podman is not installed (Debian: apt install podman)" >&2
    exit 1
fi
version=$(sed -n 's/^version = "\(.*\)"$/\1/p' "$root/Cargo.toml" | head -n 1)
tag=${1:-hmdposer:$version}
# --format docker: the Docker manifest (podman's default is OCI), which older registries and
# runtimes also read; --layers reuses unchanged layers, the cache mounts keep the dependencies.
# shellcheck disable=SC2086 # PODMAN_BUILD_ARGS is a list of options
podman build --format docker --layers ${PODMAN_BUILD_ARGS:-} \
    -f "$root/deploy/Dockerfile" -t "$tag" "$root"
echo "built $tag; run it with: podman run --rm -p 50051:50051 -p 8080:8080 $tag"
