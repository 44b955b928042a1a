#!/bin/bash
# A soak of three replicas behind HAProxy and Redis under the load test, on one machine:
# 8 gRPC Track sessions, 8 WebSocket (protobuf) sessions and 8 TrackMany channels (two relay
# streams of 4), streaming in real time at 90 Hz for DURATION seconds, while every replica in
# turn drains (SIGTERM) and comes back, and then one is killed (SIGKILL) and comes back.
# The load tests' reports (migrations, longest pose gap, continuity) are in OUT/*.txt|json.
#
#   cargo build --release --workspace --bins
#   tools/scale-out/soak.sh [DURATION_S=180] [OUT=/tmp/hmdposer-soak]
# HMDPOSER_BIN_DIR picks other builds (default target/release; .ci/run uses the test build in
# target/debug). The exit status fails when a load test does: a session lost, a tick missing
# or repeated, an error.
#
# Needs redis-server, haproxy (Debian packages) and python3; every process listens on free
# loopback ports picked at the start.
set -euo pipefail
duration=${1:-180}
out=${2:-/tmp/hmdposer-soak}
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${HMDPOSER_BIN_DIR:-$root/target/release}
mkdir -p "$out"
read -r -a ports <<< "$(python3 -c '
import socket
held = [socket.socket() for _ in range(9)]
for s in held:
    s.bind(("127.0.0.1", 0))
print(" ".join(str(s.getsockname()[1]) for s in held))')"
# ports: r1..r3 gRPC, r1..r3 HTTP, the balancer's gRPC and HTTP, Redis.
grpc_port() { echo "${ports[$(($1 - 1))]}"; }
http_port() { echo "${ports[$(($1 + 2))]}"; }
lb_grpc=127.0.0.1:${ports[6]}
lb_http=127.0.0.1:${ports[7]}
redis_port=${ports[8]}
ready() { python3 -c '
import sys, urllib.request
try:
    urllib.request.urlopen(sys.argv[1], timeout=1)
except Exception:
    sys.exit(1)' "$1"; }
rm -f "$out"/*.txt "$out"/*.json "$out"/*.log

pids=()
cleanup() { for pid in "${pids[@]}" ${replica_pids[@]+"${replica_pids[@]}"}; do kill -9 "$pid" 2>/dev/null || true; done; }
trap cleanup EXIT

head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' > "$out/session.key"
echo >> "$out/session.key"
redis-server --port "$redis_port" --bind 127.0.0.1 --save "" --appendonly no > "$out/redis.log" 2>&1 &
pids+=($!)

declare -A replica_pids
start_replica() {
    local n=$1
    "$bin/hmdposer" serve --grpc-addr "127.0.0.1:$(grpc_port "$n")" \
        --http-addr "127.0.0.1:$(http_port "$n")" --workers 1 \
        --session-key-file "$out/session.key" \
        --snapshot-store "redis://127.0.0.1:$redis_port/0" >> "$out/r$n.log" 2>&1 &
    replica_pids[$n]=$!
    for _ in $(seq 1 200); do
        ready "http://127.0.0.1:$(http_port "$n")/readyz" && return 0
        sleep 0.05
    done
    echo "replica $n did not become ready" >&2
    return 1
}
stop_replica() { # $1 replica, $2 signal
    local pid=${replica_pids[$1]}
    kill "-$2" "$pid"
    wait "$pid" 2>/dev/null || true
}
stamp() { echo "$(date +%T.%3N) $*" | tee -a "$out/events.txt"; }

for n in 1 2 3; do start_replica "$n"; done
LB_GRPC=$lb_grpc LB_HTTP=$lb_http \
R1_HOST=127.0.0.1 R1_GRPC=$(grpc_port 1) R1_HTTP=$(http_port 1) \
R2_HOST=127.0.0.1 R2_GRPC=$(grpc_port 2) R2_HTTP=$(http_port 2) \
R3_HOST=127.0.0.1 R3_GRPC=$(grpc_port 3) R3_HTTP=$(http_port 3) \
    haproxy -db -f "$root/deploy/haproxy.cfg" > "$out/haproxy.log" 2>&1 &
pids+=($!)
sleep 1.5 # two health checks: every replica up

load() { # name, then the load test's target options
    local name=$1
    shift
    "$bin/hmdposer-loadtest" run --sessions 8 --duration-s "$duration" --rate-hz 90 \
        --json "$out/$name.json" "$@" > "$out/$name.txt" 2>&1 &
    loads+=($!)
}
loads=()
stamp "load starts: ${duration} s"
load grpc --url "grpc://$lb_grpc"
load ws --url "ws://$lb_http/v1/track" --binary
load relay --url "grpc://$lb_grpc" --sessions-per-stream 4

# The moves, spread over the run: a rolling restart, then a crash.
step=$((duration / 6))
for n in 1 2 3; do
    sleep "$step"
    stamp "r$n: SIGTERM (rolling restart)"
    stop_replica "$n" TERM
    start_replica "$n"
    stamp "r$n: back"
done
sleep "$step"
stamp "r2: SIGKILL"
stop_replica 2 KILL
start_replica 2
stamp "r2: back"

status=0
for pid in "${loads[@]}"; do wait "$pid" || status=1; done
stamp "load ends"
for name in grpc ws relay; do
    echo "== $name"
    grep -E "^all:|migrations|latency|late|server CPU" "$out/$name.txt" || cat "$out/$name.txt"
    # Which errors, not only how many: the sessions' first error messages and how they closed.
    python3 - "$out/$name.json" <<'PY' || true
import json, sys
report = json.load(open(sys.argv[1]))
for s in report.get("per_session", []):
    if s.get("errors") or not s.get("clean_close", True) or s.get("refused"):
        print(f"  session {s['index']}: errors {s.get('errors')} {s.get('error_samples')}, "
              f"closed {s.get('closed')!r}, refused {s.get('refused')}, notices {s.get('notices', [])[-3:]}")
PY
done
echo "CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2); flags:" \
    "$(grep -m1 '^flags' /proc/cpuinfo | grep -oE 'avx512[a-z_]*|avx2|fma|amx[a-z_]*|avx_vnni' | sort -u | tr '\n' ' ')"
exit $status
