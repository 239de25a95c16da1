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
# either way). FUZZ_JOBS=N runs N libFuzzer processes per target. FUZZ_PARALLEL=N runs N targets
# at once (default: one per core, `nproc`); each is one single-threaded libFuzzer process, and the
# summaries are printed in target order.
# FUZZ_SHARED_TARGET=1 (what CI uses) builds with cargo itself into the main target/ folder and
# dev profile, instrumenting only cager, cager-view and the targets (fuzz/rustc-sancov.sh), so
# the dependencies `cargo test --workspace` built are reused: the workspace-hack crate gives
# both builds the same features. cargo fuzz sets RUSTFLAGS for every crate, which
# rebuilds them all (a second full build of faer, gltf, ufbx...). Sanitizer none only.
# The stable toolchain is enough: RUSTC_BOOTSTRAP=1 lets it take the -Z flags cargo fuzz passes
# (FUZZ_SHARED_TARGET passes stable flags only).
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

shared=${FUZZ_SHARED_TARGET:-}
if [ -n "$shared" ] && [ "$sanitizer" != none ]; then
  echo "FUZZ_SHARED_TARGET builds without a sanitizer; FUZZ_SANITIZER=$sanitizer needs cargo fuzz" >&2
  exit 2
fi
if [ -z "$shared" ] && ! cargo fuzz --version 2>/dev/null | grep -q "$CARGO_FUZZ_VERSION"; then
  cargo install --locked cargo-fuzz --version "$CARGO_FUZZ_VERSION"
fi
# cargo fuzz's -Z flags need RUSTC_BOOTSTRAP; the shared build must not set it, since build
# scripts that read it (proc-macro2's) would rerun and rebuild everything above them.
[ -n "$shared" ] || export RUSTC_BOOTSTRAP=1
root=$PWD
bin_dir=${CARGO_TARGET_DIR:-$root/target}/debug

build_shared() {
  RUSTC_WRAPPER="$root/fuzz/rustc-sancov.sh" CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$root/target} \
    cargo build --locked --bins --manifest-path "$root/fuzz/Cargo.toml"
}
# run_target TARGET LIBFUZZER-ARGS...: one target on its corpus, artifacts in artifacts/TARGET/.
run_target() {
  local t=$1
  shift
  if [ -n "$shared" ]; then
    mkdir -p "artifacts/$t"
    [ "${FUZZ_JOBS:-1}" -le 1 ] || set -- "-fork=$FUZZ_JOBS" "$@"
    "$bin_dir/$t" -artifact_prefix="artifacts/$t/" "$@" "corpus/$t"
  else
    cargo fuzz run "${profile[@]}" --sanitizer "$sanitizer" "${parallel[@]}" "$t" "corpus/$t" -- "$@"
  fi
}

cd fuzz
if [ $# -gt 0 ]; then
  targets=("$@")
else
  mapfile -t targets < <(sed -n 's/^name = "\(.*\)"$/\1/p' Cargo.toml | grep -v '^cager-fuzz$')
fi
[ -d corpus ] || ./seed.sh

start=$(date +%s)
if [ -n "$shared" ]; then
  build_shared
else
  cargo fuzz build "${profile[@]}" --sanitizer "$sanitizer"
fi
echo "fuzz build: $(($(date +%s) - start)) s"

mkdir -p logs
# One target, its exit status in logs/TARGET.rc.
fuzz_one() {
  local t=$1 rc=0
  mkdir -p "corpus/$t"
  run_target "$t" "${limit[@]}" -timeout=10 -rss_limit_mb=1024 -malloc_limit_mb=1024 \
    -print_final_stats=1 >"logs/$t.log" 2>&1 || rc=$?
  echo "$rc" >"logs/$t.rc"
}
at_once=${FUZZ_PARALLEL:-$(nproc 2>/dev/null || echo 1)}
runs_start=$(date +%s)
running=0
for t in "${targets[@]}"; do
  if [ "$running" -ge "$at_once" ]; then
    wait -n
    running=$((running - 1))
  fi
  fuzz_one "$t" &
  running=$((running + 1))
done
wait
echo "fuzz runs: $(($(date +%s) - runs_start)) s, $at_once targets at once"

failed=()
for t in "${targets[@]}"; do
  rc=$(cat "logs/$t.rc" 2>/dev/null || echo 1)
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
  if [ -n "$shared" ]; then
    echo "fuzzing found crashes in: ${failed[*]} (reproduce: $bin_dir/TARGET fuzz/ARTIFACT)"
  else
    echo "fuzzing found crashes in: ${failed[*]} (reproduce: cd fuzz && RUSTC_BOOTSTRAP=1 cargo fuzz run --sanitizer $sanitizer TARGET ARTIFACT)"
  fi
  exit 1
fi
echo "fuzzing: ${#targets[@]} targets, ${FUZZ_RUNS:+$FUZZ_RUNS runs}${FUZZ_RUNS:-$secs s} each, no crash"
