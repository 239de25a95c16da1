#!/usr/bin/env bash
# Checks that the committed front-end bundle (crates/cager-view/assets/viewer.js, embedded in the
# binary) is what viewer/src and the locked npm packages build. Needs Node.js >= 18 with npm;
# installs viewer/node_modules with `npm ci` when it is missing or older than package-lock.json.
set -euo pipefail
cd "$(dirname "$0")"
if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  npm ci --no-audit --no-fund
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
node build.mjs "$tmp/viewer.js"
if ! cmp -s "$tmp/viewer.js" ../crates/cager-view/assets/viewer.js; then
  echo "crates/cager-view/assets/viewer.js does not match viewer/src: run \`npm --prefix viewer run build\` and commit it" >&2
  exit 1
fi
echo "viewer bundle matches its sources"
