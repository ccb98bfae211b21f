"""pandas views of optbench results: a results directory (the run files that
``optbench run`` / ``optbench.run_suite`` write) and the report's statistics
(harness/report.cpp's stats.json, computed by the C++ library). pandas is
imported on first use, so the rest of optbench works without it."""
import os as _os

from . import _optbench


def _pandas():
    import pandas
    return pandas


def result_frames(result):
    """(convergence, per_iteration) DataFrames of one optbench.Result."""
    pd = _pandas()
    convergence = pd.DataFrame({"evaluation": result.trace_evaluations,
                                "best": result.trace_best})
    # Every iteration up to 1000, log-spaced ones and the last after that.
    per_iteration = pd.DataFrame({"iteration": result.iteration_numbers,
                                  "evaluations": result.iteration_evaluations,
                                  "best": result.iteration_best})
    return convergence, per_iteration


class Results:
    """A results directory as DataFrames, with the columns of ``optbench export``:

    runs: run_id, problem, problem_name, optimizer, optimizer_name, run, seed,
      best_value, f_opt, precision (best_value - f_opt; None where the optimum
      is unknown), evaluations, iterations, stop_reason, failed_evaluations,
      wall_seconds, best_x (a numpy array per run)
    convergence: run_id, problem, optimizer, run, evaluation, best
    iterations: run_id, problem, optimizer, run, iteration, evaluations, best
    suite: the suite as stored (dict); skipped: incomplete files;
    failed: runs that threw ({run_id, error}); they are not in the frames.
    """

    def __init__(self, directory):
        pd = _pandas()
        raw = _optbench._read_results(_os.fspath(directory))
        self.directory = _os.fspath(directory)
        self.suite = raw["suite"]
        columns = ["run_id", "problem", "problem_name", "optimizer", "optimizer_name", "run",
                   "seed", "best_value", "f_opt", "precision", "evaluations", "iterations",
                   "stop_reason",
                   "failed_evaluations", "wall_seconds", "best_x"]
        self.runs = pd.DataFrame(raw["runs"], columns=columns)
        self.runs["seed"] = self.runs["seed"].astype("uint64")
        self.convergence = pd.DataFrame(raw["convergence"])
        self.iterations = pd.DataFrame(raw["iterations"])
        self.skipped = list(raw["skipped"])
        self.failed = list(raw["failed"])

    def final_values(self):
        """best_value per run as a table: one row per (problem, run), one column per optimiser."""
        return self.runs.pivot_table(index=["problem", "run"], columns="optimizer",
                                     values="best_value")

    def __repr__(self):
        return (f"<optbench.Results '{self.suite.get('name')}' in {self.directory}: "
                f"{len(self.runs)} runs, {len(self.failed)} failed>")


def load_results(directory):
    """Reads a results directory (DIR/suite.json and DIR/runs/**.json) into :class:`Results`."""
    return Results(directory)


class Comparison:
    """The report's statistics (``optbench report``'s stats.json) as DataFrames:

    summary: per (problem, optimizer): runs, median, q1, q3, mean, sd, min, max,
      mean_evaluations, failed_evaluations, mean_wall_seconds
    targets: per (problem, optimizer, target): successes, runs, success_rate,
      ert (expected running time, COCO; NaN when no run succeeded)
    pairwise: per problem and pair: Mann-Whitney u, z, p, exact, Holm p_holm,
      Vargha-Delaney a12, magnitude, verdict
    friedman: per optimiser: average_rank, z, p, p_holm, significant (post-hoc
      against the best); friedman_test: chi_square, p-values, ... (None when
      fewer than 2 problems or optimisers); stats: the whole dict.
    """

    def __init__(self, stats):
        pd = _pandas()
        self.stats = stats
        summary, targets, pairwise = [], [], []
        for p in stats["problems"]:
            for o in p["optimizers"]:
                row = {"problem": p["label"], "optimizer": o["label"]}
                row.update({k: v for k, v in o.items()
                            if k not in ("label", "targets", "effective_parameters")})
                summary.append(row)
                for t in o.get("targets", []):
                    targets.append({"problem": p["label"], "optimizer": o["label"],
                                    "target": t["target"], "successes": t["successes"],
                                    "runs": t["runs"], "success_rate": t["success_rate"],
                                    "ert": float("nan") if t["ert"] is None else t["ert"]})
            for q in p.get("pairwise", []):
                row = {"problem": p["label"]}
                row.update(q)
                pairwise.append(row)
        self.summary = pd.DataFrame(summary)
        self.targets = pd.DataFrame(targets, columns=["problem", "optimizer", "target",
                                                      "successes", "runs", "success_rate", "ert"])
        self.pairwise = pd.DataFrame(pairwise)
        f = stats.get("friedman")
        if f:
            rows = []
            posthoc = {q["optimizer"]: q for q in f["posthoc_vs_best"]}
            for name, rank in zip(f["optimizers"], f["average_ranks"]):
                q = posthoc.get(name, {})
                rows.append({"optimizer": name, "average_rank": rank, "z": q.get("z", 0.0),
                             "p": q.get("p", 1.0), "p_holm": q.get("p_holm", 1.0),
                             "significant": q.get("significant", False)})
            self.friedman = pd.DataFrame(rows)
            self.friedman_test = {k: v for k, v in f.items() if k != "posthoc_vs_best"}
        else:
            self.friedman = pd.DataFrame(columns=["optimizer", "average_rank", "z", "p",
                                                  "p_holm", "significant"])
            self.friedman_test = None

    def __repr__(self):
        return (f"<optbench.Comparison '{self.stats['suite']['name']}': "
                f"{len(self.summary)} problem x optimiser cells>")


def compare(directory):
    """The report's statistics of a results directory (harness/stats.hpp: quartiles,
    ERT, Mann-Whitney with Holm, Vargha-Delaney A12, Friedman / Iman-Davenport)."""
    if isinstance(directory, Results):
        directory = directory.directory
    return Comparison(_optbench._report_stats(_os.fspath(directory)))
