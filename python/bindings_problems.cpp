// optbench.Problem (any problem, called from Python), optbench.PythonProblem
// (an objective written in Python) and the problem registry.
#include <memory>
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "../core/problem.hpp"
#include "../problems/registry.hpp"
#include "bindings.hpp"
#include "python_problem.hpp"

namespace optbench::python {

namespace {

// f at one point (D values) and f of each row of an (n, D) array, computed
// without the GIL; a pending error of a Python problem is raised afterwards.
double value_at(const Problem& p, const py::object& x) {
  const Vector v = vector_from(x, "x", p.dimension());
  double value = 0.0;
  raise_pending_after(p, [&] {
    py::gil_scoped_release release;
    value = p.evaluate(v);
  });
  return value;
}

py::array_t<double> values_of_rows(const Problem& p, const py::object& xs) {
  const Population pop = population_from(xs, p.dimension());
  Eigen::VectorXd values(pop.cols());
  raise_pending_after(p, [&] {
    py::gil_scoped_release release;
    p.evaluate_batch(pop, 0, pop.cols(), values);
  });
  return to_numpy(values);
}

}  // namespace

void bind_problems(py::module_& m) {
  m.def(
      "problems", [] { return registry_list(problem_registry()); },
      "Every built-in problem: name, summary, option specs.");

  py::class_<Problem, std::shared_ptr<Problem>>(m, "Problem",
                                                "A problem (minimisation over a box).")
      .def_property_readonly("name", &Problem::name)
      .def_property_readonly("dimension", &Problem::dimension)
      .def_property_readonly("lower", [](const Problem& p) { return to_numpy(p.bounds().lower); })
      .def_property_readonly("upper", [](const Problem& p) { return to_numpy(p.bounds().upper); })
      .def_property_readonly("failure_value", &Problem::failure_value)
      .def_property_readonly("known_optimum", &Problem::known_optimum)
      .def(
          "evaluate", [](const Problem& p, const py::object& x) { return value_at(p, x); },
          py::arg("x"), "f(x), as the problem computes it (no penalty, no counting).")
      .def(
          "evaluate_batch",
          [](const Problem& p, const py::object& xs) { return values_of_rows(p, xs); },
          py::arg("xs"), "f of each row of an (n, D) array.")
      .def(
          "__call__",
          [](const Problem& p, const py::object& x) -> py::object {
            // An (n, D) array is a batch; anything else one point.
            const py::array a = py::array::ensure(x);
            if (a && a.ndim() == 2) return values_of_rows(p, x);
            return py::float_(value_at(p, x));
          },
          py::arg("x"),
          "problem(x) = f(x) for a point (length D), an array of f for an (n, D) batch.")
      .def("__repr__", [](const Problem& p) {
        return "<optbench.Problem '" + p.name() + "' D=" + std::to_string(p.dimension()) + ">";
      });

  py::class_<PythonProblem, Problem, std::shared_ptr<PythonProblem>>(
      m, "PythonProblem",
      "A problem whose objective is a Python callable: f(x) -> float on a 1-D array, or with "
      "batch=True f(X) -> n values on an (n, D) array (one candidate per row). Exceptions "
      "(subclasses of Exception) and NaN/inf are penalised with failure_value and counted.")
      .def(py::init([](py::object f, const py::object& lower, const py::object& upper,
                       std::string name, bool batch, double failure_value,
                       std::optional<double> optimum) {
             Vector lo = vector_from(lower, "lower");
             Vector hi = vector_from(upper, "upper");
             return std::make_shared<PythonProblem>(std::move(f), std::move(lo), std::move(hi),
                                                    std::move(name), batch, failure_value, optimum);
           }),
           py::arg("function"), py::arg("lower"), py::arg("upper"), py::arg("name") = "python",
           py::arg("batch") = false, py::arg("failure_value") = 1e300,
           py::arg("known_optimum") = py::none())
      .def_property_readonly("batch", &PythonProblem::batch)
      .def_property_readonly("function", &PythonProblem::function);

  m.def(
      "problem",
      [](const std::string& name, const py::object& options) {
        return std::shared_ptr<Problem>(problem_registry().make(name, to_json(options, "options")));
      },
      py::arg("name"), py::arg("options") = py::none(),
      "A built-in problem by name with its options (validated like the command line).");
}

}  // namespace optbench::python
