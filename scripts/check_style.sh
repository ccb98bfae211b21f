#!/usr/bin/env bash
# Style checks (not in ctest yet):
# 1. clang-format --dry-run --Werror over the tracked C++ files (*.cpp, *.hpp,
#    *.h, *.inc) with the repository's .clang-format: fails listing each file
#    that is not formatted.
# 2. clang-tidy with the repository's .clang-tidy on a small fixed set of
#    files (TIDY_FILES below; about 30 s at -j2), from a compilation database
#    configured without unity batches and precompiled headers (GCC's
#    precompiled headers are unreadable for clang): build/tidy, configured
#    here when missing (no compiling).
#
#   scripts/check_style.sh                 # both
#   OPTBENCH_STYLE_TIDY=0 scripts/check_style.sh   # clang-format only
#   OPTBENCH_TIDY_DIR=/tmp/tidy scripts/check_style.sh
#
# Exit status: 0 clean, 1 findings, 2 a tool or .clang-format missing.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"

clang_format="${CLANG_FORMAT:-clang-format}"
clang_tidy="${CLANG_TIDY:-clang-tidy}"
tidy_dir="${OPTBENCH_TIDY_DIR:-build/tidy}"
TIDY_FILES=(core/parameters.cpp harness/eta.cpp harness/job_list.cpp control/controller_writers.cpp)

if [[ ! -f .clang-format ]]; then
  echo "check_style.sh: no .clang-format in $root" >&2
  exit 2
fi
command -v "$clang_format" > /dev/null || { echo "check_style.sh: $clang_format not found" >&2; exit 2; }

status=0
mapfile -t sources < <(git ls-files -- '*.cpp' '*.hpp' '*.h' '*.inc')
if ! "$clang_format" --style=file --dry-run --Werror "${sources[@]}"; then
  echo "check_style.sh: clang-format: the files above differ from .clang-format's layout" >&2
  status=1
fi

if [[ "${OPTBENCH_STYLE_TIDY:-1}" != 0 ]]; then
  command -v "$clang_tidy" > /dev/null || { echo "check_style.sh: $clang_tidy not found" >&2; exit 2; }
  if [[ ! -f "$tidy_dir/compile_commands.json" ]]; then
    [[ -f scripts/generator.sh ]] && source scripts/generator.sh
    cmake -S . -B "$tidy_dir" -DCMAKE_BUILD_TYPE=Release -DOPTBENCH_BUILD_TESTS=OFF \
      -DOPTBENCH_BUILD_BENCH=OFF -DOPTBENCH_UNITY=OFF -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON > /dev/null
  fi
  if ! printf '%s\n' "${TIDY_FILES[@]}" |
      xargs -P 2 -n 1 "$clang_tidy" -p "$tidy_dir" --quiet 2> >(grep -v ' warnings\? generated\.$' >&2); then
    echo "check_style.sh: clang-tidy reported findings (.clang-tidy)" >&2
    status=1
  fi
fi
exit "$status"
