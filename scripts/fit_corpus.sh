#!/usr/bin/env bash
# Builds the evaluation corpus of the fit study (crates/cager/examples/fit_eval.rs): cages made by
# `cager cage` on every shared sequence at offsets 2, 4, 6, 8 % of the diagonal and 40, 80, 150,
# 250 vertices, plus the shared crane loose cages. Writes OUT/<sequence>_o<offset>_<n>.obj and
# OUT/corpus.tsv (name, sequence, cage, status), one line per cage, "failed: <message>" where
# the generator refused. Existing cages are kept, so an interrupted run resumes.
#
#   scripts/fit_corpus.sh [OUT]        (default OUT: ../corpus beside the repository)
#
# CAGER=path/to/cager uses that binary (a release build is faster: cargo build --release -p
# cager-cli); otherwise the dev build is made. NICE=1 runs each generation under nice.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
DATA=${DATA:-$ROOT/../shared/data}
OUT=$(mkdir -p "${1:-$ROOT/../corpus}" && cd "${1:-$ROOT/../corpus}" && pwd)
if [ -z "${CAGER:-}" ]; then
  cargo build -q --locked -p cager-cli
  CAGER=${CARGO_TARGET_DIR:-$ROOT/target}/debug/cager
fi
RUN=()
[ "${NICE:-0}" = 1 ] && RUN=(nice -n 10)

declare -A SEQ=(
  [crane]=$DATA/sequences/crane
  [samba]=$DATA/sequences/samba
  [horse-gallop]=$DATA/sequences/horse-gallop
  [faerie]=$DATA/md2/faerie.md2
  [sydney]=$DATA/md2/sydney.md2
)
ORDER=(crane samba horse-gallop faerie sydney)
MANIFEST=$OUT/corpus.tsv
TMP=$OUT/.corpus.tsv.tmp
: >"$TMP"

# The shared crane loose cages (hand-made-like, 47-189 vertices) come first: no generation.
for f in "$DATA"/cages/crane_f0_{semiloose,loose,looser}_*.obj; do
  name=$(basename "$f" .obj)
  printf '%s\t%s\t%s\tshared\n' "$name" "${SEQ[crane]}" "$f" >>"$TMP"
done

# Sequence innermost, so that a partial corpus already spans every sequence.
for n in 80 150 40 250; do
  for off in 4 8 2 6; do
    for seq in "${ORDER[@]}"; do
      name=${seq}_o${off}_${n}
      cage=$OUT/$name.obj
      log=$OUT/$name.log
      status=ok
      if [ ! -s "$cage" ]; then
        frac=$(printf '0.%02d' "$off")
        if ! "${RUN[@]}" "$CAGER" cage "${SEQ[$seq]}" --vertices "$n" --offset "$frac" \
          -o "$cage" >"$log" 2>&1; then
          status="failed: $(grep -m1 -i 'error' "$log" | tr '\t' ' ' || tail -n1 "$log")"
          rm -f "$cage"
        fi
      fi
      printf '%s\t%s\t%s\t%s\n' "$name" "${SEQ[$seq]}" "$cage" "$status" >>"$TMP"
      # Publish what is done so far: an evaluation can start on a partial corpus.
      cp "$TMP" "$MANIFEST.part" && mv "$MANIFEST.part" "$MANIFEST"
    done
  done
done
mv "$TMP" "$MANIFEST"
echo "corpus: $(grep -c $'\tok$' "$MANIFEST") generated, $(grep -c $'\tfailed' "$MANIFEST") refused, in $OUT"
