#!/usr/bin/env bash
# Bounded load test of `pcmdm serve` on loopback (docs/RELIABILITY.md, "Server under load"):
# builds pcmdm and bench/load_test.cpp into BUILD (default build-rel), starts the server on a free
# port with the shipped model, runs the load, and stops the server. Exit 0 when every answer was
# the correct one, the server survived, and generations after the load equal those before it.
# Every exchange must be answered within TIMEOUT seconds (default 5, the client's budget); the
# report gives p50/p99/max latency per request kind and the share of 503s.
# Usage: [BUILD=DIR] [TIMEOUT=5] scripts/load-test.sh [CLIENTS] [REQUESTS_PER_CLIENT] [ROUNDS]   (default 24 40 3)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD:-build-rel}
model=${MODEL:-models/default}
clients=${1:-24} requests=${2:-40} rounds=${3:-3}
[ -f "$build/CMakeCache.txt" ] || cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target pcmdm pcmdm_load_test -j"$(nproc)" >/dev/null

log=$(mktemp)
"$build/pcmdm" serve --model "$model" --port 0 --quiet >"$log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true; rm -f "$log"' EXIT
port=""
for _ in $(seq 600); do  # the model loads in a few seconds
  port=$(sed -n 's|^pcmdm serve: http://[^:]*:\([0-9]*\)/.*|\1|p' "$log")
  [ -n "$port" ] && break
  kill -0 "$server" 2>/dev/null || { cat "$log" >&2; exit 1; }
  sleep 0.1
done
[ -n "$port" ] || { echo "load-test.sh: the server did not start" >&2; exit 1; }
echo "load-test.sh: pcmdm serve (pid $server) on port $port, model $model"
rc=0
"$build/pcmdm_load_test" --port "$port" --pid "$server" --clients "$clients" --requests "$requests" \
  --rounds "$rounds" --timeout "${TIMEOUT:-5}" || rc=$?
kill -0 "$server" 2>/dev/null || { echo "load-test.sh: the server died" >&2; cat "$log" >&2; exit 1; }
exit $rc
