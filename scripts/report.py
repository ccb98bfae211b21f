#!/usr/bin/python3
"""Figures for `optbench report DIR`, drawn from the CSV files it writes.

Reads DIR/stats.json (problem/optimiser order, targets, aggregated views),
DIR/runs.csv, DIR/convergence.csv and DIR/hits.csv; writes
DIR/figures/{convergence,final_values,ecdf}.{png,svg} for suites of at most
MANY_PROBLEMS problems and, for problems with a known optimum,
DIR/figures/ecdf_aggregated_d<D>.{png,svg} (COCO-style runtime ECDF over
functions and targets, x = evaluations / D, with the virtual best) and, for
control problems (DIR/step_responses.csv, the simulated closed loops of each
optimiser's best controller), DIR/figures/step_responses_<problem>.{png,svg}.
Where a problem's optimum is known (stats.json f_opt), its convergence and
final-value panels plot the precision f - f_opt on a log axis with a floor at
its final (smallest) target precision, and say so in the title and on the axis.
Uses matplotlib (Debian: python3-matplotlib)
with the non-interactive Agg backend. Exit status 3 means matplotlib or numpy
is missing, so the caller can say what to install.
"""
import csv
import json
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as error:  # pragma: no cover - depends on the machine
    sys.stderr.write(f"report.py: {error}; install python3-matplotlib and python3-numpy\n")
    sys.exit(3)


# Above this many problems the per-problem panels are left out (as in the
# Markdown report, harness/report.cpp).
MANY_PROBLEMS = 30


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def grid_shape(n):
    cols = min(3, n)
    return math.ceil(n / cols), cols


def make_axes(n, title):
    rows, cols = grid_shape(n)
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 3.9 * rows), squeeze=False)
    for extra in axes.flat[n:]:
        extra.set_visible(False)
    fig.suptitle(title, fontsize=13)
    return fig, list(axes.flat[:n])


def y_scale(ax, values):
    """Log scale where every value is positive; symmetric log if some are zero."""
    values = np.asarray([v for v in values if np.isfinite(v)])
    if values.size == 0:
        return
    if values.min() > 0:
        ax.set_yscale("log")
    elif values.min() >= 0 and values.max() > 0:
        # Exact zeros (optimum reached): linear just around 0, log above;
        # the axis starts at 0 since no value is negative.
        positive = values[values > 0]
        ax.set_yscale("symlog", linthresh=float(positive.min()))
        ax.set_ylim(bottom=0.0)


def precision_floor(problem):
    """Where the optimum f_opt is known: the floor of a precision axis, the
    final (smallest positive) target precision, 1e-8 (COCO's final target)
    when the problem has none; None where f_opt is unknown."""
    f_opt = problem.get("f_opt")
    if f_opt is None:
        return None
    precisions = [t - f_opt for t in problem.get("targets", []) if t - f_opt > 0]
    return min(precisions) if precisions else 1e-8


def as_precision(values, problem, floor):
    """f - f_opt, at least `floor` (a log axis shows no zero: COCO's plots do the same)."""
    return np.maximum(np.asarray(values, dtype=float) - problem["f_opt"], floor)


def mark_precision_axis(ax, floor, what):
    ax.set_yscale("log")
    ax.set_ylim(bottom=floor / 2)
    ax.set_ylabel(f"{what} f − f_opt")
    ax.text(0.01, 0.01, f"f − f_opt, floor {floor:.0e} (final target)", transform=ax.transAxes,
            ha="left", va="bottom", fontsize=7, color="grey")


def save(fig, out_dir, name):
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out_dir, f"{name}.{ext}"), dpi=110)
    plt.close(fig)


def convergence_figure(stats, convergence, out_dir):
    # Best-so-far of each run as a step function of evaluations, sampled on a
    # common log-spaced grid; the trace records every improvement, so the
    # value at any grid point is exact.
    traces = {}
    for row in convergence:
        key = (row["problem"], row["optimizer"], int(row["run"]))
        traces.setdefault(key, ([], []))
        traces[key][0].append(int(row["evaluation"]))
        traces[key][1].append(float(row["best"]))
    budget = max(max(e) for e, _ in traces.values()) if traces else 1
    grid = np.unique(np.round(np.logspace(0, math.log10(max(budget, 2)), 200)).astype(int))
    problems = stats["problems"]
    title = "Convergence: median best-so-far, IQR band"
    if any(p.get("f_opt") is not None for p in problems):
        title += " (f − f_opt on a log axis where the optimum is known)"
    fig, axes = make_axes(len(problems), title)
    for ax, problem in zip(axes, problems):
        floor = precision_floor(problem)
        shown = []
        for opt in problem["optimizers"]:
            runs = [v for (p, o, _), v in traces.items() if p == problem["label"] and o == opt["label"]]
            if not runs:
                continue
            curves = []
            for evals, best in runs:
                idx = np.searchsorted(np.asarray(evals), grid, side="right") - 1
                curve = np.where(idx >= 0, np.asarray(best)[np.clip(idx, 0, None)], np.nan)
                curves.append(curve)
            curves = np.vstack(curves)
            if floor is not None:
                curves = as_precision(curves, problem, floor)
            median = np.nanmedian(curves, axis=0)
            q1, q3 = np.nanpercentile(curves, [25, 75], axis=0)
            line, = ax.plot(grid, median, label=f"{opt['label']} (n={len(runs)})")
            ax.fill_between(grid, q1, q3, color=line.get_color(), alpha=0.2, linewidth=0)
            shown.extend(q1[np.isfinite(q1)])
            shown.extend(q3[np.isfinite(q3)])
        ax.set_xscale("log")
        # Penalties (values of designs the problem calls invalid) would
        # stretch the axis over orders of magnitude and squash the range where
        # the valid designs are compared: cut the axis below them.
        cut = problem.get("penalty_min")
        top = problem.get("feasible_max")
        ax.set_title(problem["label"])
        ax.set_xlabel("function evaluations")
        ax.grid(True, which="major", alpha=0.3)
        ax.legend(fontsize=8)
        if floor is not None:
            mark_precision_axis(ax, floor, "best-so-far")
            continue
        if cut is not None and top is not None:
            shown = [v for v in shown if v < cut]
        y_scale(ax, shown)
        if cut is not None and top is not None and shown:
            ax.set_ylim(top=min(cut, 2.0 * max(shown)))
            ax.text(0.99, 0.99, f"penalties (>= {cut:.3g}) cut", transform=ax.transAxes,
                    ha="right", va="top", fontsize=7, color="grey")
        ax.set_ylabel("best-so-far value")
    save(fig, out_dir, "convergence")


def final_values_figure(stats, runs, out_dir):
    problems = stats["problems"]
    title = "Final best value per run"
    if any(p.get("f_opt") is not None for p in problems):
        title += " (f − f_opt on a log axis where the optimum is known)"
    fig, axes = make_axes(len(problems), title)
    for ax, problem in zip(axes, problems):
        floor = precision_floor(problem)
        labels, data = [], []
        for opt in problem["optimizers"]:
            values = [float(r["best_value"]) for r in runs
                      if r["problem"] == problem["label"] and r["optimizer"] == opt["label"]]
            if values and floor is not None:
                values = list(as_precision(values, problem, floor))
            if values:
                labels.append(opt["label"])
                data.append(values)
        ax.boxplot(data, labels=labels, showmeans=True,
                   meanprops=dict(marker="^", markerfacecolor="white", markeredgecolor="black"))
        for i, values in enumerate(data, start=1):  # the runs themselves, jittered
            jitter = np.random.default_rng(i).uniform(-0.12, 0.12, len(values))
            ax.scatter(np.full(len(values), i) + jitter, values, s=8, alpha=0.5, color="grey", zorder=3)
        ax.set_title(problem["label"])
        ax.set_xlabel("optimiser")
        if floor is not None:
            mark_precision_axis(ax, floor, "final")
        else:
            y_scale(ax, [v for values in data for v in values])
            ax.set_ylabel("final best value")
        ax.grid(True, axis="y", alpha=0.3)
        ax.tick_params(axis="x", labelrotation=20)
    from matplotlib.lines import Line2D
    fig.legend(handles=[Line2D([], [], color="orange", label="median"),
                        Line2D([], [], marker="^", linestyle="", markerfacecolor="white",
                               markeredgecolor="black", label="mean"),
                        Line2D([], [], marker="o", linestyle="", color="grey", alpha=0.5, label="runs")],
               loc="upper right", fontsize=8)
    save(fig, out_dir, "final_values")


def ecdf_figure(stats, hits, out_dir):
    # COCO-style runtime ECDF: over all (run, target) pairs of an optimiser,
    # the fraction whose target was reached within x evaluations.
    budget = max((int(h["evaluations_used"]) for h in hits), default=1)
    problems = stats["problems"]
    fig, axes = make_axes(len(problems), "Runtime ECDF to the targets")
    for ax, problem in zip(axes, problems):
        for opt in problem["optimizers"]:
            rows = [h for h in hits if h["problem"] == problem["label"] and h["optimizer"] == opt["label"]]
            if not rows:
                continue
            reached = np.sort([int(h["evaluations_to_target"]) for h in rows if h["evaluations_to_target"]])
            xs = np.concatenate(([1], reached, [budget]))
            ys = np.concatenate(([0], np.arange(1, len(reached) + 1), [len(reached)])) / len(rows)
            ax.step(xs, ys, where="post", label=opt["label"])
        ax.set_xscale("log")
        ax.set_ylim(-0.02, 1.02)
        targets = ", ".join(f"{t:.3g}" for t in problem["targets"])
        ax.set_title(f"{problem['label']}\ntargets: {targets}", fontsize=10)
        ax.set_xlabel("function evaluations")
        ax.set_ylabel("fraction of (run, target) pairs reached")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
    save(fig, out_dir, "ecdf")


def aggregated_ecdf_figures(stats, out_dir):
    """COCO's headline figure per dimension, from stats.json `aggregated`."""
    aggregated = stats.get("aggregated")
    if not aggregated:
        return
    for d in aggregated["dimensions"]:
        e = d["ecdf"]
        xs = np.asarray(e["x_evaluations_per_dimension"], dtype=float)
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        for label, ys in e["optimizers"].items():
            ax.step(xs, ys, where="post", label=label)
        ax.step(xs, e["virtual_best"], where="post", color="black", linestyle=":",
                linewidth=2, label="virtual best")
        ax.set_xscale("log")
        ax.set_ylim(-0.02, 1.02)
        ax.set_xlabel("function evaluations / dimension")
        ax.set_ylabel("fraction of (run, target) pairs")
        ax.set_title(f"D = {d['dimension']}: {d['functions']} functions, {d['problems']} problems, "
                     f"51 targets 1e2..1e-8", fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
        fig.tight_layout()
        for ext in ("png", "svg"):
            fig.savefig(os.path.join(out_dir, f"ecdf_aggregated_d{d['dimension']}.{ext}"), dpi=110)
        plt.close(fig)


def step_response_figures(stats, directory, out_dir):
    """Unit step responses of each optimiser's best controller, one panel per
    reference, from DIR/step_responses.csv (written by the report for
    problems whose best designs are controllers)."""
    path = os.path.join(directory, "step_responses.csv")
    if not os.path.exists(path):
        return
    curves = {}  # problem -> experiment -> optimizer -> (output, t, y)
    for row in read_csv(path):
        cell = curves.setdefault(row["problem"], {}).setdefault(row["experiment"], {})
        output, t, y = cell.setdefault(row["optimizer"], (row["output"], [], []))
        t.append(float(row["time"]))
        y.append(float(row["value"]))
    for problem in stats["problems"]:
        label = problem["label"]
        if label not in curves:
            continue
        steady = {}  # experiment -> steady-state value of the first design that gives one
        for o in problem["optimizers"]:
            for info in o["best_design"].get("controller", {}).get("step_info", []):
                value = info.get("SteadyStateValue")
                if value is not None:
                    steady.setdefault(info.get("experiment"), value)
        experiments = list(curves[label])
        fig, axes = make_axes(len(experiments), f"{label}: step responses of the best controllers")
        for ax, experiment in zip(axes, experiments):
            output = ""
            for optimizer, (output, t, y) in curves[label][experiment].items():
                ax.plot(t, y, label=optimizer, linewidth=1.2)
            if experiment in steady:
                ax.axhline(steady[experiment], color="grey", linestyle=":", linewidth=1,
                           label="steady state")
            ax.set_title(f"unit step of {experiment}", fontsize=10)
            ax.set_xlabel("time (s)")
            ax.set_ylabel(output)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8)
        save(fig, out_dir, f"step_responses_{label}")


def main():
    if len(sys.argv) != 2:
        sys.stderr.write("usage: report.py RESULTS_DIR\n")
        return 2
    directory = sys.argv[1]
    with open(os.path.join(directory, "stats.json")) as f:
        stats = json.load(f)
    out_dir = os.path.join(directory, "figures")
    os.makedirs(out_dir, exist_ok=True)
    if len(stats["problems"]) <= MANY_PROBLEMS:
        convergence_figure(stats, read_csv(os.path.join(directory, "convergence.csv")), out_dir)
        final_values_figure(stats, read_csv(os.path.join(directory, "runs.csv")), out_dir)
        ecdf_figure(stats, read_csv(os.path.join(directory, "hits.csv")), out_dir)
    aggregated_ecdf_figures(stats, out_dir)
    step_response_figures(stats, directory, out_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
