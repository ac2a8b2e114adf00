#!/usr/bin/env bash
# Distributed smoke test: a real cuik-coordinator and cuik-worker processes on loopback. A job is
# submitted with the CLI; one worker is killed with SIGKILL mid-job and a new one started; the
# coordinator is killed with SIGKILL and restarted on the same job store. The final solution set
# must be identical, box for box, to the embedded run of the same problem.
#
# Where the machine allows it (root, iproute2), the coordinator and each worker run in network
# namespaces of their own, joined by veth pairs (10.231.K.1 coordinator side, 10.231.K.2 worker
# K side), so the traffic really crosses a network interface; otherwise everything is on loopback.
#
#   distributed_smoke.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
bin=$build/client/cuik
coord_bin=$build/server/cuik-coordinator
worker_bin=$build/worker/cuik-worker
source "$src/tests/smoke/processes.sh"
namespaces=()
extra_cleanup() {
  for ns in "${namespaces[@]}"; do ip netns del "$ns" 2>/dev/null || true; done
}
deadline=$((SECONDS + 240))

# Network namespaces: cns (coordinator and CLI) and one per worker, linked by veth pairs.
cns=cuikc$$
use_netns=0
if [ "$(id -u)" -eq 0 ] && command -v ip >/dev/null && ip netns add "$cns" 2>/dev/null; then
  namespaces+=("$cns")
  ip netns exec "$cns" ip link set lo up
  use_netns=1
  for k in 1 2 3; do
    ns=cuikw$k-$$
    ip netns add "$ns"
    namespaces+=("$ns")
    ip link add "cv$k-$$" type veth peer name "wv$k-$$"
    ip link set "cv$k-$$" netns "$cns"
    ip link set "wv$k-$$" netns "$ns"
    ip netns exec "$cns" ip addr add 10.231.$k.1/30 dev "cv$k-$$"
    ip netns exec "$cns" ip link set "cv$k-$$" up
    ip netns exec "$ns" ip addr add 10.231.$k.2/30 dev "wv$k-$$"
    ip netns exec "$ns" ip link set "wv$k-$$" up
    ip netns exec "$ns" ip link set lo up
  done
  echo "network namespaces: coordinator in $cns, workers in cuikw{1,2,3}-$$"
else
  echo "network namespaces unavailable: everything on loopback"
fi
in_ns() {  # in_ns NAMESPACE COMMAND...: runs COMMAND in the namespace (foreground)
  local ns=$1
  shift
  if [ $use_netns -eq 1 ]; then ip netns exec "$ns" "$@"; else "$@"; fi
}
spawn() {  # spawn NAMESPACE LOG COMMAND...: starts COMMAND in the background; $! is its own pid
  local ns=$1 log=$2
  shift 2
  if [ $use_netns -eq 1 ]; then
    (exec ip netns exec "$ns" "$@" >>"$log" 2>&1) &
  else
    (exec "$@" >>"$log" 2>&1) &
  fi
}
kill_hard() {  # SIGKILL a process and check it is gone
  kill -9 "$1"
  wait "$1" 2>/dev/null || true
  if kill -0 "$1" 2>/dev/null; then echo "FAILED: process $1 survived SIGKILL"; exit 1; fi
}

problem=$work/welding2D
cp "$src/examples/welding2D/welding2D.cuik" "$src/examples/welding2D/welding2D.param" "$work/"
sets=(--set SIGMA=0.1)

start_coordinator() {
  rm -f "$work/port"
  spawn "$cns" "$work/coordinator.log" "$coord_bin" --listen 0.0.0.0:${1:-0} --data "$work/data" \
    --port-file "$work/port" --lease-seconds 2 --task-boxes 64 --task-ms 30 --log-level warn
  coord=$!
  pids+=("$coord")
  wait_for_port "$work/port"
  [ -s "$work/port" ] || { echo "coordinator did not start"; cat "$work/coordinator.log"; exit 1; }
  port=$(cat "$work/port")
}
start_worker() {
  local address=127.0.0.1
  [ $use_netns -eq 1 ] && address=10.231.$1.1
  spawn "cuikw$1-$$" "$work/worker$1.log" "$worker_bin" --coordinator $address:$port --threads 1 --id "w$1" \
    --log-level warn
  pids+=("$!")
  eval "worker$1=$!"
}
boxes_processed() {
  in_ns "$cns" "$bin" jobs --server 127.0.0.1:$port --all | awk -v j="$job" '$1 == j {print $5}'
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
job=$(in_ns "$cns" "$bin" submit "$problem" "${sets[@]}" --server 127.0.0.1:$port)
echo "job $job on port $port"

wait_for_progress 3000
echo "SIGKILL worker 1, start worker 3"
kill_hard "$worker1"
start_worker 3

wait_for_progress 9000
echo "SIGKILL coordinator, restart on the same store and port"
kill_hard "$coord"
start_coordinator "$port"

in_ns "$cns" "$bin" result "$job" --server 127.0.0.1:$port --quiet -o "$work/distributed.sol"
in_ns "$cns" "$bin" jobs --server 127.0.0.1:$port --all --stats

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
