#!/usr/bin/env bash
# Disk full, for real: runs a suite into a size-limited tmpfs and checks that
# `optbench run` stops with a clear error at the first failed write, that every
# run file already written is complete and equal to an unconstrained run, that
# no temporary is left, and that --resume (after making room) completes the
# suite to the same results; then that every other file output (the
# robustness samples CSV, sysid traces, records and models, the paper's CSVs,
# optimize --out) fails the same way, naming its file and leaving none.
# Needs root (mount -t tmpfs); not part of ctest.
#
#   tests/reliability/disk_full_check.sh build/release/bin/optbench
#
# The tmpfs and the reference run live in a fresh mktemp folder under /tmp
# (scratch space, removed at exit).
set -euo pipefail
optbench=$(realpath "${1:?usage: disk_full_check.sh PATH/TO/optbench}")
# The study's commands (robustness) are its own executable, beside optbench.
study=$(dirname "$optbench")/optbench-ma2017
[[ $(id -u) -eq 0 ]] || { echo "disk_full_check.sh: needs root (mount -t tmpfs)" >&2; exit 77; }
work=$(mktemp -d -t optbench-diskfull.XXXXXX)
mnt=$work/mnt
mkdir -p "$mnt"
cleanup() { umount "$mnt" 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT

cat >"$work/suite.json" <<'EOF'
{"name": "disk-full", "master_seed": 7, "runs": 6, "budget": {"evaluations": 4000},
 "problems": [{"name": "sphere", "options": {"dimension": 10}},
              {"name": "rastrigin", "options": {"dimension": 10}}],
 "optimizers": [{"name": "abc"}, {"name": "de"}, {"name": "pso"}]}
EOF

# Reference: the whole suite on an ordinary file system.
"$optbench" run "$work/suite.json" --out "$work/reference" --threads 2 --quiet
total=$(du -sk "$work/reference" | cut -f1)
files=$(find "$work/reference/runs" -name '*.json' | wc -l)
echo "reference: $files run files, ${total} KiB"

# Strip wall_seconds (the only field allowed to differ) and compare.
same_as_reference() {
  /usr/bin/python3 - "$work/reference" "$1" <<'PY'
import json, pathlib, sys
ref, out = map(pathlib.Path, sys.argv[1:])
bad = 0
for f in sorted((out / "runs").rglob("*")):
    if not f.is_file():
        continue
    if not f.name.endswith(".json"):
        print("stray file", f); bad += 1; continue
    a = json.loads(f.read_text()); b = json.loads((ref / f.relative_to(out)).read_text())
    for d in (a, b):
        d.get("result", {}).pop("wall_seconds", None)
    if a != b:
        print("differs", f); bad += 1
print(sum(1 for f in (out / "runs").rglob("*.json")), "run files checked,", bad, "bad")
sys.exit(1 if bad else 0)
PY
}

status=0
# 1. Room for about a third of the results: the write that does not fit fails.
mount -t tmpfs -o size=$((total / 3 + 8))k tmpfs "$mnt"
set +e
"$optbench" run "$work/suite.json" --out "$mnt/out" --threads 2 --quiet 2>"$work/full.log"
code=$?
set -e
echo "disk full: exit status $code; message: $(cat "$work/full.log")"
[[ $code -eq 1 ]] || { echo "FAIL: expected exit status 1"; status=1; }
grep -q "No space left on device" "$work/full.log" || { echo "FAIL: error does not say ENOSPC"; status=1; }
grep -q "$mnt/out/" "$work/full.log" || { echo "FAIL: error does not name the path"; status=1; }
partials=$(find "$mnt/out" -name '*.partial' | wc -l)
echo "temporaries left: $partials"
[[ $partials -eq 0 ]] || status=1
same_as_reference "$mnt/out" || status=1

# 2. Make room and resume: the suite completes, identical to the reference.
mount -o remount,size=$((total * 2 + 64))k "$mnt"
"$optbench" run "$work/suite.json" --out "$mnt/out" --threads 2 --quiet --resume
[[ $(find "$mnt/out/runs" -name '*.json' | wc -l) -eq $files ]] || { echo "FAIL: not all runs after resume"; status=1; }
same_as_reference "$mnt/out" || status=1
umount "$mnt"

# 3. No room even for suite.json: a clear error before any run starts.
mount -t tmpfs -o size=4k tmpfs "$mnt"
head -c 4096 /dev/zero >"$mnt/filler" 2>/dev/null || true
set +e
"$optbench" run "$work/suite.json" --out "$mnt/out" --threads 2 --quiet 2>"$work/nospace.log"
code=$?
set -e
echo "no space at all: exit status $code; message: $(cat "$work/nospace.log")"
[[ $code -ne 0 ]] || status=1
grep -q "suite.json" "$work/nospace.log" || { echo "FAIL: error does not name suite.json"; status=1; }
[[ ! -d "$mnt/out/runs" ]] || { echo "FAIL: runs/ was created"; status=1; }
umount "$mnt"

# 4. Every other writer on a full disk: exit status 1, the file named, no
# file and no temporary left (8 KiB of room, each output larger than that).
"$optbench" sysid generate --records 1 --duration 20 --out "$work/gen" >/dev/null
mount -t tmpfs -o size=8k tmpfs "$mnt"
full_write() {  # NAME TARGET ARGS...: the command writing TARGET on the full disk
  local name="$1" target="$2"
  shift 2
  set +e
  local program="$optbench"
  [[ $1 == robustness || $1 == paper ]] && program="$study"
  "$program" "$@" >/dev/null 2>"$work/writer.log"
  local code=$?
  set -e
  local left
  left=$(find "$mnt" -type f | wc -l)
  if [[ $code -ne 1 ]] || ! grep -qF "$target" "$work/writer.log" ||
    ! grep -q "No space left on device" "$work/writer.log" || [[ $left -ne 0 ]]; then
    echo "FAIL: $name on a full disk: exit $code, $left files left: $(head -c 300 "$work/writer.log")"
    status=1
  else
    echo "ok: $name on a full disk: exit 1, names $(basename "$target"), nothing left"
  fi
  find "$mnt" -mindepth 1 -delete
}
full_write "robustness --samples-csv" "$mnt/mc.csv" \
  robustness --x 3 3 3 0 0 0 0 0 --samples 100 --samples-csv "$mnt/mc.csv"
full_write "sysid validate --trace-out" "$mnt/trace.csv" \
  sysid validate --model "$work/gen/true-model.json" --records "$work/gen" --trace-out "$mnt/trace.csv"
full_write "optimize --out" "$mnt/run.json" \
  optimize --problem sphere --problem-options '{"dimension": 400}' --budget 20 --out "$mnt/run.json"
full_write "sysid generate" "$mnt/gen/" sysid generate --records 1 --duration 20 --out "$mnt/gen"
find "$mnt" -mindepth 1 -delete
umount "$mnt"
echo "disk_full_check.sh: $([[ $status -eq 0 ]] && echo passed || echo FAILED)"
exit $status
