#!/usr/bin/env bash
# Disk full, for real: runs a suite into a size-limited tmpfs and checks that
# `optbench run` stops with a clear error at the first failed write, that every
# run file already written is complete and equal to an unconstrained run, that
# no temporary is left, and that --resume (after making room) completes the
# suite to the same results. Needs root (mount -t tmpfs); not part of ctest.
#
#   tests/reliability/disk_full_check.sh build/release/bin/optbench
#
# The tmpfs and the reference run live in a fresh mktemp folder under /tmp
# (scratch space, removed at exit).
set -euo pipefail
optbench=$(realpath "${1:?usage: disk_full_check.sh PATH/TO/optbench}")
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
echo "disk_full_check.sh: $([[ $status -eq 0 ]] && echo passed || echo FAILED)"
exit $status
