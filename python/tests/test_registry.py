"""Registries, building problems and optimisers by name, bad input."""
import numpy as np
import pytest

import optbench


def test_version_and_build_info():
    assert optbench.__version__.count(".") == 2
    info = optbench.build_info()
    assert info["version"] == optbench.__version__
    assert "git_commit" in info


def test_registries_list_parameter_specs():
    optimizers = {o["name"]: o for o in optbench.optimizers()}
    assert {"abc", "ga", "de", "pso"} <= set(optimizers)
    colony = {p["name"]: p for p in optimizers["abc"]["parameters"]}["colony"]
    assert colony["kind"] == "integer" and colony["min"] <= colony["default"] <= colony["max"]
    problems = {p["name"]: p for p in optbench.problems()}
    assert {"sphere", "rastrigin", "helicopter"} <= set(problems)
    assert any(p["name"] == "dimension" for p in problems["sphere"]["parameters"])
    for entry in list(optimizers.values()) + list(problems.values()):
        assert entry["summary"]
        for spec in entry["parameters"]:
            assert spec["kind"] in ("integer", "real", "choice", "text")
            assert "default" in spec and spec["description"]


def test_problem_by_name():
    p = optbench.problem("rastrigin", {"dimension": 4})
    assert p.name == "rastrigin" and p.dimension == 4
    assert p.lower.shape == (4,) and np.all(p.lower < p.upper)
    assert p.known_optimum == 0.0
    assert p.evaluate(np.zeros(4)) == 0.0
    xs = np.array([[0.0, 0, 0, 0], [1.0, 0, 0, 0]])
    np.testing.assert_array_equal(p.evaluate_batch(xs), [p.evaluate(x) for x in xs])
    with pytest.raises(ValueError, match="expected 4 values"):
        p.evaluate(np.zeros(3))


def test_built_in_problems_are_callable():
    p = optbench.problem("rastrigin", {"dimension": 4})
    x = np.array([0.5, -1.0, 2.0, 0.25])
    assert p(x) == p.evaluate(x)
    assert p([0.0, 0.0, 0.0, 0.0]) == 0.0
    xs = np.array([[0.0, 0, 0, 0], [1.0, 0, 0, 0]])
    np.testing.assert_array_equal(p(xs), p.evaluate_batch(xs))
    with pytest.raises(ValueError, match="expected 4 values"):
        p(np.zeros(3))
    h = optbench.problem("helicopter")
    z = np.array([3.0, 3, 3, 0, 0, 0, 0, 0])
    assert h(z) == h.evaluate(z)


def test_optimizer_by_name_records_effective_parameters():
    o = optbench.optimizer("abc", {"preset": "ma2017"})
    assert o.name == "abc"
    assert isinstance(o.parameters, dict) and "colony" in o.parameters


@pytest.mark.parametrize("make, args", [
    ("optimizer", ("abc", {"colony": -5})),
    ("optimizer", ("abc", {"no_such_parameter": 1})),
    ("optimizer", ("no_such_optimizer", None)),
    ("problem", ("sphere", {"dimension": "ten"})),
    ("problem", ("no_such_problem", None)),
])
def test_bad_input_is_value_error_with_the_cli_message(cli, make, args):
    with pytest.raises(ValueError) as error:
        getattr(optbench, make)(*args)
    assert isinstance(error.value, optbench.ConfigError)
    name, options = args
    import json
    if make == "optimizer":
        done = cli("optimize", "--optimizer", name, "--params", json.dumps(options or {}),
                   "--budget", "10", check=False)
    else:
        done = cli("optimize", "--problem", name, "--problem-options", json.dumps(options or {}),
                   "--budget", "10", check=False)
    assert done.returncode == 2
    assert done.stderr.strip() == f"optbench: error: {error.value}"


def test_bad_run_arguments():
    with pytest.raises(ValueError, match="budget"):
        optbench.optimize("de", "sphere", budget=0)
    with pytest.raises(ValueError, match="seed"):
        optbench.optimize("de", "sphere", budget=10, seed=-1)
    with pytest.raises(ValueError, match="seed"):
        optbench.optimize("de", "sphere", budget=10, seed=1.5)
    with pytest.raises(ValueError, match="threads"):
        optbench.optimize("de", "sphere", budget=10, threads=-1)
    with pytest.raises(ValueError, match="params"):
        optbench.optimize(optbench.optimizer("de"), "sphere", budget=10, params={"a": 1})
    with pytest.raises(ValueError, match="not a JSON value"):
        optbench.optimize("de", "sphere", budget=10, params={"scale": float("nan")})
    with pytest.raises(ValueError, match="PythonProblem"):
        optbench.optimize("de", lambda x: 0.0, budget=10)
    with pytest.raises(ValueError, match="run\\(evaluator, rng\\)"):
        optbench.optimize(42, "sphere", budget=10)
