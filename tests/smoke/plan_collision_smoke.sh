#!/usr/bin/env bash
# Planning with collisions on the real service: `cuik plan --server --attempts N` on welding_plan
# (the beam checked) is submitted to a cuik-coordinator that has no worker yet; the coordinator is
# killed with SIGKILL and restarted on its store (the world's geometry must survive), then two
# cuik-worker processes join. The path, tree and planner atlas written must be identical, byte for
# byte, to `cuik plan --seed S` run here for the lowest seed S that succeeds, and `cuik result JOB`
# on the restarted coordinator writes them again. An atlas of the same world with collisions is
# built on the service and compared with `cuik atlas`. Bounded: gives up after 100 s; cleans up
# every process it starts.
#
#   plan_collision_smoke.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
bin=$build/client/cuik
coord_bin=$build/server/cuik-coordinator
worker_bin=$build/worker/cuik-worker
source "$src/tests/smoke/processes.sh"
deadline=$((SECONDS + 100))
attempts=4

mkdir -p "$work/local" "$work/service" "$work/result"
for d in local service result; do cp "$src"/examples/welding_plan/welding_plan.{world,param,joints} "$work/$d/"; done
seed=0
for s in $(seq 1 $attempts); do
  if "$bin" plan "$work/local/welding_plan.world" --seed "$s" >"$work/local.log" 2>&1; then seed=$s; break; fi
done
[ "$seed" -gt 0 ] || { echo "FAILED: no local seed in 1..$attempts solved"; cat "$work/local.log"; exit 1; }
grep -q "collisions checked" "$work/local.log" || { echo "FAILED: the local run did not check collisions"; exit 1; }
echo "local: seed $seed solved"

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
}
job_id() { "$bin" jobs --server "127.0.0.1:$port" --all 2>/dev/null | awk '$2 == "plan" {print $1}' | tail -1; }

start_coordinator
(cd "$work/service" && exec "$bin" plan welding_plan.world --server "127.0.0.1:$port" --attempts $attempts) \
  >"$work/client.log" 2>&1 &
client=$!
pids+=("$client")
job=""
while [ -z "$job" ]; do
  [ $SECONDS -lt $deadline ] || { echo "FAILED: the job was not submitted"; cat "$work/client.log"; exit 1; }
  job=$(job_id || true)
  sleep 0.05
done
echo "SIGKILL the coordinator with job $job queued (no worker yet)"
kill -9 "$coordinator"
wait "$coordinator" 2>/dev/null || true
start_coordinator
start_worker 1
start_worker 2
while kill -0 "$client" 2>/dev/null; do
  [ $SECONDS -lt $deadline ] || { echo "FAILED: planning not done within the time bound"; tail "$work"/*.log; exit 1; }
  sleep 0.1
done
wait "$client" || { echo "FAILED: cuik plan --server"; cat "$work/client.log" "$work/coordinator.log"; exit 1; }
cat "$work/client.log"
grep -q "^seed $seed:" "$work/client.log" || { echo "FAILED: the service's path is not seed $seed's"; exit 1; }
for f in welding_plan_path.sol welding_plan.rrt welding_plan.atlas; do
  cmp "$work/local/$f" "$work/service/$f" || { echo "FAILED: $f differs from the local one"; exit 1; }
done
(cd "$work/result" && "$bin" result "$job" --server "127.0.0.1:$port") 2>&1
for f in welding_plan_path.sol welding_plan.rrt welding_plan.atlas; do
  cmp "$work/local/$f" "$work/result/$f" || { echo "FAILED: cuik result's $f differs from the local one"; exit 1; }
done
"$bin" check "$work/local/welding_plan.world" "$work/service/welding_plan_path.sol" >"$work/check.log" 2>&1 ||
  { echo "FAILED: cuik check refuses the service's path"; cat "$work/check.log"; exit 1; }

"$bin" atlas "$work/local/welding_plan.world" --batch 8 -o "$work/local.atlas" >/dev/null
"$bin" atlas "$work/local/welding_plan.world" --batch 8 --server "127.0.0.1:$port" -o "$work/service.atlas" >/dev/null
cmp "$work/local.atlas" "$work/service.atlas" || { echo "FAILED: the service's atlas with collisions differs"; exit 1; }
echo "PASSED: seed $seed's collision-free path and tree, through a coordinator SIGKILL; identical atlas"
