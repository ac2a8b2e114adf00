#!/usr/bin/env bash
# Installs the Debian packages Cuik builds against. Safe to re-run: packages already present are
# skipped, so on a prepared machine it costs one dpkg query.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler
  libeigen3-dev libglpk-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev
  libcli11-dev nlohmann-json3-dev libsqlite3-dev libssl-dev libfcl-dev
  libjemalloc-dev  # the coordinator's allocator
  iproute2 openssl python3-yaml sqlite3
  chromium  # the browser test of cuik view (tests/browser/)
  libcairo2-dev assimp-utils  # PNG plots; assimp checks the mesh files in tests
)
# cuik view embeds three.js from npm (client/viewer/): Debian's node and npm, unless some node
# with its npm is already installed (NodeSource's nodejs bundles npm and conflicts with Debian's).
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)
# --fuzz: also clang and its libFuzzer/ASan runtimes, for tests/fuzz/run_fuzzers.sh.
if [ "${1:-}" = --fuzz ]; then
  packages+=(clang libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The viewer's npm packages, pinned by client/viewer/package-lock.json (absent when only this
# script is copied, as in the Docker build: CMake's configure step then runs `npm ci`).
viewer="$(dirname "$0")/../client/viewer"
if [ -f "$viewer/install.sh" ]; then bash "$viewer/install.sh"; fi
