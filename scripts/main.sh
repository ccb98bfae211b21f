#!/usr/bin/env bash
# Sets up, builds (Release) and runs the main job: the default suite on the
# helicopter problem, then its report.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
source scripts/generator.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DOPTBENCH_BUILD_TESTS=OFF -DOPTBENCH_BUILD_BENCH=OFF >/dev/null
cmake --build build/release -j"$(nproc)" --target optbench
suite=${1:-suites/quick.json}
out=${2:-out/quick}
build/release/bin/optbench run "$suite" --out "$out" --resume
build/release/bin/optbench report "$out"
echo "report: $out/report.md"
