#pragma once
// An optimiser written in Python, and the handles of the run's evaluator and
// random stream that its run(evaluator, rng) is lent.
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include "../core/errors.hpp"
#include "../core/evaluator.hpp"
#include "../core/optimizer.hpp"
#include "../core/rng.hpp"
#include "python_problem.hpp"

namespace optbench::python {

// The run's Evaluator, lent to a Python optimiser's run(evaluator, rng) for
// the duration of that call only (afterwards every method raises).
struct EvaluatorHandle {
  Evaluator* evaluator = nullptr;
  const PythonProblem* python_problem = nullptr;
  Evaluator& get() const {
    if (!evaluator) throw std::runtime_error("this Evaluator belonged to a run that has finished");
    return *evaluator;
  }
};

// A random stream: either the run's own (lent like the evaluator) or one
// owned by the handle (optbench.Rng(seed), for tests and prototyping).
struct RngHandle {
  std::optional<Rng> own;
  Rng* lent = nullptr;
  bool expired = false;
  Rng& get() {
    if (own) return *own;
    if (!lent || expired) throw std::runtime_error("this Rng belonged to a run that has finished");
    return *lent;
  }
};

// An optimiser written in Python: any object with run(evaluator, rng) (the
// ask/tell adapter in optbench/__init__.py is one). Its name is the object's
// `name` attribute (else its class name); parameters() its `parameters`
// (a dict or a method returning one), else {}.
class PythonOptimizer final : public Optimizer {
 public:
  explicit PythonOptimizer(py::object object) : object_(std::move(object)) {
    if (!py::hasattr(object_, "run"))
      throw ConfigError(
          "optimizer: expected a name, an optbench.Optimizer or an object with "
          "run(evaluator, rng), got " +
          py::repr(object_).cast<std::string>());
    name_ = py::hasattr(object_, "name")
                ? py::str(object_.attr("name")).cast<std::string>()
                : py::str(py::type::handle_of(object_).attr("__name__")).cast<std::string>();
    if (py::hasattr(object_, "parameters")) {
      py::object p = object_.attr("parameters");
      if (PyCallable_Check(p.ptr())) p = p();
      parameters_ = to_json(p, "optimizer.parameters");
    } else {
      parameters_ = nlohmann::json::object();
    }
  }
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] nlohmann::json parameters() const override { return parameters_; }

  void run(Evaluator& evaluator, Rng& rng) const override {
    py::gil_scoped_acquire gil;
    auto ev = std::make_shared<EvaluatorHandle>();
    ev->evaluator = &evaluator;
    ev->python_problem = current_python_problem;
    auto r = std::make_shared<RngHandle>();
    r->lent = &rng;
    struct Expire {
      std::shared_ptr<EvaluatorHandle>& e;
      std::shared_ptr<RngHandle>& g;
      ~Expire() {
        e->evaluator = nullptr;
        g->expired = true;
      }
    } expire{ev, r};
    object_.attr("run")(py::cast(ev), py::cast(r));
  }

 private:
  GilObject object_;
  std::string name_;
  nlohmann::json parameters_;
};

}  // namespace optbench::python
