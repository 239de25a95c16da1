#!/usr/bin/env bash
# Remakes the report images shown in docs/report.md from the shared crane capture:
#   bash docs/img/report-images.sh [path/to/cager]
# (default: target/release/cager, built when missing). Needs ../shared/data.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
cager=${1:-$repo/target/release/cager}
[ -x "$cager" ] || cargo build --release -p cager-cli --manifest-path "$repo/Cargo.toml"
data=$repo/../shared/data
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$cager" fit --frames "$data/sequences/crane" --cage "$data/cages/crane_f0_nestedcage_500.obj" \
  -o "$work/crane.cager" > /dev/null
# Frame 49 (one of the three frames a default report shows) and the error plot.
"$cager" report "$work/crane.cager" -o "$work/report" --show-frames 49 > /dev/null
cp "$work/report/frame_0049.png" "$repo/docs/img/report_crane_frame_0049.png"
cp "$work/report/error.svg" "$repo/docs/img/report_crane_error.svg"
echo "wrote docs/img/report_crane_frame_0049.png and docs/img/report_crane_error.svg"
