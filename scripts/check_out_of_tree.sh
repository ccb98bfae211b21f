#!/usr/bin/env bash
# Installs the Release build into a fresh prefix, builds examples/out-of-tree
# against it (find_package(optbench)), and runs the example both ways: the
# plugin in a suite beside built-in optimisers, and the program of its own.
# Usage: scripts/check_out_of_tree.sh [BUILD_DIR] (default build/release).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
cp -r examples/out-of-tree "$work/example"
rm -rf "$work/example/build"
cmake -S "$work/example" -B "$work/example/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/example/build" -j"$(nproc)" >/dev/null
optbench=$prefix/bin/optbench
# The plugin's entries are listed next to the built-in ones.
# (Output captured first: `grep -q` closing the pipe early would give the
# writer SIGPIPE, a failure under pipefail.)
listed=$("$optbench" --plugin "$work/example/build/libexample_plugin.so" list)
grep -q "one-plus-one-es" <<<"$listed"
# The suite loads the plugin itself ("plugins", relative to the suite file).
"$optbench" run "$work/example/suite.json" --out "$work/out" --quiet
"$optbench" report "$work/out" --no-plots >/dev/null
test "$(find "$work/out/runs/styblinski-tang-5/one-plus-one-es" -name 'run-*.json' | wc -l)" -eq 3
test "$(find "$work/out/runs" -name 'run-*.json' | wc -l)" -eq 18
# Same suite again into a second directory: identical run files (determinism
# of plugin entries), apart from the wall time.
"$optbench" run "$work/example/suite.json" --out "$work/out2" --quiet --threads 1
for f in $(cd "$work/out/runs" && find . -name 'run-*.json'); do
  diff <(grep -v wall_seconds "$work/out/runs/$f") <(grep -v wall_seconds "$work/out2/runs/$f") >/dev/null
done
# An installed report finds its script in PREFIX/share/optbench.
test -f "$prefix/share/optbench/scripts/report.py"
tuned=$("$work/example/build/tune")
grep -q "one-plus-one-es: best" <<<"$tuned"
echo "check_out_of_tree: installed package, plugin suite and own program all work"
