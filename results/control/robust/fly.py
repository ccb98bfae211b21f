#!/usr/bin/env python3
"""Flies designs of front.csv (and the F-optimal and baseline designs) in the
paper study's mission (`optbench-ma2017 paper figures`: ideal, noise, noise+gust,
seed 1) and writes flights.csv: whole-mission RMS and max position error
per condition, max tilt, and the LQG-loop plant-input margins that
`paper figures` reports. Usage: fly.py OPTBENCH."""
import csv
import math
import os
import subprocess
import sys
import tempfile
from pathlib import Path

here = Path(__file__).resolve().parent
optbench = sys.argv[1]
# The study's commands (`paper figures`) are its own executable, beside optbench.
study = os.path.join(os.path.dirname(optbench), "optbench-ma2017")
baseline = [3, 3, 3, 0, 0, 0, 0, 0]
f_optimal = [4, 3.999977188455853, -2, -1.7496673894405226, -0.00044411926049203363,
             0.50218649157379514, 2.366702909088394, -2]
designs = [("F-optimal (paper study)", "", f_optimal)]
with open(here / "front.csv") as f:
    for row in csv.DictReader(f):
        if row["noise_weight"] == "baseline":
            continue
        designs.append((f"noise_weight={row['noise_weight']}", row["noise_weight"],
                        [float(row[f"z{i}"]) for i in range(1, 9)]))


def summary(dir_, name):
    legs = list(csv.DictReader(open(dir_ / "flight_legs.csv")))
    out = {}
    for cond in ("ideal", "noise", "noise+gust"):
        rows = [r for r in legs if r["design"] == name and r["condition"] == cond]
        dur = [float(r["end_s"]) - float(r["start_s"]) for r in rows]
        rms = math.sqrt(sum(d * float(r["rms_m"]) ** 2 for d, r in zip(dur, rows)) / sum(dur))
        out[f"{cond}_rms_m"] = rms
        out[f"{cond}_max_m"] = max(float(r["max_m"]) for r in rows)
        out[f"{cond}_heading_max_deg"] = max(float(r["heading_max_deg"]) for r in rows)
    m = [r for r in csv.DictReader(open(dir_ / "margins.csv"))
         if r["design"] == name and r["loop"] == "lqg"]
    out["lqg_gain_margin_db"] = min(min(float(r["gain_margin_upper_db"]),
                                        -float(r["gain_margin_lower_db"])) for r in m)
    out["lqg_phase_margin_deg"] = min(float(r["phase_margin_deg"]) for r in m)
    return out


rows = []
with tempfile.TemporaryDirectory() as tmp:
    for label, w, z in designs:
        d = Path(tmp) / (w or "fopt")
        subprocess.run([study, "paper", "figures", "--best", *map(repr, z), "--baseline",
                        *map(str, baseline), "--seed", "1", "--out", str(d)], check=True,
                       capture_output=True)
        rows.append({"design": label, **summary(d, "best")})
        if not rows[:-1] or label.startswith("F-optimal"):
            base = {"design": "baseline", **summary(d, "baseline")}
        print(rows[-1], flush=True)
rows.append(base)
with open(here / "flights.csv", "w", newline="") as f:
    wr = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    wr.writeheader()
    wr.writerows(rows)
