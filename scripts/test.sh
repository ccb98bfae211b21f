#!/usr/bin/env bash
# Sets up, builds (Release) and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
OPTBENCH_SETUP_EXTRAS=1 scripts/setup.sh
jobs=$(nproc)
# Benchmarks are built and run by scripts/bench_*.sh, not by the test command.
# Warnings are printed but not fatal: GCC 12 emits false positives from inside
# Eigen/libstdc++ headers (-Wmaybe-uninitialized, -Warray-bounds) at -O2.
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DOPTBENCH_BUILD_BENCH=OFF >/dev/null
cmake --build build/release -j"$jobs"
ctest --test-dir build/release --output-on-failure -j"$jobs"
scripts/sanitize.sh  # ASan+UBSan build and tests (build/asan); any report fails
