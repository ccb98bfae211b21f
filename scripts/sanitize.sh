#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer + UndefinedBehaviorSanitizer
# (root CMakeLists.txt option OPTBENCH_SANITIZE: -fsanitize=address,undefined
# -fno-sanitize-recover=all) at -O1 and runs it; any sanitizer report aborts
# its test, so ctest and this script fail.
#
#   scripts/sanitize.sh                       # build/asan, all test executables
#   OPTBENCH_ASAN_DIR=/tmp/asan scripts/sanitize.sh
#   OPTBENCH_ASAN_FILTER='^(core|harness)' scripts/sanitize.sh   # ctest -R subset
#
# Warnings are not errors here: the Release build of scripts/test.sh checks
# them, and GCC warns spuriously under -fsanitize. -O1 keeps the instrumented
# build and its run short enough for CI (2 cores); tests that only repeat a
# heavy optimisation covered by a cheaper test may be excluded with
# OPTBENCH_ASAN_EXCLUDE (ctest -E).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${OPTBENCH_ASAN_DIR:-build/asan}
jobs=${OPTBENCH_JOBS:-$(nproc)}
started=$(date +%s)

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DOPTBENCH_SANITIZE=ON \
  -DOPTBENCH_BUILD_BENCH=OFF -DOPTBENCH_WERROR=OFF >/dev/null
cmake --build "$build_dir" -j"$jobs"
built=$(date +%s)

# halt_on_error: the first report ends the process with a non-zero status.
# detect_leaks: LeakSanitizer runs at exit (needs ptrace-free /proc; works in
# the CI container). abort_on_error makes a report look like a crash to ctest.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
ctest_args=(--test-dir "$build_dir" --output-on-failure -j"$jobs" --timeout 600)
[[ -n ${OPTBENCH_ASAN_FILTER:-} ]] && ctest_args+=(-R "$OPTBENCH_ASAN_FILTER")
[[ -n ${OPTBENCH_ASAN_EXCLUDE:-} ]] && ctest_args+=(-E "$OPTBENCH_ASAN_EXCLUDE")
ctest "${ctest_args[@]}"
finished=$(date +%s)
echo "sanitize.sh: build $((built - started)) s, tests $((finished - built)) s"
