#!/usr/bin/env bash
# Runs the real optbench executable with bad arguments and inputs: each must
# exit 2 (usage/config error) within seconds, with stderr naming the option.
# Usage: usage_errors.sh PATH/TO/optbench [PATH/TO/optbench-ma2017]
# (the study's executable; default: beside optbench).
set -u
bin="$1"
study="${2:-$(dirname "$1")/optbench-ma2017}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0

# expect STATUS NEEDLE ARGS...: exit status STATUS and NEEDLE in stderr.
expect() {
  local want="$1" needle="$2"
  shift 2
  timeout 60 "$bin" "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [[ $got -ne $want ]] || ! grep -qF -- "$needle" "$work/err"; then
    echo "FAIL: optbench $* -> exit $got (want $want), stderr lacks '$needle':"
    head -c 600 "$work/err"; echo
    failures=$((failures + 1))
  else
    echo "ok: exit $got, stderr has: ${needle:0:40}"
  fi
}
# study_expect STATUS NEEDLE ARGS...: the same for the study's executable.
study_expect() {
  local main_bin="$bin"
  bin="$study"
  expect "$@"
  bin="$main_bin"
}

expect 2 "unknown sub-command 'nosuch'" nosuch
expect 2 "--nosuch" optimize --nosuch
expect 2 "--budget" optimize --budget abc
expect 2 "--budget" optimize --budget 99999999999999999999999
expect 2 "--budget" optimize --budget 0
expect 2 "--seed" optimize --seed -1
expect 2 "--seed" optimize --seed 18446744073709551616
expect 2 "--seed" optimize --seed 0x3
deep="$(head -c 60000 /dev/zero | tr '\0' '[')"
expect 2 "nested deeper" optimize --params "$deep"
expect 2 "nested deeper" optimize --problem-options "$deep"
expect 2 "duplicate key 'F'" optimize --optimizer de --params '{"F": 0.5, "F": 0.9}'
expect 2 "--x[0]" evaluate --problem sphere --problem-options '{"dimension": 2}' --x 0x3,1
expect 2 "nested deeper" evaluate --problem sphere --problem-options "$deep" --x 1,1
expect 2 "not both" evaluate --model a.json --problem-options '{"model": "b.json"}' --x 1,1,1,1,1,1,1,1
printf '%s' "$deep" >"$work/deep.json"
expect 2 "nested deeper" run "$work/deep.json" --out "$work/r"
expect 2 "larger than the limit" run /dev/zero --out "$work/r2"
# Closed deep values: parsed in full, they used to crash the first recursive dump.
closed="$(head -c 60000 /dev/zero | tr '\0' '[')$(head -c 60000 /dev/zero | tr '\0' ']')"
printf '{"format": "optbench-lqi-plant/1", "states": %s}' "$closed" >"$work/deep-plant.json"
printf '{"format": "optbench-helicopter-model/1", "parameters": %s}' "$closed" >"$work/deep-model.json"
expect 2 "nested deeper" evaluate --model "$work/deep-model.json" --x 1,1,1,1,1,1,1,1
expect 2 "larger than the limit" evaluate --model /dev/zero --x 1,1,1,1,1,1,1,1
expect 2 "nested deeper" evaluate --problem lqi-tuning --problem-options "{\"plant\": \"$work/deep-plant.json\"}" --x 1,1
expect 2 "larger than the limit" evaluate --problem lqi-tuning --problem-options '{"plant": "/dev/zero"}' --x 1,1
plants="$(cd "$(dirname "$0")/../../models/plants" && pwd)"
dc_motor="{\"plant\": \"$plants/dc-motor-position.json\"}"
expect 2 "--export = '$work/c.txt'" optimize --problem lqi-tuning --problem-options "$dc_motor" --optimizer de --budget 40 --export "$work/c.txt"
expect 1 "has no controller" optimize --problem sphere --budget 40 --export "$work/c.json"
# optimize --export writes the run's best controller: its weights are best_x, its F best_value.
if "$bin" optimize --problem lqi-tuning --problem-options "$dc_motor" --optimizer de --budget 60 \
    --export "$work/best.json" >"$work/best.out" 2>"$work/best.err" &&
  python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); c=json.load(open(sys.argv[2])); assert r["controller_exported_to"]==sys.argv[2]; assert c["weights"]["z"]==r["best_x"], (c["weights"]["z"], r["best_x"]); assert c["weights"]["f"]==r["best_value"]; assert c["step_info"] and c["margins"]' "$work/best.out" "$work/best.json"; then
  echo "ok: optimize --export writes the best controller"
else
  echo "FAIL: optimize --export: $(head -c 300 "$work/best.err")"
  failures=$((failures + 1))
fi
expect 2 "--seed" sysid identify --seed -1 --records "$work" --out "$work/m.json"
expect 2 "--seed" sysid generate --seed 18446744073709551616 --out "$work/g"
study_expect 2 "--x" robustness --x 0x3 3 3 0 0 0 0 0 --samples 2
study_expect 2 "--x" robustness --x 3,3,3,0,0,0,0,inf --samples 2
study_expect 2 "--x" robustness --x 3,,3,0,0,0,0,0 --samples 2
study_expect 2 "--best" paper figures --best 0x3 3 3 0 0 0 0 0 --baseline 3 3 3 0 0 0 0 0 --out "$work/pf"
mkdir -p "$work/rec"
expect 2 "--out" sysid identify --records "$work/rec" --out /nonexistent/x.json

# Output names: empty or with a control character is a usage error, never
# "not given"; a shard is I/N in plain decimal numbers; inputs that are
# FIFOs are refused, not waited on.
printf '{"name": "s", "master_seed": 1, "runs": 1, "budget": {"evaluations": 20}, "problems": [{"name": "sphere", "options": {"dimension": 2}}], "optimizers": [{"name": "de"}]}' >"$work/small.json"
expect 2 "--out: an empty name" run "$work/small.json" --out ''
# check: the run's validation only; a good suite exits 0 and writes nothing.
sed 's/"runs": 1/"runs": 1.0/' "$work/small.json" >"$work/runs-float.json"
expect 2 "suite.runs must be an integer, got number 1.0" check "$work/runs-float.json"
printf '{"name": "s", "master_seed": 1, "runs": 1, "budget": {"evaluations": 20}, "problems": [{"name": "lqi-tuning", "options": {"plant": "%s"}}], "optimizers": [{"name": "de"}]}' "$work/deep-plant.json" >"$work/deep-plant-suite.json"
expect 2 "plant file '$work/deep-plant.json'" check "$work/deep-plant-suite.json"
before="$(ls -A "$work")"
if "$bin" check "$work/small.json" | grep -qF "ok: $work/small.json: 1 problems x 1 optimisers x 1 runs" &&
    [[ "$(ls -A "$work")" == "$before" ]]; then
  echo "ok: check accepts a good suite and writes nothing"
else
  echo "FAIL: check small.json"; failures=$((failures + 1))
fi
expect 2 "--out: the name '$work/a\x0ab' has a control character" run "$work/small.json" --out "$work/a"$'\n'"b"
expect 2 "--out: an empty name" optimize --problem sphere --budget 10 --out ''
expect 2 "has a control character" optimize --problem sphere --budget 10 --out "$work/x"$'\t'".json"
study_expect 2 "--samples-csv: an empty name" robustness --x 3 3 3 0 0 0 0 0 --samples 2 --samples-csv ''
expect 2 "--trace-out: an empty name" sysid validate --model m.json --records "$work" --trace-out ''
expect 2 "--export: an empty name" evaluate --x 3,3,3,0,0,0,0,0 --export ''
expect 2 "--out: an empty name" sysid identify --records "$work" --out ''
expect 2 "--out: an empty name" sysid generate --out ''
study_expect 2 "--out: an empty name" paper convergence --runs "$work" --out ''
for shard in '' ' 1/3' '1/3 ' '+1/3' '01/03' '1/03' '0/3'; do
  expect 2 "--shard = '$shard'" run "$work/small.json" --out "$work/shard" --quiet --shard "$shard"
done
[[ ! -e "$work/shard/runs" ]] || { echo "FAIL: a refused --shard ran runs"; failures=$((failures + 1)); }
mkfifo "$work/suite-fifo" "$work/model-fifo"
expect 2 "is a FIFO, not a regular file" run "$work/suite-fifo" --out "$work/fifo-out"
expect 2 "is a FIFO, not a regular file" evaluate --model "$work/model-fifo" --x 1,1,1,1,1,1,1,1

# robustness --x: 8 words or one comma list, the same design.
"$study" robustness --x 3 3 3 0 0 0 0 0 --samples 3 >"$work/rob1.json" 2>"$work/rob1.err" &&
  "$study" robustness --x 3,3,3,0,0,0,0,0 --samples 3 >"$work/rob2.json" 2>>"$work/rob1.err" &&
  python3 -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); assert a["z"]==[3,3,3,0,0,0,0,0]; assert a["margins"]==b["margins"]' "$work/rob1.json" "$work/rob2.json" ||
  { echo "FAIL: robustness --x words vs comma list: $(head -c 300 "$work/rob1.err")"; failures=$((failures + 1)); }

# paper convergence pools no problems: runs of two problems are refused.
cat >"$work/two.json" <<'SUITE'
{"name": "two", "master_seed": 1, "runs": 1, "budget": {"evaluations": 40},
 "problems": [{"label": "sphere-2", "name": "sphere", "options": {"dimension": 2}},
              {"label": "rastrigin-2", "name": "rastrigin", "options": {"dimension": 2}}],
 "optimizers": [{"label": "de", "name": "de"}]}
SUITE
if "$bin" run "$work/two.json" --out "$work/two" --quiet >/dev/null 2>&1; then
  study_expect 2 "2 problems (rastrigin-2, sphere-2)" paper convergence --runs "$work/two" --out "$work/fig8"
  # export reads only the files the suite expects: a copied run file is
  # listed as ignored and the exit status is 1 (0 with --no-strict).
  cp "$work/two/runs/sphere-2/de/run-0000.json" "$work/two/runs/sphere-2/de/run-0000 (copy).json"
  "$bin" export "$work/two" >/dev/null 2>"$work/export.err"
  status=$?
  if [[ $status -ne 1 ]] || ! grep -q "ignored .*run-0000 (copy).json" "$work/export.err" ||
    ! "$bin" export "$work/two" --no-strict >/dev/null 2>&1; then
    echo "FAIL: export of a directory with a stray file -> exit $status: $(head -c 300 "$work/export.err")"
    failures=$((failures + 1))
  fi
  rm "$work/two/runs/sphere-2/de/run-0000 (copy).json"
  # Another suite into the same directory: refused naming the field that
  # differs; a new description alone changes no result and is accepted.
  sed 's/"evaluations": 40/"evaluations": 50/' "$work/two.json" >"$work/two-budget.json"
  expect 2 "suite.budget" run "$work/two-budget.json" --out "$work/two" --quiet
  sed 's/"name": "two",/"name": "two", "description": "same runs",/' "$work/two.json" >"$work/two-desc.json"
  "$bin" run "$work/two-desc.json" --out "$work/two" --quiet >/dev/null 2>"$work/desc.err" ||
    { echo "FAIL: a new description was refused: $(head -c 300 "$work/desc.err")"; failures=$((failures + 1)); }
else
  echo "FAIL: run of the two-problem suite"; failures=$((failures + 1))
fi

# --help shows defaults; --help exits 0.
"$bin" optimize --help >"$work/help" 2>&1 || { echo "FAIL: optimize --help exit $?"; failures=$((failures + 1)); }
grep -q "10000" "$work/help" || { echo "FAIL: optimize --help shows no default budget"; failures=$((failures + 1)); }

# list --json is JSON naming the optimisers with their parameters.
"$bin" list --json >"$work/list.json" 2>&1 &&
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["format"]=="optbench-list/1"; assert any(o["name"]=="de" and any(p["name"]=="F" for p in o["parameters"]) for o in d["optimizers"])' "$work/list.json" ||
  { echo "FAIL: list --json"; failures=$((failures + 1)); }

# optimize says what it ran: format, problem options, budget, target.
"$bin" optimize --problem sphere --problem-options '{"dimension": 3}' --optimizer de --budget 200 --target 1e-3 >"$work/opt.json" 2>&1 &&
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["format"]=="optbench-optimize/1"; assert d["problem_options"]=={"dimension": 3}; assert d["budget"]==200; assert d["target"]==1e-3; assert d["evaluations"]<=200' "$work/opt.json" ||
  { echo "FAIL: optimize output keys"; failures=$((failures + 1)); }

# SIGTERM stops optimize like SIGINT: status 143, a message, nothing on stdout.
"$bin" optimize --problem sphere --optimizer de --budget 1000000000000 >"$work/term.out" 2>"$work/term.err" &
pid=$!
sleep 1
kill -TERM "$pid"
wait "$pid"
status=$?
if [[ $status -ne 143 ]] || ! grep -q "interrupted by SIGTERM" "$work/term.err" || [[ -s "$work/term.out" ]]; then
  echo "FAIL: optimize on SIGTERM -> exit $status: $(head -c 300 "$work/term.err")"
  failures=$((failures + 1))
fi

# On a terminal (a pseudo-terminal from script(1)), optimize shows progress as
# evaluations done of the budget; skipped where script is missing.
if command -v script >/dev/null 2>&1; then
  timeout -s INT 4 script -qec "$bin optimize --problem sphere --optimizer de --budget 1000000000" \
    /dev/null >"$work/tty.out" 2>&1
  if ! tr '\r' '\n' <"$work/tty.out" | grep -qE '^optbench: [0-9]+/1000000000 evaluations'; then
    echo "FAIL: optimize on a terminal shows no progress: $(head -c 300 "$work/tty.out")"
    failures=$((failures + 1))
  else
    echo "ok: optimize on a terminal shows evaluations done of the budget"
  fi
fi

# SIGTERM stops a long sysid identify the same way: status 143, a message,
# nothing on stdout, no model file.
if "$bin" sysid generate --records 1 --duration 20 --out "$work/gen" >/dev/null 2>"$work/gen.err"; then
  "$bin" sysid identify --records "$work/gen" --budget 1000000000 --out "$work/term-model.json" \
    >"$work/sterm.out" 2>"$work/sterm.err" &
  pid=$!
  sleep 2
  kill -TERM "$pid"
  wait "$pid"
  status=$?
  if [[ $status -ne 143 ]] || ! grep -q "sysid identify interrupted by SIGTERM" "$work/sterm.err" ||
    [[ -s "$work/sterm.out" ]] || [[ -e "$work/term-model.json" ]]; then
    echo "FAIL: sysid identify on SIGTERM -> exit $status: $(head -c 300 "$work/sterm.err")"
    failures=$((failures + 1))
  else
    echo "ok: sysid identify on SIGTERM exits 143, no model written"
  fi
  # A failed design (N_ped = 0: yaw uncontrollable) has no closed loop, so
  # evaluate shows max_real_eig as null, not 0.0.
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d["parameters"]["N_ped"]["value"]=0.0; json.dump(d, open(sys.argv[2],"w"))' \
    "$work/gen/true-model.json" "$work/no-yaw.json"
  "$bin" evaluate --model "$work/no-yaw.json" --x 3,3,3,0,0,0,0,0 >"$work/fail.json" 2>"$work/fail.err"
  if ! python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["outcome"]=="design_failed" and d["max_real_eig"] is None, d.get("max_real_eig")' "$work/fail.json"; then
    echo "FAIL: a failed design's max_real_eig: $(head -c 300 "$work/fail.err")"
    failures=$((failures + 1))
  fi
  # --out naming a folder is refused before the identification starts.
  mkdir -p "$work/model-dir"
  expect 2 "is a folder, not a file" sysid identify --records "$work/gen" --out "$work/model-dir"
  # A model write that fails after the identification prints the model (exit 1):
  # a private /dev/full-like node (mknod c 1 7, root only) passes the early
  # check of --out (a writable character device) but not the write (ENOSPC),
  # and stays a device.
  if mknod "$work/wf-full" c 1 7 2>/dev/null; then
    "$bin" sysid identify --records "$work/gen" --submodels attitude --budget 100 --lm-iterations 3 \
      --out "$work/wf-full" >"$work/wf.out" 2>"$work/wf.err"
    status=$?
    if [[ $status -ne 1 ]] || ! grep -qF "$work/wf-full" "$work/wf.err" ||
      ! python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["model_file"] is None and "No space left" in d["write_error"] and d["model"]["parameters"]' "$work/wf.out" ||
      [[ ! -c "$work/wf-full" ]]; then
      echo "FAIL: sysid identify with a failing write -> exit $status: $(head -c 300 "$work/wf.err")"
      failures=$((failures + 1))
    else
      echo "ok: sysid identify prints the model when the write fails (exit 1)"
    fi
  else
    echo "skipped: sysid identify onto a full device (mknod needs root)"
  fi
  # Outputs onto special files: a private /dev/null-like node is written in
  # place, never replaced by a regular file; /dev/full-like writes fail
  # naming the file (exit 1); a FIFO without a reader is an error, not a wait.
  mkfifo "$work/lonely-fifo"
  if mknod "$work/null" c 1 3 2>/dev/null && mknod "$work/full" c 1 7 2>/dev/null; then
    check_device() {  # DEVICE WANT ARGS...: exit WANT, DEVICE named on failure, still a device
      local device="$1" want="$2"
      shift 2
      local program="$bin"
      [[ $1 == robustness || $1 == paper ]] && program="$study"
      timeout 120 "$program" "$@" >/dev/null 2>"$work/dev.err"
      local got=$?
      if [[ $got -ne $want ]] || [[ ! -c "$device" ]] ||
        { [[ $want -ne 0 ]] && ! grep -qF "'$device'" "$work/dev.err"; }; then
        echo "FAIL: optbench $* -> exit $got (want $want), $(ls -l "$device"): $(head -c 300 "$work/dev.err")"
        failures=$((failures + 1))
      else
        echo "ok: exit $got onto $(basename "$device"): optbench ${*:1:3}"
      fi
    }
    check_device "$work/null" 0 sysid identify --records "$work/gen" --submodels attitude --budget 50 \
      --lm-iterations 2 --out "$work/null"
    check_device "$work/null" 0 optimize --problem sphere --budget 50 --out "$work/null"
    check_device "$work/full" 1 optimize --problem sphere --budget 50 --out "$work/full"
    check_device "$work/full" 1 robustness --x 3 3 3 0 0 0 0 0 --samples 20 --samples-csv "$work/full"
    check_device "$work/full" 1 sysid validate --model "$work/gen/true-model.json" \
      --records "$work/gen" --trace-out "$work/full"
    ln -s full "$work/full.json"  # --export wants a .json name: a link to the device
    check_device "$work/full.json" 1 evaluate --model "$work/gen/true-model.json" --x 3,3,3,0,0,0,0,0 \
      --export "$work/full.json"
    "$bin" list >"$work/full" 2>"$work/dev.err"
    status=$?
    if [[ $status -ne 1 ]] || ! grep -q "cannot write standard output" "$work/dev.err"; then
      echo "FAIL: optbench list onto a full device -> exit $status: $(head -c 300 "$work/dev.err")"
      failures=$((failures + 1))
    fi
  else
    echo "skipped: outputs onto private device nodes (mknod needs root)"
  fi
  timeout 20 "$bin" optimize --problem sphere --budget 50 --out "$work/lonely-fifo" >/dev/null 2>"$work/fifo.err"
  status=$?
  if [[ $status -ne 1 ]] || ! grep -q "a FIFO without a reader" "$work/fifo.err" || [[ ! -p "$work/lonely-fifo" ]]; then
    echo "FAIL: optimize --out onto a FIFO without a reader -> exit $status: $(head -c 300 "$work/fifo.err")"
    failures=$((failures + 1))
  fi
else
  echo "FAIL: sysid generate: $(head -c 300 "$work/gen.err")"
  failures=$((failures + 1))
fi

echo "$failures failure(s)"
[[ $failures -eq 0 ]]
