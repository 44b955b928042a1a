#!/bin/bash
# A soak of three replicas behind HAProxy and Redis under the load test, on one machine:
# 8 gRPC Track sessions, 8 WebSocket (protobuf) sessions and 8 TrackMany channels (two relay
# streams of 4), streaming in real time at 90 Hz for DURATION seconds, while every replica in
# turn drains (SIGTERM) and comes back, and then one is killed (SIGKILL) and comes back.
# The load tests' reports (migrations, longest pose gap, continuity) are in OUT/*.txt|json.
#
#   cargo build --release --workspace --bins
#   tools/scale-out/soak.sh [DURATION_S=180] [OUT=/tmp/hmdposer-soak]
#
# Needs redis-server and haproxy (Debian packages). Loopback ports 51001-51003 (gRPC),
# 8101-8103 (HTTP), 50061 and 8090 (the balancer), 6390 (Redis) must be free.
set -euo pipefail
duration=${1:-180}
out=${2:-/tmp/hmdposer-soak}
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=$root/target/release
mkdir -p "$out"
rm -f "$out"/*.txt "$out"/*.json "$out"/*.log

pids=()
cleanup() { for pid in "${pids[@]}" ${replica_pids[@]+"${replica_pids[@]}"}; do kill -9 "$pid" 2>/dev/null || true; done; }
trap cleanup EXIT

head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' > "$out/session.key"
echo >> "$out/session.key"
redis-server --port 6390 --bind 127.0.0.1 --save "" --appendonly no > "$out/redis.log" 2>&1 &
pids+=($!)

declare -A replica_pids
start_replica() {
    local n=$1
    "$bin/hmdposer" serve --grpc-addr "127.0.0.1:5100$n" --http-addr "127.0.0.1:810$n" \
        --workers 1 --session-key-file "$out/session.key" \
        --snapshot-store redis://127.0.0.1:6390/0 >> "$out/r$n.log" 2>&1 &
    replica_pids[$n]=$!
    for _ in $(seq 1 200); do
        curl -sf "http://127.0.0.1:810$n/readyz" > /dev/null && return 0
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
LB_GRPC=127.0.0.1:50061 LB_HTTP=127.0.0.1:8090 \
R1_HOST=127.0.0.1 R1_GRPC=51001 R1_HTTP=8101 R2_HOST=127.0.0.1 R2_GRPC=51002 R2_HTTP=8102 \
R3_HOST=127.0.0.1 R3_GRPC=51003 R3_HTTP=8103 \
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
load grpc --url grpc://127.0.0.1:50061
load ws --url ws://127.0.0.1:8090/v1/track --binary
load relay --url grpc://127.0.0.1:50061 --sessions-per-stream 4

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
done
echo "CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2); flags:" \
    "$(grep -m1 '^flags' /proc/cpuinfo | grep -oE 'avx512[a-z_]*|avx2|fma|amx[a-z_]*|avx_vnni' | sort -u | tr '\n' ' ')"
exit $status
