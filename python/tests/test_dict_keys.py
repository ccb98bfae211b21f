"""The dicts that copy C++ structs (python/dict_fields.hpp descriptions):
every key, in order, and values of the Python type a user gets."""
import numpy as np

import optbench
from optbench import control, helicopter

Z_GOOD = [3.87, 3.9, -1.74, -1.85, 1.37, 1.9, 3.71, -0.58]
CARE = ["P", "relative_residual", "closed_loop_max_real", "sign_iterations", "refinement_steps"]


def test_run_and_suite_dicts(tmp_path):
    r = optbench.optimize("de", "sphere", budget=200, seed=3, problem_options={"dimension": 2})
    assert list(r.failure_counts) == ["exceptions", "not_a_number", "infinite", "time_limit"]
    assert all(type(v) is int for v in r.failure_counts.values())
    suite = {"name": "keys", "budget": {"evaluations": 100}, "runs": 1, "master_seed": 1,
             "problems": [{"label": "s", "name": "sphere", "options": {"dimension": 2}}],
             "optimizers": [{"label": "d", "name": "de"}]}
    s = optbench.run_suite(suite, str(tmp_path / "out"))
    assert list(s) == ["out", "selected", "skipped", "completed", "failed", "abandoned", "failures",
                       "interrupted"]
    assert s["out"] == str(tmp_path / "out") and s["completed"] == 1 and s["interrupted"] is False
    rep = optbench.report(tmp_path / "out", plots=False)
    assert list(rep) == ["markdown", "figures", "figure_error"]
    assert rep["markdown"] == str(tmp_path / "out" / "report.md") and rep["figures"] is False


def test_ask_tell_result_dict():
    run = optbench.AskTell("de", [-1.0, -1.0], [1.0, 1.0], budget=50, seed=2)
    while not run.done():
        xs = run.ask()
        run.tell(np.sum(xs * xs, axis=1))
    res = run.result()
    assert list(res) == ["best_x", "best_value", "evaluations", "iterations", "stop_reason", "failures",
                         "first_failure"]
    assert isinstance(res["best_x"], np.ndarray) and res["best_x"].shape == (2,)
    assert res["stop_reason"] == "budget" and res["evaluations"] == 50


def test_control_and_helicopter_dicts():
    a, b = np.array([[0.0, 1.0], [-2.0, -3.0]]), np.array([[0.0], [1.0]])
    assert list(control.solve_care(a, b, np.eye(2), np.eye(1))) == CARE
    assert list(control.lqr(a, b, np.eye(2), np.eye(1))) == CARE + ["K"]
    d = helicopter.design(z=Z_GOOD)
    f = helicopter.fitness_by_simulation(d)
    assert list(f) == ["f", "itae", "effort", "stable", "outcome", "max_real_eig"] and f["outcome"] == "ok"
    s = helicopter.step_response(d, 1, duration=1.0, dt=0.1)
    assert list(s) == ["time", "states", "position", "inputs", "axis"]
    np.testing.assert_array_equal(s["position"], s["states"][11:14])  # heli::position_offset
    assert list(helicopter.inner_plant(d)) == ["A", "B", "C", "D"]
    lqg = helicopter.lqg(d, rho=1e4)
    assert list(lqg) == CARE + ["L", "controller", "k_lqg"] and list(lqg["k_lqg"]) == ["A", "B", "C", "D"]
    rec = helicopter.loop_recovery(d, 1e4, control.logspace(-1, 1, 5))
    assert list(rec) == ["omega", "loop", "target", "gap"] and rec["gap"].shape == (5,)


def test_registry_dicts():
    for listing in (optbench._optbench.problems(), optbench._optbench.optimizers()):
        assert listing and all(list(e) == ["name", "summary", "parameters"] for e in listing)
