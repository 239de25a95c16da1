#!/usr/bin/env bash
# fuzz/run.sh SECONDS [TARGET...]: builds the libFuzzer targets (cargo fuzz) and runs each one
# (default: all) for SECONDS on its corpus fuzz/corpus/TARGET (made by fuzz/seed.sh when missing).
# Fails at the first target that crashes, panics, times out (10 s on one input) or runs out of
# memory (1 GiB); the input that did it is kept in fuzz/artifacts/TARGET/.
# The last libFuzzer line of each run (executions, cov: edges, ft: features) is printed, and the
# full log kept in fuzz/logs/TARGET.log.
#
# FUZZ_DEV=1 builds without optimisation (cargo fuzz --dev): about half the build time for a tenth of
# the executions per second, which is what CI uses for its short runs. FUZZ_SEED=N fixes
# libFuzzer's random seed, so a run of FUZZ_RUNS=N executions per target (instead of SECONDS) is
# the same run every time.
# FUZZ_SANITIZER=address for AddressSanitizer (slower to build and run; the default, none, is what
# CI uses: the readers are safe Rust, and panics, overflow checks and debug assertions are on
# either way). FUZZ_JOBS=N runs N libFuzzer processes per target.
# The stable toolchain is enough: RUSTC_BOOTSTRAP=1 lets it take the -Z flags cargo fuzz passes.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:?usage: fuzz/run.sh SECONDS [TARGET...]}
shift
sanitizer=${FUZZ_SANITIZER:-none}
parallel=()
[ "${FUZZ_JOBS:-1}" -le 1 ] || parallel=(-j "$FUZZ_JOBS")
profile=()
[ -z "${FUZZ_DEV:-}" ] || profile=(--dev)
limit=(-max_total_time="$secs")
[ -z "${FUZZ_RUNS:-}" ] || limit=(-runs="$FUZZ_RUNS")
[ -z "${FUZZ_SEED:-}" ] || limit+=(-seed="$FUZZ_SEED")
CARGO_FUZZ_VERSION=0.13.2

if ! cargo fuzz --version 2>/dev/null | grep -q "$CARGO_FUZZ_VERSION"; then
  cargo install --locked cargo-fuzz --version "$CARGO_FUZZ_VERSION"
fi
export RUSTC_BOOTSTRAP=1

cd fuzz
if [ $# -gt 0 ]; then
  targets=("$@")
else
  mapfile -t targets < <(cargo fuzz list)
fi
[ -d corpus ] || ./seed.sh

start=$(date +%s)
cargo fuzz build "${profile[@]}" --sanitizer "$sanitizer"
echo "fuzz build: $(($(date +%s) - start)) s"

mkdir -p logs
failed=()
for t in "${targets[@]}"; do
  mkdir -p "corpus/$t"
  set +e
  cargo fuzz run "${profile[@]}" --sanitizer "$sanitizer" "${parallel[@]}" "$t" "corpus/$t" -- \
    "${limit[@]}" -timeout=10 -rss_limit_mb=1024 -malloc_limit_mb=1024 \
    -print_final_stats=1 >"logs/$t.log" 2>&1
  rc=$?
  set -e
  summary=$(grep -E '^#[0-9]+' "logs/$t.log" | tail -n 1 || true)
  execs=$( (grep -E '^stat::number_of_executed_units' "logs/$t.log" || true) | awk '{ s += $2 } END { print s + 0 }')
  echo "$t: rc $rc, $execs executions; ${summary:-no libFuzzer status line}"
  if [ "$rc" -ne 0 ]; then
    failed+=("$t")
    if grep -q -E 'panicked at|ERROR: libFuzzer|^SUMMARY' "logs/$t.log"; then
      grep -E -A1 'panicked at|ERROR: libFuzzer|^SUMMARY' "logs/$t.log" | cut -c1-300 | head -n 12
    else  # it did not start (a build error, say): the end of its log
      tail -n 15 "logs/$t.log" | cut -c1-300
    fi
    ls "artifacts/$t" 2>/dev/null | sed "s|^|  artifact: fuzz/artifacts/$t/|"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzzing found crashes in: ${failed[*]} (reproduce: cd fuzz && RUSTC_BOOTSTRAP=1 cargo fuzz run --sanitizer $sanitizer TARGET ARTIFACT)"
  exit 1
fi
echo "fuzzing: ${#targets[@]} targets, ${FUZZ_RUNS:+$FUZZ_RUNS runs}${FUZZ_RUNS:-$secs s} each, no crash"
