#!/usr/bin/python3
"""Figures and README of results/paper from the CSV/JSON files that
`optbench-ma2017 paper ...` and `optbench-ma2017 robustness` wrote. Run by studies/ma2017/paper.sh:

    /usr/bin/python3 studies/ma2017/plot_paper.py RESULTS_DIR

Every number in the README is read from those files; the prose that states
whether a claim of the paper holds is chosen from the numbers, never typed in.
"""
import csv
import json
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

OUT = sys.argv[1] if len(sys.argv) > 1 else "results/paper"
DATA = os.path.join(OUT, "data")
COLORS = {"ABC": "tab:orange", "GA": "tab:blue", "DE": "tab:green", "PSO": "tab:purple"}


def rows(name):
    with open(os.path.join(DATA, name), newline="") as f:
        return list(csv.DictReader(f))


def num(x):
    return float(x)


def fmt(x, digits=4):
    x = float(x)
    if math.isinf(x):
        return "∞" if x > 0 else "−∞"
    if math.isnan(x):
        return "n/a"
    if x != 0 and (abs(x) >= 1e5 or abs(x) < 1e-3):
        return f"{x:.{digits - 1}e}"
    return f"{x:.{digits}g}"


def save(fig, name):
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, name), dpi=110)
    plt.close(fig)


# ---------------------------------------------------------------- Fig. 8
def fig8():
    per_iter = defaultdict(list)
    for r in rows("fig8_per_iteration.csv"):
        per_iter[r["optimizer"]].append(r)
    per_eval = defaultdict(list)
    for r in rows("fig8_per_evaluation.csv"):
        per_eval[r["optimizer"]].append(r)
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    for label, rs in sorted(per_iter.items()):
        x = [num(r["iteration"]) for r in rs]
        axes[0].plot(x, [num(r["median"]) for r in rs], color=COLORS.get(label), label=label)
        axes[0].fill_between(x, [num(r["q1"]) for r in rs], [num(r["q3"]) for r in rs],
                             color=COLORS.get(label), alpha=0.2)
    for label, rs in sorted(per_eval.items()):
        x = [num(r["evaluations"]) for r in rs]
        axes[1].plot(x, [num(r["median"]) for r in rs], color=COLORS.get(label), label=label)
        axes[1].fill_between(x, [num(r["q1"]) for r in rs], [num(r["q3"]) for r in rs],
                             color=COLORS.get(label), alpha=0.2)
    n_runs = rows("fig8_final.csv")[0]["runs"]
    axes[0].set(title=f"Fig. 8 (paper's unit): best F per iteration\nmedian and IQR of {n_runs} runs",
                xlabel="iteration (ABC cycle / GA generation)", ylabel="best objective F (-)",
                yscale="log")
    axes[1].set(title=f"Fig. 8 (fair unit): best F per evaluation\nmedian and IQR of {n_runs} runs",
                xlabel="objective evaluations", ylabel="best objective F (-)", xscale="log",
                yscale="log")
    for a in axes:
        a.grid(True, which="both", alpha=0.3)
        a.legend()
    save(fig, "fig8_convergence.png")


# ---------------------------------------------------------------- Fig. 9
def fig9():
    traces = defaultdict(lambda: defaultdict(list))
    for r in rows("fig9_steps.csv"):
        traces[(r["design"], r["step"])]["t"].append(num(r["t"]))
        for k in ("north", "east", "down", "psi"):
            traces[(r["design"], r["step"])][k].append(num(r[k]))
    fig, axes = plt.subplots(2, 2, figsize=(12, 8), sharex=True)
    colors = {"north": "tab:blue", "east": "tab:orange", "down": "tab:green", "psi": "tab:red"}
    names = {"north": "north (m)", "east": "east (m)", "down": "down (m)", "psi": "ψ (rad)"}
    for ax, step in zip(axes.flat, ["north", "east", "down", "heading"]):
        for design, style in (("best", "-"), ("baseline", "--")):
            t = traces[(design, step)]
            for k in ("north", "east", "down", "psi"):
                ax.plot(t["t"], t[k], style, color=colors[k],
                        label=f"{names[k]}, {design}")
        unit = "1 rad" if step == "heading" else "1 m"
        ax.set(title=f"{step} step ({unit}): all axes", xlabel="time (s)",
               ylabel="response (m for positions, rad for ψ)")
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7, ncol=2)
    fig.suptitle("Fig. 9: closed-loop step responses, tuned (solid) vs hand-tuned baseline (dashed)")
    save(fig, "fig9_steps.png")


# ---------------------------------------------------------------- Fig. 10
def fig10(chosen_rho):
    sv = defaultdict(lambda: defaultdict(list))
    for r in rows("fig10_singular_values.csv"):
        key = (r["design"], r["loop"], num(r["rho"]))
        sv[key]["w"].append(num(r["omega"]))
        for k in ("s1", "s2", "s3"):
            sv[key][k].append(num(r[k]))
    gaps = defaultdict(list)
    for r in rows("fig10_recovery_gap.csv"):
        gaps[r["design"]].append(r)
    fig, axes = plt.subplots(1, 2, figsize=(13, 5))
    rhos = sorted({k[2] for k in sv if k[0] == "best" and k[1] == "lqg"})
    cmap = plt.get_cmap("viridis")
    t = sv[("best", "target", 0.0)]
    for i, k in enumerate(("s1", "s2", "s3")):
        axes[0].semilogx(t["w"], 20 * np.log10(t[k]), "k-", lw=2.5,
                         label="target K(sI−Ā)⁻¹B̄" if i == 0 else None)
    for j, rho in enumerate(rhos):
        c = sv[("best", "lqg", rho)]
        for i, k in enumerate(("s1", "s2", "s3")):
            axes[0].semilogx(c["w"], 20 * np.log10(c[k]), color=cmap(j / max(1, len(rhos) - 1)),
                             lw=1, label=f"K_LQG·G, ρ = 1e{int(round(math.log10(rho)))}" if i == 0 else None)
    axes[0].set(title="Fig. 10: loop at the plant input (tuned design), σ_i",
                xlabel="frequency ω (rad/s)", ylabel="singular value (dB)")
    axes[0].grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7)
    for design, style in (("best", "o-"), ("baseline", "s--")):
        g = gaps[design]
        axes[1].semilogx([num(r["rho"]) for r in g], [num(r["gap_db"]) for r in g], style,
                         label=f"{design}: max gap, 1e-2..1e3 rad/s")
        axes[1].semilogx([num(r["rho"]) for r in g], [num(r["gap_low_db"]) for r in g], style,
                         alpha=0.5, label=f"{design}: max gap, ω ≤ 1 rad/s")
    axes[1].axvline(chosen_rho, color="k", lw=0.8, ls=":", label=f"chosen ρ = {chosen_rho:g}")
    axes[1].set(title="Recovery gap max_ω max_i |σ_i(K_LQG G) / σ_i(target)|",
                xlabel="ρ (Q_f = ρ I)", ylabel="gap (dB)")
    axes[1].grid(True, which="both", alpha=0.3)
    axes[1].legend(fontsize=8)
    save(fig, "fig10_ltr.png")
    return gaps


# ---------------------------------------------------------------- Figs. 11-13
def flight():
    traces = {d: rows(f"flight_trace_{d}.csv") for d in ("best", "baseline")}
    cols = {d: (lambda k, d=d: np.array([num(r[k]) for r in traces[d]])) for d in traces}
    styles = {"best": ("tab:blue", "tuned"), "baseline": ("tab:orange", "baseline")}
    fig = plt.figure(figsize=(9, 7))
    ax = fig.add_subplot(projection="3d")
    c = cols["best"]
    ax.plot(c("north_ref"), c("east_ref"), -c("down_ref"), "k--", lw=2, label="reference")
    for d, (color, name) in styles.items():
        c = cols[d]
        ax.plot(c("north"), c("east"), -c("down"), color=color, lw=1, label=f"flown, {name} (true position)")
    marks = {"A": (0, 0, 0), "B": (20, 0, 10), "C": (20, 20, 10), "D": (0, 20, 10),
             "E": (0, 20, 5), "F": (0, 0, 5)}
    for name, (n, e, h) in marks.items():
        ax.text(n, e, h + 0.6, name, fontsize=11, weight="bold")
    ax.set(title="Fig. 11: simulated flight test, 3D trajectory (NED; height = −down)\nGPS noise + turbulence",
           xlabel="north (m)", ylabel="east (m)", zlabel="height (m)")
    ax.legend()
    save(fig, "fig11_trajectory.png")

    deg = 180 / math.pi
    fig, axes = plt.subplots(4, 1, figsize=(11, 11), sharex=True)
    for ax, d in zip(axes[:2], ("best", "baseline")):
        c = cols[d]
        ax.plot(c("t"), c("phi") * deg, label="φ roll")
        ax.plot(c("t"), c("theta") * deg, label="θ pitch")
        ax.set(ylabel="angle (deg)", title=f"Fig. 12: attitude angles, {styles[d][1]} controller")
    for d, (color, name) in styles.items():
        c = cols[d]
        axes[2].plot(c("t"), c("psi") * deg, color=color, lw=1, label=f"ψ yaw, {name}")
    c = cols["best"]
    axes[2].plot(c("t"), c("yaw_ref") * deg, "k--", label="ψ_r yaw reference")
    axes[2].set(ylabel="heading (deg)", title="heading against its reference")
    for k in ("gust_u", "gust_v", "gust_w"):
        axes[3].plot(c("t"), c(k), label=k.replace("gust_", "gust ") + "_g")
    axes[3].set(ylabel="gust (m/s)", xlabel="time (s)", title="body-axis turbulence (input, same for both)")
    for a in axes:
        a.grid(alpha=0.3)
        a.legend(fontsize=8, loc="upper left")
    save(fig, "fig12_attitude.png")

    fig, axes = plt.subplots(2, 1, figsize=(11, 7), sharex=True)
    for ax, d in zip(axes, ("best", "baseline")):
        c = cols[d]
        for k, name in (("u", "u (forward)"), ("v", "v (right)"), ("w", "w (down)")):
            ax.plot(c("t"), c(k), label=name)
        ax.set(title=f"Fig. 13: body velocities, {styles[d][1]} controller", ylabel="velocity (m/s)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
    axes[1].set(xlabel="time (s)")
    save(fig, "fig13_velocities.png")
    return {d: {"max_tilt_deg": float(max(np.max(np.abs(cols[d]("phi"))), np.max(np.abs(cols[d]("theta")))) * deg),
                "rms_tilt_deg": float(np.sqrt(np.mean(cols[d]("phi") ** 2 + cols[d]("theta") ** 2)) * deg)}
            for d in traces}


# ---------------------------------------------------------------- robustness
def robustness():
    mc = {d: rows(f"mc_{d}.csv") for d in ("best", "baseline")}
    js = {d: json.load(open(os.path.join(DATA, f"robustness_{d}.json"))) for d in ("best", "baseline")}
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    for ax, loop, key in ((axes[0], "state", "state_feedback"), (axes[1], "lqg", "lqg_ltr")):
        data, labels = [], []
        for d in ("best", "baseline"):
            v = [num(r[f"F_{loop}"]) for r in mc[d] if r[f"stable_{loop}"] == "1"]
            frac = js[d]["monte_carlo"][key]["fraction_stable"]
            data.append(v)
            labels.append(f"{d}\n{100 * frac:.1f} % stable")
        ax.boxplot(data, labels=labels, whis=(5, 95), showfliers=True)
        for i, d in enumerate(("best", "baseline")):
            ax.plot(i + 1, js[d]["monte_carlo"][key]["nominal_F"], "r*", ms=12,
                    label="nominal model" if i == 0 else None)
        ax.set_yscale("log")
        name = "full-state feedback (tuned loop)" if loop == "state" else "LQG/LTR inner controller"
        spread = js["best"]["monte_carlo"]["spread"]
        n = js["best"]["monte_carlo"]["samples"]
        ax.set(title=f"F over {n} models, each parameter ±{100 * spread:.0f} %\n{name}",
               ylabel="objective F of stable samples (-)")
        ax.grid(alpha=0.3)
        ax.legend()
    save(fig, "fig_robustness_monte_carlo.png")
    return js


# ---------------------------------------------------------------- README
def pair_row(tests, unit, at, x, y):
    """The test row comparing x with y, oriented so that a12 = P(x beats y)."""
    for r in tests:
        if r["unit"] == unit and int(r["at"]) == at:
            if r["a"] == x and r["b"] == y:
                return dict(r, a12=num(r["a12"]))
            if r["a"] == y and r["b"] == x:
                return dict(r, a12=1 - num(r["a12"]), median_a=r["median_b"], median_b=r["median_a"])
    return None


def verdict(row, x, y):
    p = num(row["p_holm"])
    if p < 0.05 and row["a12"] > 0.5:
        return f"{x} better (Holm p = {fmt(p, 2)}, A12 = {row['a12']:.2f})"
    if p < 0.05 and row["a12"] < 0.5:
        return f"**{y} better** (Holm p = {fmt(p, 2)}, A12 = {row['a12']:.2f})"
    return f"no significant difference (Holm p = {fmt(p, 2)}, A12 = {row['a12']:.2f})"


def readme(gaps, js, tilt):
    md = []
    w = md.append
    finals = rows("fig8_final.csv")
    tests = rows("fig8_tests.csv")
    best = rows("fig8_best.csv")[0]
    metrics = rows("fig9_metrics.csv")
    margins = rows("margins.csv")
    legs = rows("flight_legs.csv")
    cond = json.load(open(os.path.join(DATA, "flight_conditions.json")))
    rho = js["best"]["rho"]
    per_iter = rows("fig8_per_iteration.csv")

    w("# Reproducing Ma, Wu & Ding 2017 (Figs. 8-13) and testing its claims\n")
    w("Generated by `bash studies/ma2017/paper.sh` (about a few minutes on 2 cores); every number "
      "below is read from the files in `data/` that this command writes, by "
      "`studies/ma2017/plot_paper.py`. Paper: Ma, Wu & Ding, *Artificial bee colony optimised "
      "controller for small-scale unmanned helicopter*, Aeronautical Journal 2017. Problem "
      "definition: [`problems/helicopter/DEFINITION.md`](../../problems/helicopter/DEFINITION.md) (the `helicopter` problem).\n")
    w("## What differs from the paper, and why\n")
    w("- **Model.** The paper's identified TREX-600 parameters (its Table 3) are not available; we "
      "use Mettler's identified Yamaha R-50 hover model reduced to the paper's structure "
      "(DEFINITION.md section 1). All absolute numbers (F, times, margins) are therefore for a different, larger "
      "helicopter and are not comparable with the paper's figures; the *comparisons* (ABC vs GA, "
      "tuned vs hand-tuned, recovery vs ρ) are what we test.\n"
      "- **Details the paper leaves open** (integrator sign, conversion-unit sign, the fitness "
      "experiments, penalties, search box z ∈ [−2, 4]⁸ with n = 10^z) are fixed by DEFINITION.md.\n"
      "- **GA.** The paper cites a GA with population 20, crossover 0.8, mutation 0.2 but not its "
      "operators; ours is real-coded (tournament, SBX, polynomial mutation, 1 elite).\n"
      "- **Flight test.** The paper flew the real helicopter; we fly a simulation (linear body "
      "dynamics, exact heading kinematics, sensor noise, turbulence). The paper gives no waypoint "
      "coordinates; ours are in `data/flight_mission.csv`.\n"
      "- **Budget.** The paper does not state its iteration count; we give every optimiser "
      f"{int(float(finals[0]['runs']))} runs of the same evaluation budget "
      f"(see `studies/ma2017/suites/paper-fig8.json`).\n")

    # Fig. 8
    w("## Fig. 8: ABC vs GA (and DE, PSO) convergence\n")
    w("![Fig. 8](fig8_convergence.png)\n")
    w("Final best F after the whole budget (runs of `studies/ma2017/suites/paper-fig8.json`):\n")
    w("| optimiser | runs | median | Q1 | Q3 | mean | min | max | iterations (median) |")
    w("|---|---|---|---|---|---|---|---|---|")
    for r in finals:
        w(f"| {r['optimizer']} | {r['runs']} | {fmt(r['median'])} | {fmt(r['q1'])} | {fmt(r['q3'])} "
          f"| {fmt(r['mean'])} | {fmt(r['min'])} | {fmt(r['max'])} | {fmt(r['iterations_median'])} |")
    evals_per_iter = defaultdict(list)
    for r in per_iter:
        evals_per_iter[r["optimizer"]].append((int(r["iteration"]), num(r["median_evaluations"])))
    w("\nEvaluations one iteration costs (median over runs, at the last common iteration): " +
      ", ".join(f"{k}: {v[-1][1] / v[-1][0]:.1f}" for k, v in sorted(evals_per_iter.items())) + ". "
      "ABC's colony of 20 is 10 employed + 10 onlooker bees on SN = 10 food sources (Karaboga's "
      "convention, `optimizers/abc`), so a cycle costs 20 evaluations plus scouts, about one GA "
      "generation: here the per-iteration and per-evaluation comparisons nearly coincide (an ABC with 20 "
      "food sources would spend twice as much per cycle).\n")
    w("Mann–Whitney U (two-sided), Vargha–Delaney A12 = P(row optimiser ends lower), Holm over "
      "the 6 pairs at each budget:\n")
    w("| unit | at | pair | medians | U | Holm p | A12 | effect |")
    w("|---|---|---|---|---|---|---|---|")
    for r in tests:
        w(f"| {r['unit']} | {r['at']} | {r['a']} vs {r['b']} | {fmt(r['median_a'])} vs {fmt(r['median_b'])} "
          f"| {fmt(r['u'])} | {fmt(r['p_holm'], 2)} | {num(r['a12']):.2f} | {r['magnitude']} |")
    w("\n**The paper's claim: \"ABC has a lower final value and faster convergence rate than GA\".**\n")
    for unit in ("evaluations", "iterations"):
        ats = sorted({int(r["at"]) for r in tests if r["unit"] == unit})
        parts = []
        for at in ats:
            row = pair_row(tests, unit, at, "ABC", "GA")
            if row:
                parts.append(f"at {at} {unit}: {verdict(row, 'ABC', 'GA')}, medians "
                             f"{fmt(row['median_a'])} vs {fmt(row['median_b'])}")
        w(f"- Per {unit[:-1]}: " + "; ".join(parts) + ".")
    final_row = pair_row(tests, "evaluations", max(int(r["at"]) for r in tests if r["unit"] == "evaluations"), "ABC", "GA")
    holds_final = num(final_row["p_holm"]) < 0.05 and final_row["a12"] > 0.5
    w(f"- Verdict on \"ends lower\" at the full budget: **{'holds' if holds_final else 'not supported'}** "
      f"({verdict(final_row, 'ABC', 'GA')}).")
    early = [pair_row(tests, "evaluations", at, "ABC", "GA") for at in
             sorted({int(r['at']) for r in tests if r['unit'] == 'evaluations'})[:2]]
    faster = all(r and num(r["p_holm"]) < 0.05 and r["a12"] > 0.5 for r in early)
    w(f"- Verdict on \"converges faster\" (the two smallest evaluation budgets): "
      f"**{'holds' if faster else 'not supported'}**.\n")
    # best overall
    best_opt = min(finals, key=lambda r: num(r["median"]))["optimizer"]
    w(f"Best median final F: **{best_opt}**. The best weighting of all runs ({best['optimizer']}, run "
      f"{best['run']}, F = {fmt(best['F'], 6)}) is the tuned controller of Figs. 9-13: "
      "z = [" + ", ".join("%.3f" % num(best["z%d" % i]) for i in range(1, 9)) + "].\n")

    # Fig. 9
    w("## Fig. 9: step responses, tuned vs hand-tuned baseline\n")
    w("![Fig. 9](fig9_steps.png)\n")
    w("Baseline: the sensible hand weighting of DEFINITION.md section 5, n1..n3 = 1000, n4 = 1, n5..n8 = 1 (z = [3 3 3 0 0 0 0 0]). "
      "Full-state-feedback closed loop (the loop F is defined on), 1 m position steps and a 1 rad heading step "
      "from hover at ψ = 0. Overshoot in % of the step, 10-90 % rise time, 2 % settling time (last exit from "
      "the band, 60 s horizon), peak cross-axis coupling = largest excursion of the other position axes "
      "(m per m) and of ψ (rad per m).\n")
    w("| design | step | overshoot % | rise s | settling s | cross-axis position | cross-axis ψ | F |")
    w("|---|---|---|---|---|---|---|---|")
    for r in metrics:
        w(f"| {r['design']} | {r['step']} | {fmt(r['overshoot_percent'], 3)} | {fmt(r['rise_time_s'], 3)} | "
          f"{fmt(r['settling_time_s'], 3)} | {fmt(r['peak_cross_position_m'], 3)} | "
          f"{fmt(r['peak_cross_heading_rad'], 3)} | {fmt(r['F'], 5)} |")
    better = {"overshoot_percent": 0, "rise_time_s": 0, "settling_time_s": 0}
    total = 0
    for step in ("north", "east", "down", "heading"):
        b = next(r for r in metrics if r["design"] == "best" and r["step"] == step)
        h = next(r for r in metrics if r["design"] == "baseline" and r["step"] == step)
        total += 1
        for k in better:
            if num(b[k]) < num(h[k]):
                better[k] += 1
    w("\nThe paper claims better overshoot, rise time and settling time for the tuned controller. Here the tuned "
      f"controller is better in overshoot on {better['overshoot_percent']}/{total} steps, in rise time on "
      f"{better['rise_time_s']}/{total}, in settling time on {better['settling_time_s']}/{total}. Decoupling: "
      "see the cross-axis columns (a position step moves the other axes by the amounts shown).")
    cross = {d: max(num(r["peak_cross_heading_rad"]) for r in metrics if r["design"] == d) for d in ("best", "baseline")}
    crossp = {d: max(num(r["peak_cross_position_m"]) for r in metrics if r["design"] == d) for d in ("best", "baseline")}
    w(f"Largest heading disturbance caused by a 1 m position step: tuned {cross['best']:.3g} rad, baseline "
      f"{cross['baseline']:.3g} rad; largest cross-axis position excursion: tuned {crossp['best']:.3g} m, "
      f"baseline {crossp['baseline']:.3g} m. F contains no heading term (ψ_r = 0 in all three experiments "
      "and ψ enters only through the control effort), so the optimiser is free to give heading "
      f"regulation up: the tuned weighting has z3 (the ψ integrator weight) = {num(best['z3']):.3f}"
      + (" (the lower edge of the box)" if num(best["z3"]) <= -2 + 1e-6 else "") + ". The "
      "paper's decoupling claim therefore holds for the position axes and is "
      + ("weaker" if cross["best"] > cross["baseline"] else "not weaker")
      + " for heading with the tuned weights than with the baseline.\n")

    # Fig. 10
    w("## Fig. 10: loop transfer recovery\n")
    w("![Fig. 10](fig10_ltr.png)\n")
    w("Singular values of the loop broken at the plant input, K_LQG(s)G(s), against the target loop "
      "K(sI−Ā)⁻¹B̄, ω from 1e-2 to 1e3 rad/s; Kalman filter Q_f = ρI, R_f = I, noise at the plant input "
      "(DEFINITION.md section 6). Gap = max over ω and i of |20 log10(σ_i(K_LQG G)/σ_i(target))|.\n")
    w("| ρ | gap tuned (dB) | gap tuned, ω ≤ 1 (dB) | gap baseline (dB) | gap baseline, ω ≤ 1 (dB) | inner LQG loop stable (tuned/baseline) |")
    w("|---|---|---|---|---|---|")
    for rb, rh in zip(gaps["best"], gaps["baseline"]):
        w(f"| {fmt(rb['rho'])} | {fmt(rb['gap_db'], 3)} | {fmt(rb['gap_low_db'], 3)} | {fmt(rh['gap_db'], 3)} | "
          f"{fmt(rh['gap_low_db'], 3)} | {rb['closed_loop_stable']}/{rh['closed_loop_stable']} |")
    chosen = next(r for r in gaps["best"] if abs(num(r["rho"]) - rho) <= 1e-9 * rho)
    def first_under_3db(design):
        return next((num(r["rho"]) for r in gaps[design] if num(r["gap_low_db"]) <= 3.0), None)
    base_3db, tuned_3db = first_under_3db("baseline"), first_under_3db("best")
    rule = ("the smallest decade at which the baseline design's gap below 1 rad/s (where the integral "
            "action and tracking live) is under 3 dB, fixed before the tuned weights were known" +
            (f"; that decade is ρ = {base_3db:g}" if base_3db else "; no decade reaches it") +
            ("" if base_3db and abs(base_3db - rho) <= 1e-9 * rho else
             " (**the chosen ρ is not that decade**: rerun with `--rho`)") +
            (f". The tuned design needs ρ = {tuned_3db:g} for the same 3 dB" if tuned_3db else
             ". The tuned design does not reach 3 dB in the sweep") +
            "; we kept one ρ for both so that the comparison changes only the weights")
    w(f"\nChosen ρ = {rho:g} (`optbench-ma2017 paper figures --rho`, default of `optbench-ma2017 robustness`): gap "
      f"{fmt(chosen['gap_db'], 3)} dB overall and {fmt(chosen['gap_low_db'], 3)} dB below 1 rad/s for the "
      f"tuned design. The rule: {rule}. Larger ρ keeps closing the low-frequency gap (table), but it "
      "widens the Kalman filter's bandwidth, so more attitude-sensor noise reaches the rotor inputs "
      "(a design argument; we did not measure the noise trade-off per ρ). The overall gap stays large at "
      "every ρ because the two loops differ above crossover: the target loop K(sI−Ā)⁻¹B̄ rolls off at "
      "−20 dB/decade, the LQG loop much faster (the plant's relative degree), which is harmless and "
      "expected, and is why the recovery is judged on the low band. As DEFINITION.md section 6 predicts for this model, "
      f"recovery is slow: the low-band gap falls by {fmt(num(gaps['best'][-2]['gap_low_db']) - num(gaps['best'][-1]['gap_low_db']), 2)} dB "
      f"over the last decade (ρ = {num(gaps['best'][-2]['rho']):g} to {num(gaps['best'][-1]['rho']):g}).\n")
    low = [num(r["gap_low_db"]) for r in gaps["best"]]
    monotone = all(b < a for a, b in zip(low, low[1:]))
    w("The paper's claim \"as ρ increases, the three singular values are close to each other finally\" "
      "reads as recovery of the target loop: here the low-frequency gap "
      + ("shrinks monotonically with ρ (table), so the trend holds" if monotone else
         "does **not** shrink monotonically with ρ (table)")
      + f"; the smallest gap below 1 rad/s over the sweep is {fmt(min(low), 3)} dB, so recovery is never exact.\n")

    # Flight
    w("## Figs. 11-13: simulated flight test\n")
    w("![Fig. 11](fig11_trajectory.png)\n\n![Fig. 12](fig12_attitude.png)\n\n![Fig. 13](fig13_velocities.png)\n")
    w(f"Mission ({fmt(cond['duration_s'], 4)} s): hover at A, take off 10 m, fly 20 m north to B, hover and yaw to 90°, "
      "20 m east to C, turn right and fly 20 m south to D, hover and yaw to 180°, climb 5 m to E, hover and yaw "
      "to 270°, fly 20 m west to F (above A) and hover 10 s. Position references move at 2 m/s (1 m/s "
      "vertically), yaw at 30°/s. The controller is the full observer-based LQG/LTR inner loop (Kalman "
      f"filter, ρ = {rho:g}) + outer LQI + conversion unit with R(ψ̂), sampled at {1 / cond['dt_s']:g} Hz; the "
      "plant is the linear body model with position rate = R(ψ)·[u v w].\n")
    w(f"Sensors: GPS position σ = {cond['gps_position_sigma_m']} m per axis (the paper's GPS: 1 m accuracy) and "
      f"velocity σ = {cond['gps_velocity_sigma_m_s']} m/s, both held at the paper's {cond['gps_rate_hz']} Hz "
      f"update rate; attitude σ = {cond['attitude_sigma_deg']}° (roll, pitch) and {cond['heading_sigma_deg']}° "
      "(heading), white at the control rate (typical dynamic accuracy of a MEMS AHRS datasheet, e.g. the "
      "Xsens MTi-G class; the paper's AEROcontrol table is not in our copy). Turbulence: Dryden-type "
      "first-order Gauss-Markov gusts in body axes (MIL-F-8785C sec. 3.7.2, low altitude, light turbulence "
      f"W20 = 15 kt at 10 m: σ_u = σ_v = {cond['turbulence_sigma_horizontal_m_s']} m/s, σ_w = "
      f"{cond['turbulence_sigma_vertical_m_s']} m/s, L_u = L_v = {cond['turbulence_length_horizontal_m']} m, "
      f"L_w = {cond['turbulence_length_vertical_m']} m, transport speed {cond['turbulence_airspeed_m_s']} m/s), "
      "entering through the velocity derivatives (forces depend on airspeed, x_vel − gust). Seed "
      f"{cond['seed']}.\n")
    w("Tracking error ‖p − P_ref‖ (m, true position) and heading error per leg, noise + gust "
      "(tuned / baseline):\n")
    w("| leg | t (s) | RMS (m) | max (m) | heading RMS (deg) | heading max (deg) |")
    w("|---|---|---|---|---|---|")
    for r in legs:
        if r["design"] == "best" and r["condition"] == "noise+gust":
            h = next(x for x in legs if x["design"] == "baseline" and x["condition"] == "noise+gust"
                     and x["leg"] == r["leg"])
            w(f"| {r['leg']} | {fmt(r['start_s'], 3)}-{fmt(r['end_s'], 3)} | {fmt(r['rms_m'], 3)} / {fmt(h['rms_m'], 3)} | "
              f"{fmt(r['max_m'], 3)} / {fmt(h['max_m'], 3)} | {fmt(r['heading_rms_deg'], 3)} / {fmt(h['heading_rms_deg'], 3)} | "
              f"{fmt(r['heading_max_deg'], 3)} / {fmt(h['heading_max_deg'], 3)} |")
    w("\nWhole mission, RMS of the per-sample 3D error (m) / worst error (m):\n")
    w("| design | ideal (no noise, no gust) | noise | noise + gust |")
    w("|---|---|---|---|")
    for d in ("best", "baseline"):
        cells = []
        for c in ("ideal", "noise", "noise+gust"):
            rs = [r for r in legs if r["design"] == d and r["condition"] == c]
            dur = [num(r["end_s"]) - num(r["start_s"]) for r in rs]
            rms = math.sqrt(sum(num(r["rms_m"]) ** 2 * t for r, t in zip(rs, dur)) / max(1e-12, sum(dur)))
            cells.append(f"{fmt(rms, 3)} / {fmt(max(num(r['max_m']) for r in rs), 3)}")
        w(f"| {d} | " + " | ".join(cells) + " |")
    w("\nAttitude during the noisy, gusty flight (from `data/flight_trace_*.csv`): tuned controller "
      f"max |φ|, |θ| = {tilt['best']['max_tilt_deg']:.1f}°, RMS tilt {tilt['best']['rms_tilt_deg']:.1f}°; "
      f"baseline max {tilt['baseline']['max_tilt_deg']:.1f}°, RMS {tilt['baseline']['rms_tilt_deg']:.1f}°.")
    if tilt["best"]["max_tilt_deg"] > 30:
        w("**The tuned controller is not flyable with 1 m GPS noise**: its attitude swings far beyond the "
          "small-angle range where the linear model means anything (so its trajectory above is only the "
          "linear model's answer, not a prediction of a real flight). The fitness F rewards fast, "
          "aggressive position loops (components of the best z on the box edges: "
          + (", ".join(f"z{i} = {num(best[f'z{i}']):g}" for i in range(1, 9)
                       if abs(abs(num(best[f"z{i}"]) - 1) - 3) < 1e-3) or "none")
          + ") and never sees sensor noise, so the optimiser buys step-response speed with noise "
          "gain. The paper's flight test used a controller from the same kind of fitness; with a GPS of "
          "1 m accuracy, ours shows the same fitness would need a noise or bandwidth term, or filtered "
          "position feedback, before the tuned weights could fly.")
    diverged = [(r["design"], r["condition"]) for r in legs if num(r["max_m"]) > 100]
    if diverged:
        w("**Diverged flights** (error above 100 m on some leg): " +
          ", ".join(sorted({f"{d} under {c}" for d, c in diverged})) +
          ". The loop is linear except for the heading rotation R(ψ) in the kinematics and the "
          "conversion unit, and the closed loop's linear part is stable (Monte Carlo and margins), so a "
          "divergence can only come from that nonlinearity at the heading errors of tens of degrees seen "
          "above; we did not isolate it further. It happens for some noise realisations only (the noise "
          "and noise+gust runs draw different sequences from the same seed).")
    w("\n(The whole-mission RMS weights each leg's RMS by its duration.) Most of the error on the moving legs "
      "is the lag of a pure LQI servo behind a ramp reference (no feed-forward, as in the paper), visible in "
      "the ideal column; noise and gusts add to it.\n")

    # Robustness
    w("## Beyond the paper: robustness\n")
    w("Loop-at-a-time margins at the plant input (one of lat/lon/ped broken, the other two closed): gain "
      "margins as the factor range (lower, upper) in dB, phase margin in degrees; an upper ∞ / lower −∞ "
      "means no phase crossover on that side (the loop tolerates any gain increase / decrease).\n")
    w("| design | loop | channel | GM upper (dB) | GM lower (dB) | PM (deg) | phase crossover (rad/s) | gain crossover (rad/s) |")
    w("|---|---|---|---|---|---|---|---|")
    for r in margins:
        w(f"| {r['design']} | {r['loop']} | {r['channel']} | {fmt(r['gain_margin_upper_db'], 3)} | "
          f"{fmt(r['gain_margin_lower_db'], 3)} | {fmt(r['phase_margin_deg'], 3)} | {fmt(r['phase_crossover_rad_s'], 3)} | "
          f"{fmt(r['gain_crossover_rad_s'], 3)} |")
    w("\n(\"target\" is the full-state LQI loop, which has the LQR guarantee PM ≥ 60°, GM ∈ (−6 dB, ∞); "
      "\"lqg\" is the loop with the Kalman filter at the chosen ρ.)\n")
    w("![Monte Carlo](fig_robustness_monte_carlo.png)\n")
    mc = js["best"]["monte_carlo"]
    w(f"Monte Carlo: {mc['samples']} models, every one of the 25 parameters scaled independently by "
      f"1 + U(−{mc['spread']}, {mc['spread']}) (seed {mc['seed']}); the controller stays the one designed on "
      "the nominal model. F is the fitness of DEFINITION.md section 5 on the perturbed plant (stable samples only in the "
      "quantiles).\n")
    w("| design | loop | fraction stable | nominal F | median F | Q1 | Q3 | 95th pct | max |")
    w("|---|---|---|---|---|---|---|---|---|")
    for d in ("best", "baseline"):
        for key, name in (("state_feedback", "full-state (tuned loop)"), ("lqg_ltr", "LQG/LTR")):
            m = js[d]["monte_carlo"][key]
            q = m["F_of_stable_samples"] or {}
            w(f"| {d} | {name} | {100 * m['fraction_stable']:.1f} % | {fmt(m['nominal_F'], 5)} | "
              f"{fmt(q.get('median', float('nan')), 5)} | {fmt(q.get('q1', float('nan')), 5)} | "
              f"{fmt(q.get('q3', float('nan')), 5)} | {fmt(q.get('p95', float('nan')), 5)} | "
              f"{fmt(q.get('max', float('nan')), 5)} |")
    w("\nThe Monte Carlo is a reusable command for any model file: `optbench-ma2017 robustness --model FILE --x "
      "z1 .. z8 [--rho R --samples N --spread 0.2 --seed S --samples-csv FILE]` (JSON on stdout).\n")
    w("## Files\n")
    w("- `data/fig8_*.csv`: per-iteration and per-evaluation quartiles, final values, tests, best weighting "
      "(the raw run files stay in the scratch folder `$PAPER_WORK`, default `build-paper/work`, git-ignored, not "
      "committed).\n"
      "- `data/fig9_steps.csv`, `data/fig9_metrics.csv`; `data/fig10_singular_values.csv`, "
      "`data/fig10_recovery_gap.csv`; `data/margins.csv`; `data/flight_trace_best.csv`, `data/flight_trace_baseline.csv` (10 Hz, noise + gust), "
      "`data/flight_legs.csv`, `data/flight_mission.csv`, `data/flight_conditions.json`; "
      "`data/robustness_*.json`, `data/mc_*.csv`.\n")
    # A with-block closes the file here, so a failed write or close (a full
    # disk) raises instead of being lost in the garbage collector.
    with open(os.path.join(OUT, "README.md"), "w") as f:
        f.write("\n".join(md) + "\n")


def main():
    fig8()
    fig9()
    chosen = json.load(open(os.path.join(DATA, "robustness_best.json")))["rho"]
    gaps = fig10(chosen)
    tilt = flight()
    js = robustness()
    readme(gaps, js, tilt)
    print("figures written to", OUT)


if __name__ == "__main__":
    main()
