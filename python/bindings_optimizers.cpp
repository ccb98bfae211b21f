// optbench.Optimizer (any optimiser), optimisers written in Python, the
// Evaluator and Rng handles lent to them, and the optimiser registry.
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "../core/errors.hpp"
#include "../core/optimizer.hpp"
#include "../optimizers/registry.hpp"
#include "bindings.hpp"
#include "python_optimizer.hpp"

namespace optbench::python {

namespace {

// Fills an array of `size` (None: a Python float) by calling draw() in C order.
template <class Draw>
py::object draw_array(const py::object& size, Draw&& draw) {
  if (size.is_none()) return py::float_(draw());
  std::vector<py::ssize_t> shape;
  if (py::isinstance<py::int_>(size)) {
    shape.push_back(size.cast<py::ssize_t>());
  } else {
    for (const auto item : size) shape.push_back(item.cast<py::ssize_t>());
  }
  for (const auto s : shape)
    if (s < 0) throw ConfigError("size: negative dimension " + std::to_string(s));
  py::array_t<double> out(shape);
  double* p = out.mutable_data();
  for (py::ssize_t i = 0; i < out.size(); ++i) p[i] = draw();
  return out;
}

}  // namespace

std::shared_ptr<Optimizer> resolve_optimizer(const py::object& optimizer,
                                             const py::object& params) {
  if (py::isinstance<py::str>(optimizer))
    return std::shared_ptr<Optimizer>(
        optimizer_registry().make(optimizer.cast<std::string>(), to_json(params, "params")));
  if (!params.is_none()) throw ConfigError("params: only with an optimiser given by name");
  if (py::isinstance<Optimizer>(optimizer)) return optimizer.cast<std::shared_ptr<Optimizer>>();
  return std::make_shared<PythonOptimizer>(optimizer);
}

std::uint64_t seed_from(const py::object& seed) {
  if (!py::isinstance<py::int_>(seed) || py::isinstance<py::bool_>(seed))
    throw ConfigError("seed: expected an integer, got " + py::repr(seed).cast<std::string>());
  const py::int_ s = seed;
  if (s < py::int_(0) || s > py::int_(std::numeric_limits<std::uint64_t>::max()))
    throw ConfigError("seed = " + py::repr(seed).cast<std::string>() +
                      " is out of range [0, 2^64)");
  return s.cast<std::uint64_t>();
}

void bind_optimizers(py::module_& m) {
  m.def(
      "optimizers", [] { return registry_list(optimizer_registry()); },
      "Every built-in optimiser: name, summary, parameter specs.");

  py::class_<Optimizer, std::shared_ptr<Optimizer>>(m, "Optimizer", "An optimiser.")
      .def_property_readonly("name", &Optimizer::name)
      .def_property_readonly("parameters",
                             [](const Optimizer& o) { return from_json(o.parameters()); })
      .def("__repr__", [](const Optimizer& o) {
        return "<optbench.Optimizer '" + o.name() + "' " + o.parameters().dump() + ">";
      });
  m.def(
      "optimizer",
      [](const std::string& name, const py::object& params) {
        return std::shared_ptr<Optimizer>(
            optimizer_registry().make(name, to_json(params, "params")));
      },
      py::arg("name"), py::arg("params") = py::none(),
      "A built-in optimiser by name with its parameters (validated like the command line).");
  m.def(
      "python_optimizer",
      [](py::object object) {
        return std::shared_ptr<Optimizer>(std::make_shared<PythonOptimizer>(std::move(object)));
      },
      py::arg("object"), "Wraps an object with run(evaluator, rng) as an optbench.Optimizer.");

  py::class_<EvaluatorHandle, std::shared_ptr<EvaluatorHandle>>(
      m, "Evaluator",
      "The run's evaluator, lent to a Python optimiser's run(evaluator, rng): the only way to "
      "get function values; counts the budget, penalises failures, tracks the best.")
      .def(
          "evaluate",
          [](EvaluatorHandle& h, const py::object& xs) {
            Evaluator& e = h.get();
            const Population pop = population_from(xs, e.bounds().dimension());
            Eigen::VectorXd values;
            {
              py::gil_scoped_release release;
              e.evaluate(pop, values);
            }
            if (h.python_problem) h.python_problem->pending().raise_if_pending();
            return to_numpy(values);
          },
          py::arg("xs"),
          "Values of the rows of an (n, D) array (or of one (D,) vector), in one batch. Past the "
          "budget the remaining rows get +inf and should_stop() becomes true.")
      .def(
          "end_iteration", [](EvaluatorHandle& h) { h.get().end_iteration(); },
          "Call once per generation/cycle.")
      .def("should_stop", [](EvaluatorHandle& h) { return h.get().should_stop(); })
      .def_property_readonly("remaining", [](EvaluatorHandle& h) { return h.get().remaining(); })
      .def_property_readonly("evaluations",
                             [](EvaluatorHandle& h) { return h.get().evaluations(); })
      .def_property_readonly("iterations", [](EvaluatorHandle& h) { return h.get().iterations(); })
      .def_property_readonly("best_value", [](EvaluatorHandle& h) { return h.get().best_value(); })
      .def_property_readonly("best_x",
                             [](EvaluatorHandle& h) { return to_numpy(h.get().best_x()); })
      .def_property_readonly("dimension",
                             [](EvaluatorHandle& h) { return h.get().bounds().dimension(); })
      .def_property_readonly("lower",
                             [](EvaluatorHandle& h) { return to_numpy(h.get().bounds().lower); })
      .def_property_readonly("upper",
                             [](EvaluatorHandle& h) { return to_numpy(h.get().bounds().upper); })
      .def_property_readonly(
          "initial_points",
          [](EvaluatorHandle& h) {
            // The run's starting points (optimize's x0), one per row; (0, D) if none.
            const Population& x0 = h.get().initial_points();
            const Eigen::Index d = h.get().bounds().dimension(), k = x0.cols();
            py::array_t<double> out({static_cast<py::ssize_t>(k), static_cast<py::ssize_t>(d)});
            auto view = out.mutable_unchecked<2>();
            for (Eigen::Index j = 0; j < k; ++j)
              for (Eigen::Index i = 0; i < d; ++i) view(j, i) = x0(i, j);
            return out;
          },
          "Starting points of the run (optimize's x0), one per row: (0, D) when none.");

  py::class_<RngHandle, std::shared_ptr<RngHandle>>(
      m, "Rng",
      "xoshiro256** stream (core/rng.hpp). In run(evaluator, rng) it is the run's stream, "
      "seeded from the run's seed; optbench.Rng(seed) makes a standalone one. Arrays are "
      "filled in C order, one draw per entry.")
      .def(py::init([](const py::object& seed) {
             auto h = std::make_shared<RngHandle>();
             h->own.emplace(seed_from(seed));
             return h;
           }),
           py::arg("seed"))
      .def(
          "uniform",
          [](RngHandle& h, double low, double high, const py::object& size) {
            Rng& r = h.get();
            return draw_array(size, [&] { return r.uniform(low, high); });
          },
          py::arg("low") = 0.0, py::arg("high") = 1.0, py::arg("size") = py::none(),
          "Uniform on [low, high).")
      .def(
          "normal",
          [](RngHandle& h, double mean, double sd, const py::object& size) {
            Rng& r = h.get();
            return draw_array(size, [&] { return mean + sd * r.normal(); });
          },
          py::arg("mean") = 0.0, py::arg("sd") = 1.0, py::arg("size") = py::none(),
          "Normal (Box-Muller).")
      .def(
          "below",
          [](RngHandle& h, std::uint64_t n) {
            if (n == 0) throw ConfigError("n: must be positive");
            return h.get().below(n);
          },
          py::arg("n"), "Uniform integer in [0, n).")
      .def(
          "next_u64", [](RngHandle& h) { return h.get().next_u64(); },
          "The next 64-bit output (e.g. to seed numpy.random.default_rng).");
}

}  // namespace optbench::python
