#!/usr/bin/env bash
# ViewerBrowserTest: writes a viewer of examples/fourbar (its world, its solution boxes and the
# path of a full crank turn) with `cuik view`, then checks it in headless Chromium
# (viewer_check.cjs).
#   viewer_browser_test.sh CUIK SOURCE_DIR WORK_DIR [SCREENSHOT.png [X,Y,Z]]
# also saves a screenshot of the page (docs/images/viewer-fourbar.png), projected on X,Y,Z.
set -euo pipefail
cuik=$1 src=$2 work=$3 shot=${4:-} vars=${5:-}
here=$src/tests/browser
rm -rf "$work" && mkdir -p "$work"
command -v node >/dev/null || { echo "FAIL: node not found (deploy/install-deps.sh installs nodejs)"; exit 1; }
[ -d "$src/client/viewer/node_modules/playwright-core" ] ||
  { echo "FAIL: playwright-core missing: run client/viewer/install.sh (deploy/install-deps.sh does)"; exit 1; }

cp "$src"/examples/fourbar/fourbar.world "$src"/examples/fourbar/fourbar.param "$work"/
node "$here/fourbar_path.cjs" "$work/crank.joints" 72
"$cuik" convert "$work/fourbar.world" "$work/crank.joints" "$work/crank.links" 2>/dev/null
# The _path.sol of these configurations: header `ns nvs 0 0`, then one step per line.
awk 'NR==1{n=NF} {rows[NR]=$0} END{print NR, n, 0, 0; for(i=1;i<=NR;i++) print rows[i]}' \
  "$work/crank.links" > "$work/fourbar_path.sol"
# The solution boxes too (both assembly modes: two closed curves of boxes).
"$cuik" solve "$work/fourbar.world" >/dev/null
"$cuik" view --world "$work/fourbar.world" --boxes "$work/fourbar.sol" --path "$work/fourbar_path.sol" \
  ${vars:+--vars "$vars"} --out "$work/fourbar.html"
timeout 75 node "$here/viewer_check.cjs" "$work/fourbar.html" ${shot:+"$shot"}
