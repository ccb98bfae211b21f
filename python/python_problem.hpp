#pragma once
// Python callables as C++ objects of the `_optbench` extension: a problem
// whose objective is a Python function, the observer that stops a run on a
// pending Python error or Ctrl-C, and what a run needs to know about them
// (which Python problem is in progress on this thread, where it is
// evaluated, which error to raise afterwards).
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "../core/callbacks.hpp"
#include "../core/errors.hpp"
#include "../core/evaluator.hpp"
#include "../core/problem.hpp"
#include "bindings.hpp"

namespace optbench::python {

inline std::string exception_text(const py::error_already_set& e) {
  return py::str(py::type::handle_of(e.value()).attr("__name__")).cast<std::string>() + ": " +
         py::str(e.value()).cast<std::string>();
}

// An exception that must end the run rather than be penalised: not an
// `Exception` (KeyboardInterrupt, SystemExit) or a misuse of the protocol
// (a batch callable returning the wrong number of values).
// Set and raised with the GIL held; pending() may be read without it.
struct PendingError {
  std::optional<py::error_already_set> error;
  std::atomic<bool> flag{false};
  // Takes the Python error indicator (or `e`).
  void set() {
    error.emplace();
    flag.store(true);
  }
  void set(py::error_already_set&& e) {
    error.emplace(std::move(e));
    flag.store(true);
  }
  [[nodiscard]] bool pending() const { return flag.load(); }
  // Raises it (once) in the calling thread.
  void raise_if_pending() {
    if (!error) return;
    py::error_already_set e = std::move(*error);
    error.reset();
    flag.store(false);
    throw e;
  }
};

// A Python object held by a C++ object that may be destroyed on a thread not
// holding the GIL (a runner's worker, a registry entry): the reference is
// dropped under the GIL. Not copyable (a copy would take a reference without
// the GIL), so its holders are not either.
class GilObject : public py::object {
 public:
  explicit GilObject(py::object held) : py::object(std::move(held)) {}
  ~GilObject() {
    py::gil_scoped_acquire gil;
    static_cast<py::object&>(*this) = py::object();
  }
  GilObject(const GilObject&) = delete;
  GilObject& operator=(const GilObject&) = delete;
};

// A problem whose objective is a Python callable: f(x) -> float on a 1-D
// array of D values, or (batch) f(X) -> n values on an (n, D) array, one
// candidate per row. Calls take the GIL, so evaluations run one at a time
// (one batch at a time for batch callables) whatever the thread count; the
// evaluator is told to stay on the run's thread (evaluation_options()).
class PythonProblem final : public Problem {
 public:
  PythonProblem(py::object function, Vector lower, Vector upper, std::string name, bool batch,
                double failure_value, std::optional<double> optimum)
      : function_(std::move(function)),
        bounds_{std::move(lower), std::move(upper)},
        name_(std::move(name)),
        batch_(batch),
        failure_value_(failure_value),
        optimum_(optimum) {
    if (!PyCallable_Check(function_.ptr()))
      throw ConfigError("function: expected a callable, got " +
                        py::repr(function_).cast<std::string>());
    if (bounds_.lower.size() != bounds_.upper.size())
      throw ConfigError("upper: expected " + std::to_string(bounds_.lower.size()) +
                        " values like lower, got " + std::to_string(bounds_.upper.size()));
    if (bounds_.lower.size() == 0) throw ConfigError("lower: the dimension must be at least 1");
    for (Eigen::Index i = 0; i < bounds_.lower.size(); ++i)
      if (!std::isfinite(bounds_.lower(i)) || !std::isfinite(bounds_.upper(i)) ||
          !(bounds_.lower(i) < bounds_.upper(i)))
        throw ConfigError("bounds[" + std::to_string(i) + "]: need finite lower < upper, got [" +
                          std::to_string(bounds_.lower(i)) + ", " +
                          std::to_string(bounds_.upper(i)) + "]");
    if (!std::isfinite(failure_value_))
      throw ConfigError("failure_value: must be finite, got " + std::to_string(failure_value_));
    if (name_.empty()) throw ConfigError("name: must not be empty");
  }
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] Bounds bounds() const override { return bounds_; }
  [[nodiscard]] double failure_value() const override { return failure_value_; }
  [[nodiscard]] std::optional<double> known_optimum() const override { return optimum_; }
  [[nodiscard]] bool batch() const { return batch_; }
  [[nodiscard]] const py::object& function() const { return function_; }

  [[nodiscard]] double evaluate(const VectorRef& x) const override {
    py::gil_scoped_acquire gil;
    if (pending_.pending()) return std::numeric_limits<double>::quiet_NaN();
    const auto d = static_cast<py::ssize_t>(x.size());
    try {
      if (batch_) {
        py::array_t<double> xs({py::ssize_t{1}, d});
        std::memcpy(xs.mutable_data(), x.data(), sizeof(double) * static_cast<std::size_t>(d));
        const auto values = batch_values(function_(xs), 1);
        return values.size() == 1 ? *values.data() : std::numeric_limits<double>::quiet_NaN();
      }
      py::array_t<double> xs(d);
      std::memcpy(xs.mutable_data(), x.data(), sizeof(double) * static_cast<std::size_t>(d));
      const py::object r = function_(xs);
      return as_double(r);
    } catch (py::error_already_set& e) {
      throw_penalised_or_pending(e);
    }
    return std::numeric_limits<double>::quiet_NaN();  // not reached
  }

  void evaluate_batch(const Population& xs, Eigen::Index first, Eigen::Index count,
                      Eigen::Ref<Eigen::VectorXd> values) const override {
    py::gil_scoped_acquire gil;
    if (!batch_) {
      for (Eigen::Index i = first; i < first + count; ++i) values(i) = evaluate(xs.col(i));
      return;
    }
    if (pending_.pending()) {
      values.segment(first, count).setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
    const auto d = static_cast<py::ssize_t>(xs.rows());
    // Columns first..first+count-1 of the column-major D x N population are
    // contiguous: exactly the rows of a C-ordered (count, D) array.
    py::array_t<double> block({static_cast<py::ssize_t>(count), d});
    std::memcpy(block.mutable_data(), xs.col(first).data(),
                sizeof(double) * static_cast<std::size_t>(count * d));
    try {
      const auto v = batch_values(function_(block), count);
      if (v.size() != count) {
        values.segment(first, count).setConstant(std::numeric_limits<double>::quiet_NaN());
        return;
      }
      values.segment(first, count) = v;
    } catch (py::error_already_set& e) {
      throw_penalised_or_pending(e);
    }
  }

  // Called by the run (GIL held) after the optimiser returns or stops.
  PendingError& pending() const { return pending_; }

 private:
  static double as_double(const py::object& r) {
    const double v = PyFloat_AsDouble(r.ptr());
    if (v == -1.0 && PyErr_Occurred()) throw py::error_already_set();
    return v;
  }

  // The n values of a batch call; a wrong shape is a protocol error that ends
  // the run (set pending, returns an empty vector).
  Eigen::VectorXd batch_values(const py::object& r, Eigen::Index n) const {
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(r);
    if (!a) {
      PyErr_SetString(PyExc_TypeError, "the batch callable must return an array of numbers");
      throw py::error_already_set();
    }
    if (a.ndim() > 1 || a.size() != static_cast<py::ssize_t>(n)) {
      std::string shape = "(";
      for (py::ssize_t i = 0; i < a.ndim(); ++i)
        shape += (i ? ", " : "") + std::to_string(a.shape(i));
      shape += a.ndim() == 1 ? ",)" : ")";
      PyErr_SetString(
          PyExc_ValueError,
          ("problem '" + name_ + "': the batch callable returned shape " + shape + " for " +
           std::to_string(n) + " candidates; expected (" + std::to_string(n) + ",)")
              .c_str());
      pending_.set();
      return {};
    }
    Eigen::VectorXd v(n);
    std::memcpy(v.data(), a.data(), sizeof(double) * static_cast<std::size_t>(n));
    return v;
  }

  // An ordinary exception (an `Exception`) is the candidate's failure: the
  // evaluator penalises and counts it, with "TypeName: message". Anything
  // else (KeyboardInterrupt, SystemExit) ends the run and is re-raised.
  [[noreturn]] void throw_penalised_or_pending(py::error_already_set& e) const {
    if (!e.matches(PyExc_Exception)) {
      pending_.set(std::move(e));
      throw std::runtime_error("interrupted by a Python exception");
    }
    throw std::runtime_error(exception_text(e));
  }

  GilObject function_;
  Bounds bounds_;
  std::string name_;
  bool batch_;
  double failure_value_;
  std::optional<double> optimum_;
  mutable PendingError pending_;  // guarded by the GIL
};

// Stops the run as soon as a Python error is pending or the per-iteration
// callback asked for it; checks Ctrl-C (Python's signal flag) once per
// iteration, so a long C++ run can be interrupted from the interpreter.
class PythonObserver final : public Observer {
 public:
  PythonObserver(const PythonProblem* problem, py::object callback)
      : problem_(problem), callback_(callback.is_none() ? py::object() : std::move(callback)) {}
  ~PythonObserver() override {
    py::gil_scoped_acquire gil;
    callback_ = py::object();
  }
  PythonObserver(const PythonObserver&) = delete;
  PythonObserver& operator=(const PythonObserver&) = delete;

  void on_evaluation(std::int64_t, const VectorRef&, double, double) override {
    if (problem_ && !stop_) stop_ = problem_->pending().pending();
  }
  void on_iteration(std::int64_t iteration, std::int64_t evaluations, double best) override {
    if (stop_) return;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      own_.set();
      stop_ = true;
      return;
    }
    if (!callback_) return;
    try {
      const py::object r = callback_(iteration, evaluations, best);
      if (!r.is_none() && py::bool_(r)) stop_ = true;
    } catch (py::error_already_set& e) {
      own_.set(std::move(e));
      stop_ = true;
    }
  }
  [[nodiscard]] bool wants_stop() const override { return stop_; }
  PendingError& pending() { return own_; }

 private:
  const PythonProblem* problem_;
  py::object callback_;
  PendingError own_;  // guarded by the GIL
  bool stop_ = false;
};

// The Python problem of the run in progress on this thread (set by run_once),
// whose pending error a Python optimiser's evaluate() call raises at once.
inline thread_local const PythonProblem* current_python_problem = nullptr;

// Python problems are evaluated on the run's thread (they take the GIL);
// C++ problems as in the command line.
inline EvaluatorOptions evaluation_options(const Problem& problem,
                                           double max_evaluation_seconds = 0.0) {
  EvaluatorOptions o;
  o.max_evaluation_seconds = max_evaluation_seconds;
  if (dynamic_cast<const PythonProblem*>(&problem)) o.parallel = false;
  return o;
}

// Makes `problem` (when it is a Python problem) the one of the run in
// progress on this thread, for as long as it lives.
class CurrentPythonProblem {
 public:
  explicit CurrentPythonProblem(const Problem& problem) : previous_(current_python_problem) {
    current_python_problem = dynamic_cast<const PythonProblem*>(&problem);
  }
  ~CurrentPythonProblem() { current_python_problem = previous_; }
  CurrentPythonProblem(const CurrentPythonProblem&) = delete;
  CurrentPythonProblem& operator=(const CurrentPythonProblem&) = delete;

 private:
  const PythonProblem* previous_;
};

// Re-raises the first pending Python error of a run (GIL held).
inline void raise_pending(const PythonProblem* problem, PythonObserver& observer) {
  if (problem) problem->pending().raise_if_pending();
  observer.pending().raise_if_pending();
}

// Runs `call` (a direct Problem.evaluate from Python); a pending error of a
// Python problem (KeyboardInterrupt, wrong batch shape) is raised afterwards
// in place of whatever the call returned or threw.
template <class Call>
void raise_pending_after(const Problem& p, Call&& call) {
  const auto* python_problem = dynamic_cast<const PythonProblem*>(&p);
  try {
    call();
  } catch (...) {
    if (python_problem) python_problem->pending().raise_if_pending();
    throw;
  }
  if (python_problem) python_problem->pending().raise_if_pending();
}

}  // namespace optbench::python
