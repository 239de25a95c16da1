#!/usr/bin/env bash
# RUSTC_WRAPPER of FUZZ_SHARED_TARGET builds (fuzz/run.sh): adds cargo fuzz's sanitizer-coverage
# flags to cager, cager-view and the fuzz targets, but not to their build scripts (which would
# then need libFuzzer to link) nor to the dependencies, which stay those `cargo test` built.
rustc=$1
shift
instrument=(-Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4
  -Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table
  -Cllvm-args=-sanitizer-coverage-trace-compares -Cllvm-args=-sanitizer-coverage-stack-depth
  -Cllvm-args=-simplifycfg-branch-fold-threshold=0 --cfg fuzzing)
case " $* " in
  *" --crate-name cager "* | *" --crate-name cager_view "* | *" --crate-name cager_fuzz "* | *fuzz_targets/*)
    exec "$rustc" "$@" "${instrument[@]}" ;;
esac
exec "$rustc" "$@"
