#!/usr/bin/env bash
# Remakes docs/img/viewer_after.png (this viewer) and docs/img/viewer_before.png (the viewer of
# git revision BEFORE, default 4e8b1bf, served by this server) of the demo's fit at frame 6.
# Needs cargo, Node.js with viewer/node_modules (npm ci) and Chromium.
set -euo pipefail
cd "$(dirname "$0")/../.."
before="${1:-4e8b1bf}"
cargo build -q -p cager-cli
tmp="$(mktemp -d)"
trap 'kill "${pid:-}" 2>/dev/null || true; rm -rf "$tmp"' EXIT
target/debug/cager demo -o "$tmp/faerie.cager" > /dev/null
target/debug/cager view "$tmp/faerie.cager" --frames crates/cager-cli/assets/faerie.md2 --no-open > "$tmp/url" 2> /dev/null &
pid=$!
until [ -s "$tmp/url" ]; do sleep 0.2; done
url="$(head -1 "$tmp/url" | awk '{print $3}')"
mkdir "$tmp/old"
git show "$before:viewer/index.html" > "$tmp/old/index.html"
git show "$before:crates/cager-view/assets/viewer.js" > "$tmp/old/viewer.js"
(cd viewer && node test/shot.mjs "$url" ../docs/img/viewer_after.png 6)
(cd viewer && node test/shot.mjs "$url" ../docs/img/viewer_before.png 6 "$tmp/old")
echo "wrote docs/img/viewer_after.png docs/img/viewer_before.png"
