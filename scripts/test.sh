#!/usr/bin/env bash
# Sets up, builds (Release) and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh  # pagmo and clang (bench, fuzzing) are not needed by the tests
jobs=$(nproc)
# Benchmarks are built and run by scripts/bench_*.sh, not by the test command.
# Warnings are printed but not fatal: GCC 12 emits false positives from inside
# Eigen/libstdc++ headers (-Wmaybe-uninitialized, -Warray-bounds) at -O2.
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DOPTBENCH_BUILD_BENCH=OFF >/dev/null
cmake --build build/release -j"$jobs"
ctest --test-dir build/release --output-on-failure -j"$jobs"
# ASan+UBSan build and tests (build/asan); any report fails. Not yet on by
# default: the instrumented build has not been run end to end (see
# results/reliability.md), and an unverified stage must not break CI.
if [[ "${OPTBENCH_SANITIZE_TESTS:-0}" == 1 ]]; then
  scripts/sanitize.sh
fi
