#!/usr/bin/env bash
# Installs the viewer's JavaScript dependencies (three.js for `cuik view`, playwright-core for the
# browser test) exactly as package-lock.json pins them. Skipped when that lock is already installed.
set -euo pipefail
cd "$(dirname "$0")"
stamp=node_modules/.cuik-installed-lock
if [ -f "$stamp" ] && cmp -s package-lock.json "$stamp"; then
  echo "viewer: npm packages present"
  exit 0
fi
npm ci --no-audit --no-fund
cp package-lock.json "$stamp"
