#!/usr/bin/env bash
# `optbench status`: a summary by default (complete cells are counted, not
# listed), every cell with --verbose, and a cell that lacks a run listed
# without it. Usage: status_summary.sh PATH/TO/optbench
set -u
bin="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

cat >"$work/suite.json" <<'SUITE'
{"name": "cells", "master_seed": 1, "runs": 2, "budget": {"evaluations": 30},
 "problems": [{"label": "sphere-2", "name": "sphere", "options": {"dimension": 2}},
              {"label": "rastrigin-2", "name": "rastrigin", "options": {"dimension": 2}}],
 "optimizers": [{"label": "de", "name": "de"}, {"label": "random", "name": "random"}]}
SUITE
"$bin" run "$work/suite.json" --out "$work/r" --quiet >/dev/null 2>&1 || fail "run"

"$bin" status "$work/r" >"$work/summary" 2>&1
status=$?
if [[ $status -ne 0 ]] || grep -q "sphere-2 / de" "$work/summary" ||
  ! grep -q "^total  *8 " "$work/summary" ||
  ! grep -q "4 of 4 problem x optimiser cells complete" "$work/summary"; then
  fail "status of a complete directory (exit $status): $(cat "$work/summary")"
else
  echo "ok: status prints a summary"
fi

"$bin" status "$work/r" --verbose >"$work/verbose" 2>&1
if [[ $(grep -c " / [^ ]*  *[0-9]" "$work/verbose") -ne 4 ]]; then
  fail "status --verbose lists every cell: $(cat "$work/verbose")"
else
  echo "ok: status --verbose lists every cell"
fi

rm "$work/r/runs/rastrigin-2/random/run-0001.json"
"$bin" status "$work/r" >"$work/missing" 2>&1
status=$?
if [[ $status -ne 1 ]] || [[ $(grep -c " / [^ ]*  *[0-9]" "$work/missing") -ne 1 ]] ||
  ! grep -q "rastrigin-2 / random  *1  *1 " "$work/missing"; then
  fail "status lists the cell that lacks a run (exit $status): $(cat "$work/missing")"
else
  echo "ok: status lists the incomplete cell only"
fi

echo "$failures failure(s)"
[[ $failures -eq 0 ]]
