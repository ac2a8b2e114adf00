#!/usr/bin/env bash
# First run on a fresh Debian machine: install what is missing, build, and solve the paper's
# welding robot (two configurations weld the beam at the given point and orientation).
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
cmake --preset default
cmake --build --preset default
./build/client/cuik solve examples/welding0D/welding0D
echo
echo "Solution boxes written to examples/welding0D/welding0D.sol:"
grep -E '^\s*(E )?[0-9]+ \(err:' examples/welding0D/welding0D.sol
