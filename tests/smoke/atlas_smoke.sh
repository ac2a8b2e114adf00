#!/usr/bin/env bash
# Atlas jobs on the real service: a cuik-coordinator and two cuik-worker processes on loopback
# build the cyclooctane atlas (with bifurcation detection) submitted by `cuik atlas --server`.
# Mid-job one worker is killed with SIGKILL and replaced, and the coordinator is killed with
# SIGKILL and restarted on its store. The atlas written must be identical, byte for byte, to
# `cuik atlas --batch` run here. Bounded: gives up after 100 s; cleans up every process.
#
#   atlas_smoke.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
bin=$build/client/cuik
coord_bin=$build/server/cuik-coordinator
worker_bin=$build/worker/cuik-worker
source "$src/tests/smoke/processes.sh"
deadline=$((SECONDS + 100))

cp "$src"/examples/cyclooctane/cyclooctane.{cuik,param,links} "$work/"
problem=$work/cyclooctane.cuik
# R = 0.2 gives about 10,000 charts: enough that both kills land mid-job (at the default R the
# atlas has 671 charts and was finished before the coordinator was killed).
args=(--set DETECT_BIFURCATIONS=2 --set R=0.2 --batch 16)
echo "local reference atlas"
"$bin" atlas "$problem" "${args[@]}" -o "$work/local.atlas" 2>&1 | tee "$work/local.log"
total=$(awk '$1 == "charts:" {print $2}' "$work/local.log")

start_coordinator() {
  rm -f "$work/port"
  "$coord_bin" --listen "127.0.0.1:${port:-0}" --data "$work/data" --port-file "$work/port" --lease-seconds 2 \
    --log-level warn >>"$work/coordinator.log" 2>&1 &
  coordinator=$!
  pids+=("$!")
  for _ in $(seq 200); do [ -s "$work/port" ] && break; sleep 0.05; done
  [ -s "$work/port" ] || { echo "coordinator did not start"; cat "$work/coordinator.log"; exit 1; }
  port=$(cat "$work/port")
}
start_worker() {
  "$worker_bin" --coordinator "127.0.0.1:$port" --threads 1 --id "w$1" --log-level error >>"$work/worker$1.log" 2>&1 &
  pids+=("$!")
  eval "worker$1=$!"
}
start_coordinator
start_worker 1
start_worker 2

"$bin" atlas "$problem" "${args[@]}" --server "127.0.0.1:$port" -o "$work/service.atlas" >"$work/client.log" 2>&1 &
client=$!
pids+=("$client")

rounds() {
  "$bin" jobs --server "127.0.0.1:$port" --all 2>/dev/null | awk '$2 == "atlas" {print $4}' | tail -1
}
wait_for_charts() {  # until the atlas has more than $1 charts
  while [ $SECONDS -lt $deadline ]; do
    local n; n=$(rounds || echo 0)
    [ "${n:-0}" -gt "$1" ] && return 0
    kill -0 "$client" 2>/dev/null || { echo "FAILED: the job ended before the kills"; cat "$work/client.log"; exit 1; }
    sleep 0.05
  done
  echo "FAILED: no progress"; exit 1
}

wait_for_charts $((total / 6))
echo "SIGKILL worker 1 (charts: $(rounds))"
kill -9 "$worker1"
start_worker 3
wait_for_charts $((total / 2))
at_kill=$(rounds)
echo "SIGKILL the coordinator (charts: $at_kill of $total)"
[ "$at_kill" -lt "$total" ] || { echo "FAILED: the atlas was complete before the coordinator kill: nothing tested"; exit 1; }
kill -9 "$coordinator"
wait "$coordinator" 2>/dev/null || true
start_coordinator
echo "coordinator restarted on port $port (charts: $(rounds))"

while kill -0 "$client" 2>/dev/null; do
  [ $SECONDS -lt $deadline ] || { echo "FAILED: atlas not done within the time bound"; tail "$work"/*.log; exit 1; }
  sleep 0.1
done
wait "$client" || { echo "FAILED: cuik atlas --server"; cat "$work/client.log"; exit 1; }
cat "$work/client.log"
"$bin" jobs --server "127.0.0.1:$port" --all --stats
cmp "$work/local.atlas" "$work/service.atlas" || { echo "FAILED: the service's atlas differs from the local one"; exit 1; }
echo "PASSED: identical atlas ($(grep -c . "$work/local.atlas") lines) after a worker and a coordinator SIGKILL"
