#!/usr/bin/env bash
# Atlas and planning jobs on the real service against the local commands: a cuik-coordinator and
# W cuik-worker processes (1 thread each) on loopback; for each example and batch, the wall time
# of `cuik atlas --server` (median of R runs) next to `cuik atlas --batch` here, and the time of a
# 20-attempt planning job against 20 local `cuik plan` runs. Prints a table; checks the atlases
# are identical.
#
#   atlas_service_bench.sh BUILD_DIR SOURCE_DIR [WORKERS] [RUNS]
set -euo pipefail
build=$1
src=$2
workers=${3:-2}
runs=${4:-3}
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
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null 2>&1; t1=$(date +%s.%N); awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {print a / b}'; }

echo "workers: $workers (1 thread each); load: $(cut -d' ' -f1-3 /proc/loadavg)"
printf "%-28s %6s %12s %12s %8s %s\n" "atlas" "batch" "service s" "local s" "ratio" "same atlas"
for e in welding2D cyclooctane; do
  cp "$src/examples/$e/$e".{cuik,param,links} "$work/"
  for batch in 1 16 64; do
    svc=$(for r in $(seq "$runs"); do seconds "$bin" atlas "$work/$e.cuik" --batch $batch --server "$server" -o "$work/s.atlas"; done | median)
    loc=$(for r in $(seq "$runs"); do seconds "$bin" atlas "$work/$e.cuik" --batch $batch -o "$work/l.atlas"; done | median)
    same=$(cmp -s "$work/s.atlas" "$work/l.atlas" && echo yes || echo NO)
    printf "%-28s %6d %12.3f %12.3f %8.2f %s\n" "$e" "$batch" "$svc" "$loc" "$(ratio "$svc" "$loc")" "$same"
  done
done

cp -r "$src/examples/welding_plan" "$work/"
q="$work/welding_plan/welding_plan.world"
svc=$(seconds "$bin" plan "$q" --no-collisions --server "$server" --attempts 20)
loc=$(seconds bash -c "for s in \$(seq 1 20); do '$bin' plan '$q' --no-collisions --seed \$s; done")
printf "%-28s %6s %12.3f %12.3f %8.2f\n" "plan welding (20 attempts)" "-" "$svc" "$loc" "$(ratio "$svc" "$loc")"
