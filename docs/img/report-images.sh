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
# Frame 49 (one of the three frames a default report shows) and the error plot with a bound.
"$cager" report "$work/crane.cager" -o "$work/report" --show-frames 49 --max-error 0.3 > /dev/null
cp "$work/report/frame_0049.png" "$img/report_crane_frame_0049.png"
cp "$work/report/error.svg" "$img/report_crane_error.svg"
# Before/after of the camera and the cage overlay, small: the old fixed azimuth without the
# cage, then the defaults (front read from the data, cage drawn); and the front/side rest view.
small=(--show-frames 49 --panel-width 240 --panel-height 280 --supersample 2)
"$cager" report "$work/crane.cager" -o "$work/before" "${small[@]}" --azimuth 30 \
  --no-cage-overlay > /dev/null
"$cager" report "$work/crane.cager" -o "$work/after" "${small[@]}" > /dev/null
cp "$work/before/frame_0049.png" "$img/report_crane_view_before.png"
cp "$work/after/frame_0049.png" "$img/report_crane_view_after.png"
cp "$work/after/rest.png" "$img/report_crane_rest.png"
echo "wrote docs/img/report_crane_{frame_0049,view_before,view_after,rest}.png and" \
  "report_crane_error.svg"
