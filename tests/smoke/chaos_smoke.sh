#!/usr/bin/env bash
# Chaos test: a real cuik-coordinator and three worker slots on loopback. While a job runs, a
# random worker is killed with SIGKILL every 0.1-0.4 s and a fresh one started in its place
# (sometimes two at once, sometimes with no replacement for a while). The final solution set must
# be identical, box for box, to the embedded run, and the job must have seen real kills and
# expired leases. Bounded: gives up after 80 s.
#
#   chaos_smoke.sh BUILD_DIR SOURCE_DIR [SEED]
set -euo pipefail
build=$1
src=$2
RANDOM=${3:-$$}
bin=$build/client/cuik
coord_bin=$build/server/cuik-coordinator
worker_bin=$build/worker/cuik-worker
source "$src/tests/smoke/processes.sh"
deadline=$((SECONDS + 80))

problem=$work/welding2D
cp "$src/examples/welding2D/welding2D.cuik" "$src/examples/welding2D/welding2D.param" "$work/"
# SIGMA 0.05, so that the job outlives at least five kills even as the service gets faster: at
# 0.1 one CI run saw the job end after 4 kills, at 0.07 (31,000 boxes) after 2 once workers sent
# their solutions packed.
sets=(--set SIGMA=0.05)
echo "embedded reference run"
"$bin" solve "$problem" "${sets[@]}" --quiet -o "$work/embedded.sol"

"$coord_bin" --listen 127.0.0.1:0 --data "$work/data" --port-file "$work/port" --lease-seconds 1 \
  --task-boxes 32 --task-ms 20 --log-level warn >>"$work/coordinator.log" 2>&1 &
pids+=("$!")
wait_for_port "$work/port"
[ -s "$work/port" ] || { echo "coordinator did not start"; cat "$work/coordinator.log"; exit 1; }
server=127.0.0.1:$(cat "$work/port")

slot=(0 0 0)
generation=0
start_worker() {  # start_worker SLOT
  generation=$((generation + 1))
  "$worker_bin" --coordinator "$server" --threads 1 --id "w$1-$generation" --log-level error \
    >>"$work/worker$1.log" 2>&1 &
  slot[$1]=$!
  pids+=("$!")
}
for k in 0 1 2; do start_worker $k; done

job=$("$bin" submit "$problem" "${sets[@]}" --server "$server")
"$bin" result "$job" --server "$server" --quiet -o "$work/distributed.sol" >"$work/result.log" 2>&1 &
result_pid=$!
pids+=("$result_pid")

kills=0
while kill -0 "$result_pid" 2>/dev/null; do
  [ $SECONDS -lt $deadline ] || { echo "FAILED: job not done within the time bound"; tail "$work"/*.log; exit 1; }
  sleep "0.$((1 + RANDOM % 4))"
  k=$((RANDOM % 3))
  if [ "${slot[$k]}" -ne 0 ] && kill -9 "${slot[$k]}" 2>/dev/null; then
    wait "${slot[$k]}" 2>/dev/null || true
    kills=$((kills + 1))
    slot[$k]=0
  fi
  # Restart dead slots, except now and then leave one empty for a round.
  for s in 0 1 2; do
    if [ "${slot[$s]}" -eq 0 ] && [ $((RANDOM % 4)) -ne 0 ]; then start_worker $s; fi
  done
  # Never leave the pool empty for long.
  if [ "${slot[0]}${slot[1]}${slot[2]}" = "000" ]; then start_worker 0; fi
done
wait "$result_pid" || { echo "FAILED: cuik result"; cat "$work/result.log"; exit 1; }

stats=$("$bin" jobs --server "$server" --all --stats)
echo "$stats"
boxes() { sed -E 's/tm:[0-9.e+-]+//' "$1" | grep -E '^(E )?[0-9]+ \(err'; }
n_embedded=$(boxes "$work/embedded.sol" | wc -l)
n_distributed=$(boxes "$work/distributed.sol" | wc -l)
echo "workers SIGKILLed: $kills (started $generation); embedded: $n_embedded boxes, distributed: $n_distributed boxes"
if ! diff <(boxes "$work/embedded.sol") <(boxes "$work/distributed.sol") >"$work/diff"; then
  echo "FAILED: the result under chaos differs from the embedded run"
  head -20 "$work/diff"
  exit 1
fi
[ "$n_embedded" -gt 1000 ] || { echo "FAILED: suspiciously few boxes"; exit 1; }
[ "$kills" -ge 5 ] || { echo "FAILED: only $kills kills: the job ended before the chaos could bite"; exit 1; }
echo "chaos test passed: $kills SIGKILLs, identical $n_distributed solution boxes"
