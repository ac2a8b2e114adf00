#!/usr/bin/env bash
# Planning and atlas jobs with collisions (welding_plan, the beam checked) on the real service
# against the local commands: a cuik-coordinator and W cuik-worker processes (1 thread each) on
# loopback. Rows: an A-attempt planning job (`cuik plan --server --attempts A`, median of R runs)
# against A local `cuik plan --seed S` processes, with and without collisions; and the atlas of
# the world with collisions (`cuik atlas --batch 8`). Checks that the service's path is the local
# one of the lowest successful seed (path, tree and planner atlas) and that the atlases are
# identical. EXTRA is passed to every command, e.g. "--set REPRESENTATION=JOINTS".
#
#   plan_collision_bench.sh BUILD_DIR SOURCE_DIR [WORKERS] [ATTEMPTS] [RUNS] [EXTRA]
set -euo pipefail
build=$1
src=$2
workers=${3:-2}
attempts=${4:-8}
runs=${5:-3}
extra=${6:-}
bin=$build/client/cuik
source "$src/tests/smoke/processes.sh"
"$build/server/cuik-coordinator" --listen 127.0.0.1:0 --data "$work/data" --port-file "$work/port" --log-level warn \
  >"$work/coordinator.log" 2>&1 &
pids+=("$!")
wait_for_port "$work/port"
server=127.0.0.1:$(cat "$work/port")
for w in $(seq "$workers"); do
  "$build/worker/cuik-worker" --coordinator "$server" --threads 1 --id "w$w" --log-level error >/dev/null 2>&1 &
  pids+=("$!")
done
sleep 0.5
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null 2>&1 || true; t1=$(date +%s.%N); awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {print a / b}'; }

mkdir -p "$work/l" "$work/s"
for d in l s; do cp "$src"/examples/welding_plan/welding_plan.{world,param,joints} "$work/$d/"; done
echo "workers: $workers (1 thread each); attempts: $attempts; options: ${extra:-none}; load: $(cut -d' ' -f1-3 /proc/loadavg)"
printf "%-50s %12s %12s %8s %s\n" "job" "service s" "local s" "ratio" "same result"
for flag in "$extra" "$extra --no-collisions"; do
  svc=$(for r in $(seq "$runs"); do
          seconds "$bin" plan "$work/s/welding_plan.world" $flag --server "$server" --attempts "$attempts"; done | median)
  loc=$(for r in $(seq "$runs"); do
          seconds bash -c "for s in \$(seq 1 $attempts); do '$bin' plan '$work/l/welding_plan.world' $flag --seed \$s; done"
        done | median)
  # The local path of the lowest successful seed.
  for s in $(seq 1 "$attempts"); do "$bin" plan "$work/l/welding_plan.world" $flag --seed "$s" >/dev/null 2>&1 && break; done
  same=$(cmp -s "$work/l/welding_plan_path.sol" "$work/s/welding_plan_path.sol" &&
         cmp -s "$work/l/welding_plan.rrt" "$work/s/welding_plan.rrt" &&
         cmp -s "$work/l/welding_plan.atlas" "$work/s/welding_plan.atlas" && echo yes || echo NO)
  printf "%-50s %12.3f %12.3f %8.2f %s\n" "plan welding_plan ${flag:-(collisions)}" "$svc" "$loc" "$(ratio "$svc" "$loc")" "$same"
done
svc=$(for r in $(seq "$runs"); do seconds "$bin" atlas "$work/s/welding_plan.world" $extra --batch 8 --server "$server" -o "$work/s.atlas"; done | median)
loc=$(for r in $(seq "$runs"); do seconds "$bin" atlas "$work/l/welding_plan.world" $extra --batch 8 -o "$work/l.atlas"; done | median)
same=$(cmp -s "$work/s.atlas" "$work/l.atlas" && echo yes || echo NO)
printf "%-50s %12.3f %12.3f %8.2f %s\n" "atlas welding_plan $extra (collisions)" "$svc" "$loc" "$(ratio "$svc" "$loc")" "$same"
