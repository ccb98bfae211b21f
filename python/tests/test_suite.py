"""Suites from Python (the same files as `optbench run`), Python problems and
optimisers in a suite, loading a results directory into pandas and the
report's statistics."""
import json
import os

import numpy as np
import pandas as pd
import pytest

import optbench

SUITE = {
    "name": "pytest-small",
    "master_seed": 31,
    "runs": 3,
    "budget": {"evaluations": 600},
    "problems": [
        {"label": "sphere-3", "name": "sphere", "options": {"dimension": 3}, "targets": [1e-2]},
        {"label": "rastrigin-3", "name": "rastrigin", "options": {"dimension": 3}},
    ],
    "optimizers": [
        {"label": "de", "name": "de"},
        {"label": "pso", "name": "pso"},
        {"label": "abc", "name": "abc"},
    ],
}


def run_files(directory):
    out = {}
    for root, _, files in os.walk(os.path.join(directory, "runs")):
        for name in files:
            with open(os.path.join(root, name)) as f:
                record = json.load(f)
            for volatile in ("wall_seconds", "build"):
                record.pop(volatile, None)
            record.get("result", {}).pop("wall_seconds", None)
            out[os.path.relpath(os.path.join(root, name), directory)] = record
    return out


@pytest.fixture(scope="module")
def cli_results(tmp_path_factory, cli):
    base = tmp_path_factory.mktemp("suite")
    suite_file = base / "suite.json"
    suite_file.write_text(json.dumps(SUITE))
    cli("run", str(suite_file), "--out", str(base / "cli"), "--quiet", "--threads", "2")
    return base


def test_run_suite_writes_what_the_cli_writes(cli_results):
    from_dict = optbench.run_suite(SUITE, out=cli_results / "py-dict", threads=1)
    assert from_dict["completed"] == 18 and from_dict["failed"] == 0
    from_file = optbench.run_suite(cli_results / "suite.json", out=cli_results / "py-file")
    assert from_file["completed"] == 18
    cli_files = run_files(cli_results / "cli")
    assert len(cli_files) == 18
    assert run_files(cli_results / "py-dict") == cli_files
    assert run_files(cli_results / "py-file") == cli_files


def test_resume_and_mismatched_directory(cli_results):
    again = optbench.run_suite(SUITE, out=cli_results / "cli", resume=True)
    assert again["skipped"] == 18 and again["completed"] == 0
    other = dict(SUITE, master_seed=32)
    with pytest.raises(ValueError, match="different suite"):
        optbench.run_suite(other, out=cli_results / "cli")
    with pytest.raises(ValueError, match="suite.runs"):
        optbench.run_suite(dict(SUITE, runs=0), out=cli_results / "bad")
    only = optbench.run_suite(SUITE, out=cli_results / "only", only=["sphere-3/de"])
    assert only["selected"] == 3 and only["completed"] == 3


def test_load_results_names_a_corrupt_suite_file(tmp_path):
    # The CLI's reader and limits: a ConfigError naming the file, not
    # nlohmann's bare message.
    directory = tmp_path / "corrupt"
    (directory / "runs").mkdir(parents=True)
    (directory / "suite.json").write_text('{"name": "x", "runs": ')
    with pytest.raises(optbench.ConfigError) as error:
        optbench.load_results(directory)
    assert str(directory / "suite.json") in str(error.value)
    assert "not valid JSON" in str(error.value)
    (directory / "suite.json").write_text("[" * 1000 + "]" * 1000)
    with pytest.raises(optbench.ConfigError, match="nested deeper"):
        optbench.load_results(directory)


def test_load_results_matches_the_csv_export(cli_results, cli):
    directory = cli_results / "cli"
    results = optbench.load_results(directory)
    assert results.suite["name"] == "pytest-small" and results.failed == []
    assert len(results.runs) == 18
    cli("export", str(directory))
    runs_csv = pd.read_csv(directory / "runs.csv")
    ours = results.runs.drop(columns=["best_x"])
    # Every column of ours that the export has (it may add per-problem facts).
    common = [c for c in ours.columns if c != "seed"]
    assert set(common) <= set(runs_csv.columns)
    pd.testing.assert_frame_equal(ours[common].reset_index(drop=True), runs_csv[common],
                                  check_dtype=False)
    assert ours["seed"].tolist() == [int(s) for s in runs_csv["seed"].astype(str)]
    for name in ("convergence", "iterations"):
        csv = pd.read_csv(directory / f"{name}.csv")
        frame = getattr(results, name)
        assert set(frame.columns) <= set(csv.columns)
        pd.testing.assert_frame_equal(frame, csv[list(frame.columns)], check_dtype=False)
    table = results.final_values()
    assert table.shape == (6, 3)


def test_compare_gives_the_report_statistics(cli_results, cli):
    directory = cli_results / "cli"
    cli("report", str(directory), "--no-plots")
    with open(directory / "stats.json") as f:
        stats = json.load(f)
    c = optbench.compare(directory)
    assert len(c.summary) == 6 and set(c.summary["optimizer"]) == {"de", "pso", "abc"}
    for p in stats["problems"]:
        for o in p["optimizers"]:
            row = c.summary[(c.summary.problem == p["label"]) & (c.summary.optimizer == o["label"])]
            assert row["median"].item() == o["median"] and row["sd"].item() == o["sd"]
        for q in p["pairwise"]:
            row = c.pairwise[(c.pairwise.problem == p["label"]) & (c.pairwise.a == q["a"]) &
                             (c.pairwise.b == q["b"])]
            assert row["p_holm"].item() == q["p_holm"] and row["a12"].item() == q["a12"]
    assert list(c.friedman["average_rank"]) == stats["friedman"]["average_ranks"]
    assert c.friedman_test["chi_square"] == stats["friedman"]["chi_square"]
    sphere_targets = c.targets[c.targets.problem == "sphere-3"]
    assert set(sphere_targets["target"]) == {1e-2}
    assert optbench.compare(optbench.load_results(directory)).summary.equals(c.summary)


class Hill:
    name = "hill"
    parameters = {"step": 0.1, "offspring": 4, "clip": "box"}

    def run(self, evaluator, rng):
        x = rng.uniform(size=evaluator.dimension) * (evaluator.upper - evaluator.lower) + evaluator.lower
        fx = evaluator.evaluate(x)[0]
        while not evaluator.should_stop():
            step = rng.normal(size=(4, evaluator.dimension)) * 0.1
            ys = np.clip(x + step, evaluator.lower, evaluator.upper)
            v = evaluator.evaluate(ys)
            if v.min() < fx:
                x, fx = ys[int(np.argmin(v))], v.min()
            evaluator.end_iteration()


def test_python_problem_and_optimizer_in_a_suite(tmp_path):
    calls = []

    def sphere(xs):
        calls.append(len(xs))
        return np.sum(xs * xs, axis=1)

    py_sphere = optbench.PythonProblem(sphere, -5 * np.ones(3), 5 * np.ones(3), name="py_sphere",
                                       batch=True)
    suite = {
        "name": "mixed", "master_seed": 3, "runs": 2, "budget": {"evaluations": 300},
        "problems": [{"label": "py-sphere", "name": py_sphere},
                     {"label": "sphere-3", "name": "sphere", "options": {"dimension": 3}}],
        "optimizers": [{"label": "hill", "name": Hill()}, {"label": "de", "name": "de"}],
    }
    summary = optbench.run_suite(suite, out=tmp_path / "mixed")
    assert summary["completed"] == 8 and summary["failed"] == 0
    assert sum(calls) == 2 * 2 * 300
    results = optbench.load_results(tmp_path / "mixed")
    assert set(results.runs["problem_name"]) == {"py_sphere", "sphere"}
    assert set(results.runs["optimizer_name"]) == {"hill", "de"}
    # Each run used its suite seed: re-running one alone gives the same value.
    runs = results.runs.set_index(["problem", "optimizer", "run"])["best_value"]
    de_py = optbench.optimize("de", py_sphere, budget=300,
                              seed=optbench.derive_run_seed(3, "py-sphere", "de", 0))
    assert de_py.best_value == runs[("py-sphere", "de", 0)]
    again = optbench.run_suite(suite, out=tmp_path / "mixed", resume=True)
    assert again["skipped"] == 8
    outcome = optbench.report(tmp_path / "mixed", plots=False)
    assert os.path.exists(outcome["markdown"]) and not outcome["figures"]
    assert len(optbench.compare(tmp_path / "mixed").pairwise) == 2


def test_failed_python_runs_are_recorded_and_the_suite_goes_on(tmp_path):
    class Crashes:
        name = "crashes"

        def run(self, evaluator, rng):
            evaluator.evaluate(evaluator.lower)
            raise RuntimeError("optimiser bug")

    suite = {"name": "fails", "master_seed": 1, "runs": 2, "budget": {"evaluations": 50},
             "problems": [{"label": "s", "name": "sphere", "options": {"dimension": 2}}],
             "optimizers": [{"label": "bad", "name": Crashes()}, {"label": "de", "name": "de"}]}
    summary = optbench.run_suite(suite, out=tmp_path / "fails")
    assert summary["failed"] == 2 and summary["completed"] == 2
    assert "RuntimeError: optimiser bug" in summary["failures"][0]
    results = optbench.load_results(tmp_path / "fails")
    assert len(results.runs) == 2 and len(results.failed) == 2
