#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + libFuzzer, in BUILD_DIR, default build-fuzz)
# and runs each for SECONDS (default 30), its corpus seeded from examples/. A crash leaves its
# input in BUILD_DIR/artifacts/ and makes the script fail.
#
#   tests/fuzz/run_fuzzers.sh [SECONDS] [BUILD_DIR] [TARGET...]
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
seconds=${1:-30}
build=${2:-$src/build-fuzz}
shift $(( $# > 2 ? 2 : $# )) || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(cuik_reader param_reader world_reader sol_reader submit_job)
command -v clang++ >/dev/null || { echo "run_fuzzers: clang++ not found (deploy/install-deps.sh --fuzz)"; exit 1; }

cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,fuzzer-no-link -fno-omit-frame-pointer" \
  -DCUIK_BUILD_FUZZERS=ON -DCUIK_BUILD_TESTS=OFF -DCUIK_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j2 --target "${targets[@]/%/_fuzz}"

seed() {  # seed TARGET: the corpus folder, filled from the examples on first use
  local dir=$build/corpus/$1 pattern
  case $1 in
    cuik_reader|submit_job) pattern='*.cuik' ;;
    param_reader) pattern='*.param' ;;
    world_reader) pattern='*.world' ;;
    sol_reader) pattern='*.sol' ;;
  esac
  mkdir -p "$dir"
  find "$src/examples" "$src/tests/fuzz/seeds" -name "$pattern" -size -64k -exec cp -n {} "$dir/" \;
  if [ "$1" = submit_job ]; then  # problem + 0xff + its .param, where one exists
    for f in "$src"/examples/*/*.cuik; do
      p=${f%.cuik}.param
      [ -f "$p" ] && { cat "$f"; printf '\xff'; cat "$p"; } >"$dir/$(basename "$f").with-param"
    done
  fi
  echo "$dir"
}

mkdir -p "$build/artifacts"
status=0
for t in "${targets[@]}"; do
  corpus=$(seed "$t")
  echo "== $t: ${seconds}s, corpus $(ls "$corpus" | wc -l) files"
  if ! "$build/tests/fuzz/${t}_fuzz" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=16384 -artifact_prefix="$build/artifacts/${t}-" -print_final_stats=1 \
      >"$build/${t}.log" 2>&1; then
    echo "FAILED: $t (log $build/${t}.log)"
    grep -E "ERROR|==[0-9]+==|#[0-9]+ " "$build/${t}.log" | head -20
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/${t}.log" | sed "s/^/  $t /"
done
exit $status
