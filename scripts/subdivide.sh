#!/bin/sh
# Subdivided copies of a shared capture for the scale benchmarks (never committed: large).
# Usage: scripts/subdivide.sh [IN_SEQ] [OUT_DIR] [LEVELS, or kK: each edge cut into K] [FRAMES]
# Default: the crane (10k vertices) at levels 0..3 (10k, 40k, 160k, 640k), 20 frames; k10 gives
# one 1,000,002-vertex crane. FRAMES past the capture's length play it back and forth.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
in=${1:-$root/../shared/data/sequences/crane}
out=${2:-$root/../scale-data}
levels=${3:-3}
frames=${4:-20}
cd "$root"
cargo run --release -p cager --example subdivide -- "$in" "$out" "$levels" "$frames"
