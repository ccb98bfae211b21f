#!/usr/bin/env bash
# Builds the tests with AddressSanitizer + UndefinedBehaviorSanitizer (root
# CMakeLists.txt option OPTBENCH_SANITIZE: -fsanitize=address,undefined
# -fno-sanitize-recover=all) at -O1 with line tables and runs them; any
# sanitizer report aborts its test, so ctest and this script fail. scripts/test.sh (CI) runs it after
# the Release tests.
#
#   scripts/sanitize.sh                       # build/asan, the CI subset below
#   OPTBENCH_ASAN_DIR=/tmp/asan scripts/sanitize.sh
#   OPTBENCH_ASAN_TARGETS=all OPTBENCH_ASAN_EXCLUDE= scripts/sanitize.sh   # everything
#   OPTBENCH_ASAN_FILTER='^Runner' scripts/sanitize.sh                     # ctest -R subset
#
# What CI runs under the sanitizers (defaults; measured in results/reliability.md):
# - Built: only the test executables of the modules below, `optbench` and
#   `optbench-ma2017` (the crash-safety and command-line tests run them), not
#   the benchmarks and not ma2017_tests.
# - Run: every test of those executables (core, control, optimizers, the
#   classic, bbob, helicopter, sysid, lqi and command problems, harness,
#   reliability, fuzz corpus replay); none is excluded by default
#   (OPTBENCH_ASAN_EXCLUDE is empty): the whole run took 95 s of the stage.
#   If CI time ever needs it, the slowest is
#   Identification.NoiseFreeDataGivesTrueParametersWithinOnePercent (71 s
#   under ASan, bounds the -j2 test time).
# - Configured without the Python module and the MPI back-end (the Python
#   interpreter and mpirun are not instrumented; their tests run in the
#   Release stage).
# - Not built: ma2017_tests (the paper study's tests: flight simulations of
#   studies/ma2017/flight and the model-uncertainty Monte Carlo). Its
#   libraries are compiled instrumented (optbench links them) but no test
#   here drives them; the design chain underneath is covered by
#   helicopter_tests and the HelicopterRobustness reliability tests. Add it
#   with OPTBENCH_ASAN_TARGETS="... ma2017_tests" when CI time allows.
#
# Compiler: clang++ when installed (scripts/test.sh installs it for this
# stage), else g++. Measured on the heaviest translation unit
# (problems/helicopter/design.cpp, -O1, ASan+UBSan): clang 53 s, GCC 108 s; the
# whole GCC build did not fit CI's 20 minutes (results/reliability.md).
# Line tables only (-gline-tables-only / -g1: reports still name function,
# file and line) instead of -g: full debug information of the Eigen-heavy
# translation units made the build 2.7x slower (control.cpp with GCC: 284 s
# with -g, 106 s with -g1). OPTBENCH_ASAN_CXX=g++ forces GCC.
# Precompiled headers (cmake/pch.cmake) and unity batches as in the Release
# build: with clang the header saves 5-26 % of a unit (results/build.md).
# Warnings are not errors here: the Release build of scripts/test.sh checks
# them, and compilers warn spuriously under -fsanitize.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/generator.sh
build_dir=${OPTBENCH_ASAN_DIR:-build/asan}
jobs=${OPTBENCH_JOBS:-$(nproc)}
default_targets="core_tests control_tests optimizer_tests initial_points_tests classic_tests bbob_tests helicopter_tests sysid_tests lqi_tests command_tests harness_tests eta_tests report_section_tests suite_paths_tests reliability_tests fuzz_corpus_tests optbench optbench-ma2017"
targets=${OPTBENCH_ASAN_TARGETS:-$default_targets}
exclude=${OPTBENCH_ASAN_EXCLUDE-}
started=$(date +%s)
cxx=${OPTBENCH_ASAN_CXX:-}
if [[ -z $cxx ]]; then
  if command -v clang++ >/dev/null; then cxx=clang++; else cxx=g++; fi
fi
case $($cxx --version | head -1) in
  *clang*) debug=-gline-tables-only ;;
  *) debug=-g1 ;;
esac
echo "sanitize.sh: $cxx $debug -O1 -fsanitize=address,undefined into $build_dir"

cmake -S . -B "$build_dir" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 $debug" -DOPTBENCH_SANITIZE=ON \
  -DOPTBENCH_BUILD_BENCH=OFF -DOPTBENCH_WERROR=OFF -DOPTBENCH_PYTHON=OFF -DOPTBENCH_MPI=OFF >/dev/null
if [[ $targets == all ]]; then
  cmake --build "$build_dir" -j"$jobs"
else
  # shellcheck disable=SC2086  # a list of target names
  cmake --build "$build_dir" -j"$jobs" --target $targets
fi
built=$(date +%s)

# halt_on_error: the first report ends the process with a non-zero status.
# detect_leaks: LeakSanitizer runs at exit (works in the CI container, see
# results/reliability.md). abort_on_error makes a report look like a crash to ctest.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
ctest_args=(--test-dir "$build_dir" --output-on-failure -j"$jobs" --timeout 900)
[[ -n ${OPTBENCH_ASAN_FILTER:-} ]] && ctest_args+=(-R "$OPTBENCH_ASAN_FILTER")
# Test executables that were not built (ma2017_tests) register a placeholder
# test "<exe>_NOT_BUILT"; it is not a test of this stage.
if [[ $targets == all ]]; then
  [[ -n $exclude ]] && ctest_args+=(-E "$exclude")
else
  ctest_args+=(-E "_NOT_BUILT${exclude:+|$exclude}")
fi
ctest "${ctest_args[@]}"
finished=$(date +%s)
echo "sanitize.sh: build $((built - started)) s, tests $((finished - built)) s"
