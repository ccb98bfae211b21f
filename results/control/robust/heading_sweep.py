#!/usr/bin/env python3
"""F under a heading-turn requirement: one DE run per bound on |psi - psi_r|
in the linear loop's 90 deg turn at 30 deg/s (problem option
max_heading_error_deg, problems/helicopter/noise_objective.hpp; F itself is
unchanged, the bound is a penalty), each best design flown in the paper
mission (`optbench-ma2017 paper figures`: ideal, noise, noise + gust) with several
seeds. A design "flies" when, in every flight, the position error stays
below 10 m and |psi - psi_r| below 32 deg (the fixed heading mismatch at
which the rotated position loop loses stability). The chosen design is the
one with the smallest F that flies. Writes heading_front.csv,
heading_flights.csv and heading_front.png here.
Usage: heading_sweep.py OPTBENCH [BUDGET] [SEEDS] [--plot-only] (--plot-only: redraw
heading_front.png from heading_front.csv)."""
import csv
import json
import os
import math
import subprocess
import sys
import tempfile
from pathlib import Path

here = Path(__file__).resolve().parent
optbench = sys.argv[1]
# The study's commands (`paper figures`) are its own executable, beside optbench.
study = os.path.join(os.path.dirname(optbench), "optbench-ma2017")
budget = int(sys.argv[2]) if len(sys.argv) > 2 else 3000
flight_seeds = [int(s) for s in (sys.argv[3] if len(sys.argv) > 3 else "1,2,3").split(",")]
bounds = [20.0, 15.0, 10.0, 7.0, 5.0, 3.0]
optimizer_seeds = [1, 2]
baseline_z = [3, 3, 3, 0, 0, 0, 0, 0]
f_optimal_z = [4, 3.999977188455853, -2, -1.7496673894405226, -0.00044411926049203363,
               0.50218649157379514, 2.366702909088394, -2]
F_OPT = 1.8154039791320815  # the paper study's best F (results/paper)
MAX_ERROR_M, MAX_HEADING_DEG = 10.0, 32.0


def run(*args):
    return json.loads(subprocess.run([optbench, *args], check=True, capture_output=True,
                                     text=True).stdout)


def describe(z):
    opts = json.dumps({"max_heading_error_deg": 1e-9, "min_disk_margin_db": 1e-9,
                       "min_gain_margin_db": 1e-9, "min_phase_margin_deg": 1e-9,
                       "noise_weight": 1.0})
    d = run("evaluate", "--problem", "helicopter", "--problem-options", opts,
            "--x", ",".join(repr(v) for v in z))
    d = d.get("details", d)
    r = d["robust"]
    return {"F": d["f"], "heading_turn_deg": r["heading_turn_error_deg"],
            "noise_h2": r["noise_h2"], "sf_gm_db": r["gain_margin_db"],
            "sf_pm_deg": r["phase_margin_deg"], "sf_disk_gm_db": r["disk_gain_margin_db"],
            "sf_disk_pm_deg": r["disk_phase_margin_deg"]}


def fly(z, seed, tmp):
    out = Path(tmp) / f"s{seed}"
    subprocess.run([study, "paper", "figures", "--best", *map(repr, z), "--baseline",
                    *map(str, baseline_z), "--seed", str(seed), "--out", str(out)], check=True,
                   capture_output=True)
    legs = list(csv.DictReader(open(out / "flight_legs.csv")))
    res = {}
    for name in ("best", "baseline"):
        r = {}
        for cond in ("ideal", "noise", "noise+gust"):
            rows = [x for x in legs if x["design"] == name and x["condition"] == cond]
            dur = [float(x["end_s"]) - float(x["start_s"]) for x in rows]
            r[cond] = {"rms_m": math.sqrt(sum(d * float(x["rms_m"]) ** 2 for d, x in zip(dur, rows))
                                          / sum(dur)),
                       "max_m": max(float(x["max_m"]) for x in rows),
                       "heading_max_deg": max(float(x["heading_max_deg"]) for x in rows)}
        m = [x for x in csv.DictReader(open(out / "margins.csv"))
             if x["design"] == name and x["loop"] == "lqg"]
        r["lqg_gm_db"] = min(min(float(x["gain_margin_upper_db"]), -float(x["gain_margin_lower_db"]))
                             for x in m)
        r["lqg_pm_deg"] = min(float(x["phase_margin_deg"]) for x in m)
        res[name] = r
    return res


def flight_summary(flights):
    """Worst over seeds per condition; flies = no seed diverged."""
    out, ok = {}, True
    for cond in ("ideal", "noise", "noise+gust"):
        worst_rms = max(f[cond]["rms_m"] for f in flights)
        worst_max = max(f[cond]["max_m"] for f in flights)
        worst_head = max(f[cond]["heading_max_deg"] for f in flights)
        out[f"{cond}_rms_m"] = worst_rms
        out[f"{cond}_max_m"] = worst_max
        out[f"{cond}_heading_max_deg"] = worst_head
        ok = ok and worst_max < MAX_ERROR_M and worst_head < MAX_HEADING_DEG
    out["lqg_gm_db"] = flights[0]["lqg_gm_db"]
    out["lqg_pm_deg"] = flights[0]["lqg_pm_deg"]
    out["flies"] = ok
    return out


def fly_all(z, tmp):
    runs = [fly(z, s, tmp) for s in flight_seeds]
    return flight_summary([r["best"] for r in runs]), flight_summary([r["baseline"] for r in runs])


def sweep():
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        fopt, base = fly_all(f_optimal_z, tmp)
        rows.append({"design": "F-optimal", "bound_deg": "", "objective": "", **describe(f_optimal_z),
                     **fopt, **{f"z{i+1}": v for i, v in enumerate(f_optimal_z)}})
        print(rows[-1], flush=True)
        for bound in bounds:
            best = None
            for seed in optimizer_seeds:
                r = run("optimize", "--problem", "helicopter", "--problem-options",
                        json.dumps({"max_heading_error_deg": bound}), "--optimizer", "de",
                        "--budget", str(budget), "--seed", str(seed))
                if best is None or r["best_value"] < best["best_value"]:
                    best = r
            z = best["best_x"]
            rows.append({"design": f"heading <= {bound:g} deg", "bound_deg": bound,
                         "objective": best["best_value"], **describe(z), **fly_all(z, tmp)[0],
                         **{f"z{i+1}": v for i, v in enumerate(z)}})
            print(rows[-1], flush=True)
        rows.append({"design": "baseline", "bound_deg": "", "objective": "", **describe(baseline_z),
                     **base, **{f"z{i+1}": v for i, v in enumerate(baseline_z)}})

    for r in rows:
        r["F_over_F_optimal_pct"] = 100.0 * (r["F"] / F_OPT - 1.0)
    flying = [r for r in rows if r["flies"] and r["design"] not in ("baseline",)]
    chosen = min(flying, key=lambda r: r["F"]) if flying else None
    for r in rows:
        r["chosen"] = r is chosen
    fields = ["design", "bound_deg", "objective", "F", "F_over_F_optimal_pct", "heading_turn_deg",
              "noise_h2", "sf_gm_db", "sf_pm_deg", "sf_disk_gm_db", "sf_disk_pm_deg",
              "ideal_rms_m", "ideal_max_m", "ideal_heading_max_deg", "noise_rms_m", "noise_max_m",
              "noise_heading_max_deg", "noise+gust_rms_m", "noise+gust_max_m",
              "noise+gust_heading_max_deg", "lqg_gm_db", "lqg_pm_deg", "flies", "chosen",
              *[f"z{i}" for i in range(1, 9)]]
    with open(here / "heading_front.csv", "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=fields)
        wr.writeheader()
        wr.writerows(rows)
    print("chosen:", chosen["design"] if chosen else None, flush=True)


    return rows


def load():
    rows = list(csv.DictReader(open(here / "heading_front.csv")))
    for r in rows:
        for k, v in r.items():
            if k not in ("design", "flies", "chosen") and v != "":
                r[k] = float(v)
        r["flies"], r["chosen"] = r["flies"] == "True", r["chosen"] == "True"
    return rows


rows = load() if "--plot-only" in sys.argv else sweep()
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig, ax = plt.subplots(figsize=(6.4, 4.4))
stagger = 0
for r in rows:
    head = max(r["ideal_heading_max_deg"], r["noise_heading_max_deg"],
               r["noise+gust_heading_max_deg"])
    if r["bound_deg"] != "":
        mk, col = ("o", "tab:green") if r["flies"] else ("x", "tab:red")
        label = f"bound {r['bound_deg']:g}" + (" (chosen)" if r["chosen"] else "")
    else:
        mk, col, label = ("v" if r["design"] == "F-optimal" else "s"), "tab:blue", r["design"]
    ax.plot(head, r["F"], mk, color=col, ms=7)
    dy = -9 if not r["flies"] else (3 + 11 * stagger if r["bound_deg"] != "" else 3)
    stagger += 1 if r["flies"] and r["bound_deg"] != "" else 0
    ax.annotate(label, (head, r["F"]), fontsize=7, xytext=(4, dy), textcoords="offset points",
                arrowprops={"arrowstyle": "-", "color": "0.6", "lw": 0.5})
ax.axvline(MAX_HEADING_DEG, ls=":", color="0.5")
ax.text(MAX_HEADING_DEG * 1.1, 8, "32 deg", fontsize=8, color="0.4")
ax.plot([], [], "o", color="tab:green", label=f"flies ({len(flight_seeds)} seeds)")
ax.plot([], [], "x", color="tab:red", label="diverges or |psi-psi_r| > 32 deg")
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_xlabel("worst |psi - psi_r| flown (deg; ideal, noise, noise+gust; 3 seeds)")
ax.set_ylabel("F (ITAE + effort)")
ax.set_title("DE under a heading-turn bound (max_heading_error_deg)", fontsize=9)
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=8, loc="center right")
fig.tight_layout()
fig.savefig(here / "heading_front.png", dpi=120)
