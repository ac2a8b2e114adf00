#!/usr/bin/env bash
# The backup procedure of docs/operations.md, checked: while a coordinator and a worker run a
# job, `VACUUM INTO` copies the store; both are then SIGKILLed; a new coordinator started on the
# copy finishes the job, and the result equals the embedded run box for box.
#
#   backup_smoke.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
source "$src/tests/smoke/processes.sh"
command -v sqlite3 >/dev/null || { echo "FAILED: sqlite3 not installed (deploy/install-deps.sh)"; exit 1; }
cp "$src/examples/welding2D/welding2D.cuik" "$src/examples/welding2D/welding2D.param" "$work/"
problem=$work/welding2D
start() {  # start DATA_DIR THREADS: a coordinator and one worker; sets $port
  rm -f "$work/port"
  "$build/server/cuik-coordinator" --listen 127.0.0.1:0 --data "$1" --port-file "$work/port" --lease-seconds 1 \
    --log-level warn >>"$work/coordinator.log" 2>&1 &
  pids+=("$!")
  wait_for_port "$work/port"
  [ -s "$work/port" ] || { echo "coordinator did not start"; cat "$work/coordinator.log"; exit 1; }
  port=$(cat "$work/port")
  "$build/worker/cuik-worker" --coordinator "127.0.0.1:$port" --threads "$2" --log-level error \
    >>"$work/worker.log" 2>&1 &
  pids+=("$!")
}

"$build/client/cuik" solve "$problem" --set SIGMA=0.1 --quiet -o "$work/embedded.sol"
start "$work/data" 1
job=$("$build/client/cuik" submit "$problem" --set SIGMA=0.1 --server "127.0.0.1:$port")
for _ in $(seq 100); do  # wait for some committed solutions, so the copy is mid-job
  n=$(sqlite3 "$work/data/jobs.sqlite" "select (select count(*) from solutions) + (select coalesce(sum(count), 0) from solution_runs)" 2>/dev/null || echo 0)
  [ "${n:-0}" -gt 500 ] && break
  sleep 0.1
done
sqlite3 "$work/data/jobs.sqlite" "VACUUM INTO '$work/backup.sqlite'"
check=$(sqlite3 "$work/backup.sqlite" "PRAGMA integrity_check")
copied=$(sqlite3 "$work/backup.sqlite" "select (select count(*) from solutions) + (select coalesce(sum(count), 0) from solution_runs)")
frontier=$(sqlite3 "$work/backup.sqlite" "select count(*) from nodes")
echo "backup while running: integrity $check, $copied solutions, $frontier frontier boxes"
[ "$check" = ok ] || { echo "FAILED: the backup is not consistent"; exit 1; }
[ "$frontier" -gt 0 ] || { echo "FAILED: the job had finished before the backup"; exit 1; }
for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
wait 2>/dev/null || true
pids=()

mkdir "$work/restored"
cp "$work/backup.sqlite" "$work/restored/jobs.sqlite"
start "$work/restored" 2
timeout 120 "$build/client/cuik" result "$job" --server "127.0.0.1:$port" --quiet -o "$work/restored.sol"
boxes() { sed -E 's/tm:[0-9.e+-]+//' "$1" | grep -E '^(E )?[0-9]+ \(err'; }
if ! diff <(boxes "$work/embedded.sol") <(boxes "$work/restored.sol") >/dev/null; then
  echo "FAILED: the job restored from the backup gives another result"
  exit 1
fi
echo "backup smoke test passed: restored job gives the identical $(boxes "$work/restored.sol" | wc -l) boxes"
