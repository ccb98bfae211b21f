#!/usr/bin/env bash
# Runs bench/bench_optimizers (optbench vs pagmo2 side by side, one process)
# and writes results/core-performance.md and results/bench/optimizers.json.
set -euo pipefail
cd "$(dirname "$0")/.."
OPTBENCH_SETUP_EXTRAS=1 scripts/setup.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j"$(nproc)" --target bench_optimizers
mkdir -p results/bench
build/release/bench/bench_optimizers --benchmark_repetitions="${REPETITIONS:-5}" \
  --benchmark_report_aggregates_only=true --benchmark_out=results/bench/optimizers.json \
  --benchmark_out_format=json
python3 scripts/bench_optimizers_report.py results/bench/optimizers.json > results/core-performance.md
echo "wrote results/core-performance.md"
