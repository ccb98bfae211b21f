#!/usr/bin/env bash
# Regenerates results/paper/: the reproduction of Figs. 8-13 of
# Ma, Wu & Ding 2017 plus the robustness study, in a few minutes on 2 cores.
#
#   bash studies/ma2017/paper.sh            # full: 30 runs per optimiser, 1000 MC samples
#   bash studies/ma2017/paper.sh --quick    # smoke test: 4 runs, 100 samples (not for the README)
#
# Environment: OPTBENCH_BUILD (build folder, default ./build-paper), OPTBENCH_BIN
# (use this optbench binary instead of building one; the study's executable
# optbench-ma2017 is taken from beside it),
# PAPER_WORK (scratch folder for the raw run files, default build-paper/work inside the repository, git-ignored;
# not committed),
# JOBS (build parallelism, default 2).
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$(pwd)
BUILD=${OPTBENCH_BUILD:-$ROOT/build-paper}
WORK=${PAPER_WORK:-$ROOT/build-paper/work}
OUT=$ROOT/results/paper
QUICK=0
[[ "${1:-}" == "--quick" ]] && QUICK=1

if [[ -n "${OPTBENCH_BIN:-}" ]]; then
  OPTBENCH=$OPTBENCH_BIN  # an already built optbench (skips the build)
else
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$BUILD" -j"${JOBS:-2}" --target optbench optbench-ma2017 >/dev/null
  OPTBENCH=$BUILD/bin/optbench
fi
STUDY=$(dirname "$OPTBENCH")/optbench-ma2017

mkdir -p "$WORK" "$OUT/data"
SUITE=$ROOT/studies/ma2017/suites/paper-fig8.json
SAMPLES=1000
if [[ $QUICK == 1 ]]; then
  SUITE=$WORK/paper-fig8-quick.json
  /usr/bin/python3 - "$ROOT/studies/ma2017/suites/paper-fig8.json" "$SUITE" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); s["runs"] = 4; s["name"] = "paper-fig8-quick"
json.dump(s, open(sys.argv[2], "w"), indent=1)
PY
  SAMPLES=100
fi

echo "== Fig. 8: $(basename "$SUITE")"
rm -rf "$WORK/fig8"
time "$OPTBENCH" run "$SUITE" --out "$WORK/fig8" --quiet
"$STUDY" paper convergence --runs "$WORK/fig8" --out "$OUT/data"

# The tuned controller is the best weighting any run found; the baseline is
# the "sensible" hand weighting of problems/helicopter/DEFINITION.md section 5,
# n1..n3 = 1000, n4 = 1, n5..n8 = 1.
BEST=$(tail -n 1 "$OUT/data/fig8_best.csv" | cut -d, -f4-11 | tr ',' ' ')
BASELINE="3 3 3 0 0 0 0 0"
echo "best z = $BEST"

echo "== Figs. 9-13"
"$STUDY" paper figures --best $BEST --baseline $BASELINE --seed 1 --out "$OUT/data"

echo "== robustness (margins, Monte Carlo of $SAMPLES models, +-20 %)"
for design in best baseline; do
  z=$BEST; [[ $design == baseline ]] && z=$BASELINE
  "$STUDY" robustness --x $z --samples $SAMPLES --spread 0.2 --seed 1 \
    --samples-csv "$OUT/data/mc_$design.csv" > "$OUT/data/robustness_$design.json"
done

echo "== figures and README"
/usr/bin/python3 "$ROOT/studies/ma2017/plot_paper.py" "$OUT"
