#!/usr/bin/env bash
# Distributed smoke test: a real cuik-coordinator and cuik-worker processes on loopback. A job is
# submitted with the CLI; one worker is killed with SIGKILL mid-job and a new one started; the
# coordinator is killed with SIGKILL and restarted on the same job store. The final solution set
# must be identical, box for box, to the embedded run of the same problem.
#
#   distributed_smoke.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
bin=$build/client/cuik
coord_bin=$build/server/cuik-coordinator
worker_bin=$build/worker/cuik-worker
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
deadline=$((SECONDS + 240))

problem=$work/welding2D
cp "$src/examples/welding2D/welding2D.cuik" "$src/examples/welding2D/welding2D.param" "$work/"
sets=(--set SIGMA=0.1)

start_coordinator() {
  rm -f "$work/port"
  "$coord_bin" --listen 127.0.0.1:${1:-0} --data "$work/data" --port-file "$work/port" \
    --lease-seconds 2 --task-boxes 64 --task-ms 30 --log-level warn >>"$work/coordinator.log" 2>&1 &
  coord=$!
  pids+=("$coord")
  for _ in $(seq 100); do [ -s "$work/port" ] && break; sleep 0.05; done
  [ -s "$work/port" ] || { echo "coordinator did not start"; cat "$work/coordinator.log"; exit 1; }
  port=$(cat "$work/port")
}
start_worker() {
  "$worker_bin" --coordinator 127.0.0.1:$port --threads 1 --id "w$1" --log-level warn >>"$work/worker$1.log" 2>&1 &
  pids+=("$!")
  eval "worker$1=$!"
}
boxes_processed() {
  "$bin" jobs --server 127.0.0.1:$port --all | awk -v j="$job" '$1 == j {print $4}'
}
wait_for_progress() {  # until the job has processed more than $1 boxes
  while [ $SECONDS -lt $deadline ]; do
    local n; n=$(boxes_processed || echo 0)
    [ "${n:-0}" -gt "$1" ] && return 0
    sleep 0.1
  done
  echo "no progress past $1 boxes"; exit 1
}

echo "embedded reference run"
"$bin" solve "$problem" "${sets[@]}" --quiet -o "$work/embedded.sol"

start_coordinator
start_worker 1
start_worker 2
job=$("$bin" submit "$problem" "${sets[@]}" --server 127.0.0.1:$port)
echo "job $job on port $port"

wait_for_progress 3000
echo "SIGKILL worker 1, start worker 3"
kill -9 "$worker1"
start_worker 3

wait_for_progress 9000
echo "SIGKILL coordinator, restart on the same store and port"
kill -9 "$coord"
wait "$coord" 2>/dev/null || true
start_coordinator "$port"

"$bin" result "$job" --server 127.0.0.1:$port --quiet -o "$work/distributed.sol"
"$bin" jobs --server 127.0.0.1:$port --all --stats

boxes() { sed -E 's/tm:[0-9.e+-]+//' "$1" | grep -E '^(E )?[0-9]+ \(err'; }
n_embedded=$(boxes "$work/embedded.sol" | wc -l)
n_distributed=$(boxes "$work/distributed.sol" | wc -l)
echo "embedded: $n_embedded boxes, distributed: $n_distributed boxes"
if ! diff <(boxes "$work/embedded.sol") <(boxes "$work/distributed.sol") >"$work/diff"; then
  echo "FAILED: the distributed result differs from the embedded run"
  head -20 "$work/diff"
  exit 1
fi
[ "$n_embedded" -gt 1000 ] || { echo "FAILED: suspiciously few boxes"; exit 1; }
echo "distributed smoke test passed: identical $n_distributed solution boxes"
