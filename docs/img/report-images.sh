#!/usr/bin/env bash
# Remakes the report images shown in docs/report.md from the shared crane capture:
#   bash docs/img/report-images.sh [path/to/cager]
# (default: target/release/cager, built when missing). Needs ../shared/data.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
cager=${1:-$repo/target/release/cager}
[ -x "$cager" ] || cargo build --release -p cager-cli --manifest-path "$repo/Cargo.toml"
data=$repo/../shared/data
img=$repo/docs/img
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$cager" fit --frames "$data/sequences/crane" --cage "$data/cages/crane_f0_nestedcage_500.obj" \
  -o "$work/crane.cager" > /dev/null
# Frame 49 (one of the three frames a default report shows), small panels to keep the repo lean:
# before (the old fixed azimuth, no cage) and after (the defaults: the front read from the
# data, the cage drawn); the front/side rest view; the error plot with a bound.
small=(--show-frames 49 --panel-width 240 --panel-height 280 --supersample 2)
"$cager" report "$work/crane.cager" -o "$work/before" "${small[@]}" --azimuth 30 \
  --no-cage-overlay > /dev/null
"$cager" report "$work/crane.cager" -o "$work/after" "${small[@]}" --max-error 0.3 > /dev/null
cp "$work/before/frame_0049.png" "$img/report_crane_view_before.png"
cp "$work/after/frame_0049.png" "$img/report_crane_view_after.png"
cp "$work/after/rest.png" "$img/report_crane_rest.png"
cp "$work/after/error.svg" "$img/report_crane_error.svg"
echo "wrote docs/img/report_crane_{view_before,view_after,rest}.png and report_crane_error.svg"
