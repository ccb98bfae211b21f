"""optbench.optimize: the result object, bit-identity with `optbench optimize`,
thread-count independence, targets, iteration limits and callbacks."""
import json

import numpy as np
import pandas as pd
import pytest

import optbench


def cli_optimize(cli, optimizer, problem, options, budget, seed, params=None, target=None,
                 iterations=None):
    args = ["optimize", "--optimizer", optimizer, "--problem", problem,
            "--problem-options", json.dumps(options), "--params", json.dumps(params or {}),
            "--budget", str(budget), "--seed", str(seed)]
    if target is not None:
        args += ["--target", repr(target)]
    if iterations is not None:
        args += ["--iterations", str(iterations)]
    return cli.json(*args)


CASES = [
    ("abc", "rastrigin", {"dimension": 5}, 3000, 7, None),
    ("ga", "rosenbrock", {"dimension": 4}, 2500, 11, None),
    ("de", "ackley", {"dimension": 6}, 3000, 3, None),
    ("pso", "griewank", {"dimension": 3}, 2000, 12345678901234567890, None),
    ("abc", "helicopter", {}, 400, 5, {"preset": "ma2017"}),
]


@pytest.mark.parametrize("optimizer, problem, options, budget, seed, params", CASES)
def test_bit_identical_to_cli(cli, optimizer, problem, options, budget, seed, params):
    expected = cli_optimize(cli, optimizer, problem, options, budget, seed, params)
    r = optbench.optimize(optimizer, problem, budget=budget, seed=seed, params=params,
                          problem_options=options)
    assert r.best_value == expected["best_value"]  # exact: 17-digit round trip
    assert r.best_x.tolist() == expected["best_x"]
    assert r.evaluations == expected["evaluations"]
    assert r.iterations == expected["iterations"]
    assert r.stop_reason == expected["stop_reason"]
    assert r.failures == expected["failed_evaluations"]
    assert r.parameters == expected["parameters"]
    assert r.seed == seed and r.problem == problem and r.optimizer == optimizer
    # f_opt and precision where the optimum is known (classic functions: 0), absent/None otherwise.
    assert r.f_opt == expected.get("f_opt") and r.precision == expected.get("precision")
    if problem == "helicopter":
        assert r.f_opt is None and "f_opt" not in expected
    else:
        assert r.f_opt == 0.0 and r.precision == r.best_value


def test_target_and_iteration_limits_match_cli(cli):
    expected = cli_optimize(cli, "de", "sphere", {"dimension": 4}, 20000, 2, target=1e-3)
    r = optbench.optimize("de", "sphere", budget=20000, seed=2, target=1e-3,
                          problem_options={"dimension": 4})
    assert r.stop_reason == "target" == expected["stop_reason"]
    assert r.best_value <= 1e-3 and r.best_value == expected["best_value"]
    assert r.evaluations == expected["evaluations"] < 20000
    expected = cli_optimize(cli, "pso", "sphere", {"dimension": 4}, 20000, 2, iterations=7)
    r = optbench.optimize("pso", "sphere", budget=20000, seed=2, iterations=7,
                          problem_options={"dimension": 4})
    assert r.stop_reason == "iterations" == expected["stop_reason"]
    assert r.iterations == 7 and r.best_value == expected["best_value"]


def test_same_result_whatever_the_thread_count():
    runs = [optbench.optimize("abc", "helicopter", budget=300, seed=9, threads=t) for t in (1, 2, 0)]
    for r in runs[1:]:
        assert r.best_value == runs[0].best_value
        np.testing.assert_array_equal(r.best_x, runs[0].best_x)
        np.testing.assert_array_equal(r.trace_best, runs[0].trace_best)


def test_result_object_and_frames():
    r = optbench.optimize(optbench.optimizer("de"), optbench.problem("sphere", {"dimension": 3}),
                          budget=1000, seed=4)
    assert isinstance(r.best_x, np.ndarray) and r.best_x.shape == (3,)
    assert r.evaluations == 1000 and r.stop_reason == "budget" and r.failures == 0
    assert r.failure_counts == {"exceptions": 0, "not_a_number": 0, "infinite": 0, "time_limit": 0}
    conv = r.convergence
    assert isinstance(conv, pd.DataFrame) and list(conv.columns) == ["evaluation", "best"]
    assert conv["evaluation"].is_monotonic_increasing and conv["best"].is_monotonic_decreasing
    assert conv["evaluation"].iloc[-1] == 1000 and conv["best"].iloc[-1] == r.best_value
    it = r.per_iteration
    assert list(it.columns) == ["iteration", "evaluations", "best"]
    assert len(it) == r.iterations and it["best"].iloc[-1] == r.best_value
    assert r.wall_seconds > 0 and "de on sphere" in repr(r)


def test_callback_sees_every_iteration_and_can_stop():
    seen = []

    def callback(iteration, evaluations, best):
        seen.append((iteration, evaluations, best))
        return iteration == 5

    r = optbench.optimize("ga", "sphere", budget=100000, seed=1, callback=callback)
    assert [s[0] for s in seen] == [1, 2, 3, 4, 5]
    # The evaluator honours a stop request at its next evaluation, so the
    # run may end a few evaluations into iteration 6.
    assert r.stop_reason == "observer" and r.iterations == 5
    assert seen[-1][1] <= r.evaluations < seen[-1][1] + 100 and r.best_value <= seen[-1][2]


def test_callback_exception_propagates():
    def callback(iteration, evaluations, best):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        optbench.optimize("de", "sphere", budget=10000, callback=callback)


def test_optimize_starts_from_x0():
    # The optimum of sphere given as the starting point: the first evaluated
    # point, so the best value is 0 exactly; several points as rows.
    r = optbench.optimize("de", "sphere", budget=200, seed=3, problem_options={"dimension": 3},
                          x0=np.zeros(3))
    assert r.best_value == 0.0
    without = optbench.optimize("de", "sphere", budget=200, seed=3,
                                problem_options={"dimension": 3})
    assert without.best_value > 0.0
    points = np.array([[1.0, 1.0, 1.0], [0.0, 0.0, 0.0]])
    r2 = optbench.optimize("pso", "sphere", budget=200, seed=3, problem_options={"dimension": 3},
                           x0=points)
    assert r2.best_value == 0.0
    with pytest.raises(ValueError, match=r"x0\[0\]\[2\] = 500"):
        optbench.optimize("de", "sphere", budget=50, problem_options={"dimension": 3},
                          x0=[0.0, 0.0, 500.0])
    with pytest.raises(ValueError, match="x0: expected a point of 3 values"):
        optbench.optimize("de", "sphere", budget=50, problem_options={"dimension": 3},
                          x0=np.zeros(4))


def test_python_optimizers_read_x0_from_the_evaluator():
    seen = []

    class FromStart:
        name = "from-start"
        parameters = {}

        def run(self, evaluator, rng):
            seen.append(evaluator.initial_points.copy())
            evaluator.evaluate(evaluator.initial_points)

    optbench.optimize(FromStart(), "sphere", budget=5, problem_options={"dimension": 2},
                      x0=[[0.5, 0.5]])
    np.testing.assert_array_equal(seen[0], [[0.5, 0.5]])
    optbench.optimize(FromStart(), "sphere", budget=5, problem_options={"dimension": 2})
    assert seen[1].shape == (0, 2)
