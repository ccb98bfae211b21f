#!/usr/bin/env bash
# Sets up, builds (Release) and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
OPTBENCH_SETUP_EXTRAS=1 scripts/setup.sh
jobs=$(nproc)
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DOPTBENCH_WERROR=ON >/dev/null
cmake --build build/release -j"$jobs"
ctest --test-dir build/release --output-on-failure -j"$jobs"
