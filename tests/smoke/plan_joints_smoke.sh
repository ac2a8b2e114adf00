#!/usr/bin/env bash
# What `cuik plan/atlas --server` accepts beyond the scalar equations, on real processes (a
# cuik-coordinator and two cuik-worker processes): welding_plan with REPRESENTATION = JOINTS (the
# beam checked by forward kinematics) as a planning job and as an atlas job, and the five-bar leg
# with --avoid-singularities. Every file the command writes (NAME_path.sol, NAME.rrt, NAME.atlas,
# or the atlas) must be identical, byte for byte, to the local command's for the same seed, and
# `cuik result JOB` writes them again. Bounded: gives up after 120 s; cleans up every process.
#
#   plan_joints_smoke.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
bin=$build/client/cuik
source "$src/tests/smoke/processes.sh"
deadline=$((SECONDS + 120))

"$build/server/cuik-coordinator" --listen 127.0.0.1:0 --data "$work/data" --port-file "$work/port" --lease-seconds 5 --log-level warn \
  >"$work/coordinator.log" 2>&1 &
pids+=("$!")
wait_for_port "$work/port"
[ -s "$work/port" ] || { echo "coordinator did not start"; cat "$work/coordinator.log"; exit 1; }
server=127.0.0.1:$(cat "$work/port")
for w in 1 2; do
  "$build/worker/cuik-worker" --coordinator "$server" --threads 1 --id "w$w" --log-level error >>"$work/worker$w.log" 2>&1 &
  pids+=("$!")
done

# same_outputs NAME EXAMPLE FILES -- ARGS: `cuik plan ARGS` here (seed 1) and with --server
# (attempts 1, seed 1) in two copies of the example; FILES must be identical.
same_outputs() {
  local name=$1 example=$2 files=$3
  shift 4
  mkdir -p "$work/$name/local" "$work/$name/service" "$work/$name/result"
  for d in local service result; do cp "$src/examples/$example/$example".{world,param,joints} "$work/$name/$d/"; done
  (cd "$work/$name/local" && "$bin" plan "$example.world" --seed 1 "$@") >"$work/$name/local.log" 2>&1 ||
    { echo "FAILED: local $name"; cat "$work/$name/local.log"; exit 1; }
  (cd "$work/$name/service" && timeout $((deadline - SECONDS)) "$bin" plan "$example.world" --seed 1 "$@" \
    --server "$server") >"$work/$name/service.log" 2>&1 ||
    { echo "FAILED: $name on the service"; cat "$work/$name/service.log" "$work/coordinator.log"; exit 1; }
  local job
  job=$(grep -o 'planning job [^ ]*' "$work/$name/service.log" | awk '{print $3}')
  (cd "$work/$name/result" && "$bin" result "$job" --server "$server") >"$work/$name/result.log" 2>&1 ||
    { echo "FAILED: cuik result $job"; cat "$work/$name/result.log"; exit 1; }
  for f in $files; do
    cmp "$work/$name/local/$f" "$work/$name/service/$f" || { echo "FAILED: $name: $f differs"; exit 1; }
    cmp "$work/$name/local/$f" "$work/$name/result/$f" || { echo "FAILED: $name: cuik result's $f differs"; exit 1; }
  done
  grep -h "seed 1:\|sigma_min" "$work/$name/service.log" || true
  echo "$name: $files identical to the local run"
}

same_outputs joints welding_plan "welding_plan_path.sol welding_plan.rrt welding_plan.atlas" -- \
  --set REPRESENTATION=JOINTS
grep -q "collisions checked" "$work/joints/local.log" || { echo "FAILED: the JOINTS run did not check collisions"; exit 1; }
"$bin" check "$work/joints/local/welding_plan.world" "$work/joints/service/welding_plan_path.sol" \
  --set REPRESENTATION=JOINTS >"$work/check.log" 2>&1 || { echo "FAILED: cuik check"; cat "$work/check.log"; exit 1; }

same_outputs avoid fivebar_avoid "fivebar_avoid_path.sol fivebar_avoid.rrt fivebar_avoid.atlas" -- \
  --avoid-singularities --inputs thigh1.rz,thigh2.rz --singular-margin 0.1
"$bin" check "$work/avoid/local/fivebar_avoid.world" "$work/avoid/service/fivebar_avoid_path.sol" \
  --inputs thigh1.rz,thigh2.rz --singular-margin 0.1 >"$work/check.log" 2>&1 ||
  { echo "FAILED: cuik check with the margin"; cat "$work/check.log"; exit 1; }

w=$work/joints/local/welding_plan.world
"$bin" atlas "$w" --set REPRESENTATION=JOINTS --batch 8 -o "$work/local.atlas" >/dev/null
timeout $((deadline - SECONDS)) "$bin" atlas "$w" --set REPRESENTATION=JOINTS --batch 8 --server "$server" \
  -o "$work/service.atlas" >/dev/null
cmp "$work/local.atlas" "$work/service.atlas" || { echo "FAILED: the service's JOINTS atlas differs"; exit 1; }
echo "PASSED: JOINTS path, tree and atlas; margin-keeping five-bar path; JOINTS atlas: all identical"
