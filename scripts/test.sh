#!/usr/bin/env bash
# Sets up, builds (Release) and runs the whole test suite, then builds and runs
# the tests again under AddressSanitizer + UndefinedBehaviorSanitizer
# (scripts/sanitize.sh, build/asan): any sanitizer report fails. This is what
# .ci/run calls. OPTBENCH_SANITIZE_TESTS=0 skips the sanitizer stage (local use).
set -euo pipefail
cd "$(dirname "$0")/.."
started=$(date +%s)
# pagmo (bench) is not needed by the tests; clang is, for the sanitizer stage.
sanitize=${OPTBENCH_SANITIZE_TESTS:-1}
OPTBENCH_SETUP_SANITIZER=$([[ $sanitize != 0 ]] && echo 1 || echo 0) scripts/setup.sh
source scripts/generator.sh
jobs=$(nproc)
# The tree follows .clang-format, and the .clang-tidy checks on a fixed set
# of files (scripts/check_style.sh, about 35 s).
scripts/check_style.sh
# Benchmarks are built and run by scripts/bench_*.sh, not by the test command.
# Warnings are printed but not fatal: GCC 12 emits false positives from inside
# Eigen/libstdc++ headers (-Wmaybe-uninitialized, -Warray-bounds) at -O2.
# Everything the tests need is configured explicitly (the main command
# configures the same folder without tests).
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DOPTBENCH_BUILD_TESTS=ON \
  -DOPTBENCH_BUILD_BENCH=OFF >/dev/null
cmake --build build/release -j"$jobs"
ctest --test-dir build/release --output-on-failure --no-tests=error -j"$jobs"
# The installed package, used from outside the tree (examples/out-of-tree).
scripts/check_out_of_tree.sh build/release
release_done=$(date +%s)
echo "test.sh: setup + Release build + tests $((release_done - started)) s"
# Sanitizer stage: which tests it builds and runs, and why some are left out,
# is written at the top of scripts/sanitize.sh; its CI time is measured in
# results/reliability.md.
if [[ $sanitize != 0 ]]; then
  scripts/sanitize.sh
  echo "test.sh: sanitizer stage $(($(date +%s) - release_done)) s, total $(($(date +%s) - started)) s"
fi
