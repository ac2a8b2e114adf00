#!/usr/bin/env bash
# collect-runtime.sh OUT BINARY...: copies each binary to OUT/bin and every shared library it loads
# (per ldd) to OUT/lib, except the C runtime, which the runtime image's own libc6 provides (both
# stages are Debian bookworm, so the versions match). Binaries lose their debug sections.
set -euo pipefail
out=$1
shift
mkdir -p "$out/bin" "$out/lib"
for bin in "$@"; do
  install -m 0755 "$bin" "$out/bin/"
  # RelWithDebInfo: keep the symbols (readable backtraces), drop the debug sections (~90 %).
  strip --strip-debug "$out/bin/$(basename "$bin")"
  ldd "$bin" | awk '/=> \// {print $3}' | while read -r lib; do
    case "$(basename "$lib")" in
      libc.so.*|libm.so.*|libpthread.so.*|libdl.so.*|librt.so.*|ld-linux*|libgcc_s.so.*) ;;
      *) cp -L -n "$lib" "$out/lib/" ;;
    esac
  done
done
# A binary that cannot find a library fails the build here, not at the first pod start.
for bin in "$out"/bin/*; do
  if LD_LIBRARY_PATH="$out/lib" ldd "$bin" | grep -q 'not found'; then
    echo "collect-runtime: $bin has unresolved libraries" >&2
    exit 1
  fi
done
echo "collect-runtime: $(ls "$out/bin" | wc -l) binaries, $(ls "$out/lib" | wc -l) libraries"
