// optbench.AskTell: any optimiser (built-in or from a plugin) driven by a
// loop that Python owns, over core/ask_tell.hpp. The optimiser runs
// unchanged on a worker thread; each batch it evaluates is handed to Python
// by ask() and its values come back with tell(). Budget, penalties of
// non-finite values, best-so-far and stopping are optbench's own, so for the
// same optimiser, parameters, bounds, budget and seed, telling the values a
// problem gives reproduces optbench.optimize on that problem bit for bit.
//
// The GIL is released while ask(), tell(), done() and result() wait for the
// worker, and while the object is destroyed (which stops an unfinished run).
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "../core/ask_tell.hpp"
#include "../core/errors.hpp"
#include "../core/optimizer.hpp"
#include "../core/problem.hpp"
#include "../core/termination.hpp"
#include "../optimizers/registry.hpp"
#include "bindings.hpp"

namespace optbench::python {

namespace {

const auto run_result_fields =
    dict_fields(DictField{"best_x", [](const RunResult& r) { return to_numpy(r.best_x); }},
                DictField{"best_value", &RunResult::best_value},
                DictField{"evaluations", &RunResult::evaluations},
                DictField{"iterations", &RunResult::iterations},
                DictField{"stop_reason",
                          [](const RunResult& r) { return std::string(to_string(r.stop_reason)); }},
                DictField{"failures", &RunResult::failed_evaluations},
                DictField{"first_failure", &RunResult::first_failure});

// Owns the optimiser for as long as the run (declared first: destroyed last).
class PyAskTell {
 public:
  PyAskTell(std::shared_ptr<const Optimizer> optimizer, Bounds bounds, Termination termination,
            std::uint64_t seed, std::string name)
      : optimizer_(std::move(optimizer)), dimension_(bounds.lower.size()) {
    run_ = std::make_unique<AskTell>(*optimizer_, std::move(bounds), termination, seed,
                                     std::move(name));
  }
  ~PyAskTell() {
    // Stopping joins the worker: never while holding the GIL.
    if (PyGILState_Check()) {
      py::gil_scoped_release release;
      run_.reset();
    } else {
      run_.reset();
    }
  }
  PyAskTell(const PyAskTell&) = delete;
  PyAskTell& operator=(const PyAskTell&) = delete;

  // The pending candidates as an (n, D) array, one candidate per row (an
  // Eigen D x n column-major block has exactly that memory layout).
  py::array_t<double> ask() {
    const Population* batch = nullptr;
    {
      py::gil_scoped_release release;
      batch = &run_->ask();
    }
    py::array_t<double> out(
        {static_cast<py::ssize_t>(batch->cols()), static_cast<py::ssize_t>(dimension_)});
    if (batch->size() > 0)
      std::memcpy(out.mutable_data(), batch->data(),
                  sizeof(double) * static_cast<std::size_t>(batch->size()));
    pending_ = batch->cols();
    return out;
  }

  void tell(const py::object& values) {
    const Vector v = vector_from(values, "values", pending_);
    pending_ = -1;
    py::gil_scoped_release release;
    run_->tell(v);
  }

  bool done() {
    py::gil_scoped_release release;
    return run_->done();
  }

  py::dict result() {
    RunResult r;
    {
      py::gil_scoped_release release;
      r = run_->result();
    }
    return to_dict(r, run_result_fields);
  }

  [[nodiscard]] Eigen::Index dimension() const { return dimension_; }
  [[nodiscard]] const Optimizer& optimizer() const { return *optimizer_; }

 private:
  std::shared_ptr<const Optimizer> optimizer_;
  Eigen::Index dimension_;
  Eigen::Index pending_ = -1;  // columns of the last ask (-1: any count, for the error message)
  std::unique_ptr<AskTell> run_;
};

std::shared_ptr<const Optimizer> optimizer_from(const py::object& optimizer,
                                                const py::object& params) {
  if (py::isinstance<py::str>(optimizer))
    return optimizer_registry().make(optimizer.cast<std::string>(), to_json(params, "params"));
  if (!params.is_none()) throw ConfigError("params: only with an optimiser given by name");
  try {
    return optimizer.cast<std::shared_ptr<Optimizer>>();
  } catch (const py::cast_error&) {
    throw ConfigError("optimizer: expected a name or an optbench.Optimizer");
  }
}

}  // namespace

void bind_ask_tell(py::module_& m) {
  py::class_<PyAskTell, std::shared_ptr<PyAskTell>>(
      m, "AskTell",
      "An optimiser driven by your own loop: ask() gives the next candidates (an (n, D) array, "
      "one per row), tell(values) returns their n values, until done(); result() is the run's "
      "outcome. Same seed and told values give bit-identical candidates and result; telling a "
      "problem's values reproduces optbench.optimize on that problem.")
      .def(py::init([](const py::object& optimizer, const py::object& lower,
                       const py::object& upper, std::int64_t budget, std::uint64_t seed,
                       const py::object& params, std::optional<double> target,
                       std::optional<std::int64_t> iterations, std::string name) {
             Bounds bounds{vector_from(lower, "lower"), vector_from(upper, "upper")};
             if (bounds.lower.size() != bounds.upper.size())
               throw ConfigError("lower and upper differ in size (" +
                                 std::to_string(bounds.lower.size()) + " and " +
                                 std::to_string(bounds.upper.size()) + ")");
             for (Eigen::Index i = 0; i < bounds.lower.size(); ++i)
               if (!(bounds.lower(i) <= bounds.upper(i)))
                 throw ConfigError("bounds: lower[" + std::to_string(i) +
                                   "] = " + std::to_string(bounds.lower(i)) + " is above upper[" +
                                   std::to_string(i) + "] = " + std::to_string(bounds.upper(i)));
             Termination termination;
             termination.max_evaluations = budget;
             if (iterations) {
               if (*iterations <= 0)
                 throw ConfigError("iterations = " + std::to_string(*iterations) +
                                   " must be positive");
               termination.max_iterations = iterations;
             }
             if (target) {
               if (!std::isfinite(*target)) throw ConfigError("target: must be finite");
               termination.target = target;
             }
             return std::make_shared<PyAskTell>(optimizer_from(optimizer, params),
                                                std::move(bounds), termination, seed,
                                                std::move(name));
           }),
           py::arg("optimizer"), py::arg("lower"), py::arg("upper"), py::arg("budget"),
           py::arg("seed") = 1, py::arg("params") = py::none(), py::arg("target") = py::none(),
           py::arg("iterations") = py::none(), py::arg("name") = "ask-tell")
      .def("ask", &PyAskTell::ask,
           "The next candidates, an (n, D) array (0 rows once done). Asking again before "
           "tell() gives the same batch.")
      .def("tell", &PyAskTell::tell, py::arg("values"),
           "The n values of the last ask(), in row order; NaN/inf are failed evaluations "
           "(penalised and counted as optbench does).")
      .def("done", &PyAskTell::done,
           "True once the optimiser has stopped (budget, target, iterations).")
      .def("result", &PyAskTell::result,
           "The run's outcome (waits until done): best_x, best_value, evaluations, iterations, "
           "stop_reason, failures, first_failure.")
      .def_property_readonly("dimension", &PyAskTell::dimension)
      .def_property_readonly("optimizer", [](const PyAskTell& a) { return a.optimizer().name(); })
      .def("__repr__", [](const PyAskTell& a) {
        return "<optbench.AskTell '" + a.optimizer().name() +
               "' D=" + std::to_string(a.dimension()) + ">";
      });
}

}  // namespace optbench::python
