#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz/ with clang++
# (-fsanitize=fuzzer,address,undefined; the libraries with
# -fsanitize=fuzzer-no-link so their branches guide the fuzzer) and runs each
# for a bounded time, starting from its kept corpus.
#
#   scripts/fuzz.sh                  # every target, 60 s each
#   OPTBENCH_FUZZ_SECONDS=600 scripts/fuzz.sh suite_file model_file
#   OPTBENCH_FUZZ_DIR=/tmp/fuzz scripts/fuzz.sh
#
# New inputs the fuzzer finds go to $OPTBENCH_FUZZ_DIR/found/<target>/, not
# into the kept corpus. With OPTBENCH_FUZZ_KEEP=1, the found inputs are
# minimised against the kept corpus (libFuzzer -merge=1) and the ones that add
# coverage (at most OPTBENCH_FUZZ_KEEP_MAX, default 10, smallest first) are
# copied to tests/fuzz/corpus/<target>/found-<sha1>. A crash leaves crash-*
# files in $OPTBENCH_FUZZ_DIR/artifacts/ and makes this script fail.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${OPTBENCH_FUZZ_DIR:-build/fuzz}
seconds=${OPTBENCH_FUZZ_SECONDS:-60}
jobs=${OPTBENCH_JOBS:-$(nproc)}
all_targets=(suite_file model_file flight_record cli_values parameters cli_lists command_reply)
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=("${all_targets[@]}")

command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (apt-get install clang)" >&2; exit 1; }
flags="-O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all"
cmake -S . -B "$build_dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" -DOPTBENCH_FUZZ=ON -DOPTBENCH_BUILD_BENCH=OFF >/dev/null
cmake --build "$build_dir" -j"$jobs" --target "${targets[@]/#/fuzz_}"

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
mkdir -p "$build_dir/artifacts"
status=0
for target in "${targets[@]}"; do
  found="$build_dir/found/$target"
  mkdir -p "$found"
  echo "fuzz.sh: $target for $seconds s"
  # -rss_limit_mb / -malloc_limit_mb: an input may legitimately ask for a big
  # problem (dimension 100000); 2 GiB is the default, kept explicit.
  if ! "$build_dir/tests/fuzz/fuzz_$target" "$found" "tests/fuzz/corpus/$target" \
      -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$build_dir/artifacts/$target-" -print_final_stats=1 \
      >"$build_dir/$target.log" 2>&1; then
    echo "fuzz.sh: $target FAILED, see $build_dir/$target.log and $build_dir/artifacts/" >&2
    tail -40 "$build_dir/$target.log" >&2
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$build_dir/$target.log" || true
  if [[ ${OPTBENCH_FUZZ_KEEP:-0} == 1 ]]; then
    merged="$build_dir/merged/$target"
    rm -rf "$merged" && mkdir -p "$merged"
    "$build_dir/tests/fuzz/fuzz_$target" -merge=1 "$merged" "tests/fuzz/corpus/$target" "$found" \
      -max_len=4096 -timeout=10 >"$build_dir/$target.merge.log" 2>&1
    kept=$(sha1sum "tests/fuzz/corpus/$target"/* | cut -d' ' -f1)
    added=0
    while read -r size file; do
      name=$(basename "$file")
      grep -qx "$name" <<<"$kept" && continue
      ((added >= ${OPTBENCH_FUZZ_KEEP_MAX:-10})) && break
      cp "$file" "tests/fuzz/corpus/$target/found-$name"
      added=$((added + 1))
    done < <(find "$merged" -type f -printf '%s %p\n' | sort -n)
    echo "fuzz.sh: $target: $added new coverage-adding inputs kept in tests/fuzz/corpus/$target/"
  fi
done
exit $status
