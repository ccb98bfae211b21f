// The `_optbench` extension module: registries, problems and optimisers
// (built-in and written in Python), single runs, suites, results. The control
// toolkit and the helicopter are in bindings_control.cpp; the pandas helpers
// in optbench/__init__.py. What holds for the GIL and for determinism is
// written in python/README.md.
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <tbb/global_control.h>

#include "optbench/core/callbacks.hpp"
#include "optbench/core/errors.hpp"
#include "optbench/core/evaluator.hpp"
#include "optbench/core/json_input.hpp"
#include "optbench/core/optimizer.hpp"
#include "optbench/core/parameters.hpp"
#include "optbench/harness/atomic_file.hpp"
#include "optbench/harness/convergence.hpp"
#include "optbench/harness/directory_lock.hpp"
#include "optbench/harness/job_list.hpp"
#include "optbench/harness/report.hpp"
#include "optbench/harness/run_record.hpp"
#include "optbench/harness/runner.hpp"
#include "optbench/harness/suite.hpp"
#include "optbench/harness/version.hpp"
#include "optbench/optimizers/registry.hpp"
#include "optbench/problems/registry.hpp"
#include "optbench/python/bindings.hpp"

namespace optbench::python {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------- JSON bridge

nlohmann::json to_json(py::handle value, const std::string& field) {
  if (value.is_none()) return json::object();
  const py::module_ pyjson = py::module_::import("json");
  // numpy values: their tolist() gives plain Python numbers and lists.
  const py::cpp_function plain([](py::handle v) -> py::object {
    if (py::hasattr(v, "tolist")) return v.attr("tolist")();
    throw py::type_error(std::string("not JSON serialisable: ") +
                         py::str(py::type::handle_of(v)).cast<std::string>());
  });
  std::string text;
  try {
    text = pyjson.attr("dumps")(value, py::arg("allow_nan") = false, py::arg("default") = plain)
               .cast<std::string>();
  } catch (py::error_already_set& e) {
    throw ConfigError(field + ": not a JSON value (" + py::str(e.value()).cast<std::string>() +
                      ")");
  }
  return json::parse(text);
}

py::object from_json(const nlohmann::json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

py::array_t<double> to_numpy(const Vector& v) {
  py::array_t<double> out(v.size());
  if (v.size() > 0) std::memcpy(out.mutable_data(), v.data(), sizeof(double) * v.size());
  return out;
}

Vector vector_from(py::handle value, const std::string& field, Eigen::Index size) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  } catch (py::error_already_set&) {
    a = {};
  }
  if (!a || a.ndim() > 1)
    throw ConfigError(field + ": expected a 1-D array of numbers, got " +
                      py::repr(value).cast<std::string>());
  const auto n = static_cast<Eigen::Index>(a.size());
  if (size >= 0 && n != size)
    throw ConfigError(field + ": expected " + std::to_string(size) + " values, got " +
                      std::to_string(n));
  Vector v(n);
  if (n > 0) std::memcpy(v.data(), a.data(), sizeof(double) * static_cast<std::size_t>(n));
  return v;
}

py::array_t<std::int64_t> to_numpy(const std::vector<std::int64_t>& v) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::memcpy(out.mutable_data(), v.data(), sizeof(std::int64_t) * v.size());
  return out;
}
py::array_t<double> to_numpy(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::memcpy(out.mutable_data(), v.data(), sizeof(double) * v.size());
  return out;
}

namespace {

std::string exception_text(const py::error_already_set& e) {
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

// ------------------------------------------------------------ Python problems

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
      for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
      shape += a.ndim() == 1 ? ",)" : ")";
      PyErr_SetString(PyExc_ValueError,
                      ("problem '" + name_ + "': the batch callable returned shape " + shape +
                       " for " + std::to_string(n) + " candidates; expected (" +
                       std::to_string(n) + ",)")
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

// ------------------------------------------- handles passed to Python optimisers

// The run's Evaluator, lent to a Python optimiser's run(evaluator, rng) for
// the duration of that call only (afterwards every method raises).
struct EvaluatorHandle {
  Evaluator* evaluator = nullptr;
  const PythonProblem* python_problem = nullptr;
  Evaluator& get() const {
    if (!evaluator)
      throw std::runtime_error("this Evaluator belonged to a run that has finished");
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

// Population (D x n, column-major) from an (n, D) array or one (D,) vector.
Population population_from(py::handle value, Eigen::Index dimension) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a) throw ConfigError("candidates: expected an (n, D) array of numbers");
  if (a.ndim() == 1) {
    if (a.shape(0) != dimension)
      throw ConfigError("candidates: expected " + std::to_string(dimension) + " values, got " +
                        std::to_string(a.shape(0)));
    Population p(dimension, 1);
    std::memcpy(p.data(), a.data(), sizeof(double) * static_cast<std::size_t>(dimension));
    return p;
  }
  if (a.ndim() != 2 || a.shape(1) != dimension)
    throw ConfigError("candidates: expected shape (n, " + std::to_string(dimension) + ")");
  Population p(dimension, a.shape(0));
  if (a.size() > 0) std::memcpy(p.data(), a.data(), sizeof(double) * static_cast<std::size_t>(a.size()));
  return p;
}

// ----------------------------------------------------------- Python optimisers

// The Python problem of the run in progress on this thread (set by run_once),
// whose pending error a Python optimiser's evaluate() call raises at once.
thread_local const PythonProblem* current_python_problem = nullptr;

// An optimiser written in Python: any object with run(evaluator, rng) (the
// ask/tell adapter in optbench/__init__.py is one). Its name is the object's
// `name` attribute (else its class name); parameters() its `parameters`
// (a dict or a method returning one), else {}.
class PythonOptimizer final : public Optimizer {
 public:
  explicit PythonOptimizer(py::object object) : object_(std::move(object)) {
    if (!py::hasattr(object_, "run"))
      throw ConfigError("optimizer: expected a name, an optbench.Optimizer or an object with "
                        "run(evaluator, rng), got " + py::repr(object_).cast<std::string>());
    name_ = py::hasattr(object_, "name")
                ? py::str(object_.attr("name")).cast<std::string>()
                : py::str(py::type::handle_of(object_).attr("__name__")).cast<std::string>();
    if (py::hasattr(object_, "parameters")) {
      py::object p = object_.attr("parameters");
      if (PyCallable_Check(p.ptr())) p = p();
      parameters_ = to_json(p, "optimizer.parameters");
    } else {
      parameters_ = json::object();
    }
  }
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] json parameters() const override { return parameters_; }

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
  json parameters_;
};

// --------------------------------------------------------------------- runs

struct PyResult {
  std::string problem, optimizer;
  json parameters;
  std::uint64_t seed = 0;
  RunResult result;
  FailureCounts failure_counts;
  ConvergenceTrace trace;
  double wall_seconds = 0.0;
  std::optional<double> f_opt;  // the problem's known optimum
};

std::shared_ptr<Problem> resolve_problem(const py::object& problem, const py::object& options) {
  if (py::isinstance<py::str>(problem)) {
    const auto name = problem.cast<std::string>();
    return std::shared_ptr<Problem>(
        problem_registry().make(name, to_json(options, "problem_options")));
  }
  if (py::isinstance<Problem>(problem)) {
    if (!options.is_none())
      throw ConfigError("problem_options: only with a problem given by name");
    return problem.cast<std::shared_ptr<Problem>>();
  }
  throw ConfigError("problem: expected a name or an optbench.Problem (wrap a Python function "
                    "in optbench.PythonProblem(f, lower, upper)), got " +
                    py::repr(problem).cast<std::string>());
}

std::shared_ptr<Optimizer> resolve_optimizer(const py::object& optimizer, const py::object& params) {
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
    throw ConfigError("seed = " + py::repr(seed).cast<std::string>() + " is out of range [0, 2^64)");
  return s.cast<std::uint64_t>();
}

// Python problems are evaluated on the run's thread (they take the GIL);
// C++ problems as in the command line.
EvaluatorOptions evaluation_options(const Problem& problem, double max_evaluation_seconds = 0.0) {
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

// One run: core's optimize(), the command line's own call, with the run's
// Python problem (if any) made known to Python optimisers on this thread.
// Called without the GIL.
RunResult run_once(const Optimizer& optimizer, const Problem& problem,
                   const Termination& termination, std::uint64_t seed,
                   std::span<Observer* const> observers, EvaluatorOptions options) {
  const CurrentPythonProblem current(problem);
  return optbench::optimize(optimizer, problem, termination, seed, observers, options);
}

void limit_threads(std::optional<tbb::global_control>& limit, int threads) {
  if (threads < 0) throw ConfigError("threads = " + std::to_string(threads) + " must be >= 0");
  if (threads > 0)
    limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
}

// Re-raises the first pending Python error of a run (GIL held).
void raise_pending(const PythonProblem* problem, PythonObserver& observer) {
  if (problem) problem->pending().raise_if_pending();
  observer.pending().raise_if_pending();
}

PyResult optimize(const py::object& optimizer_arg, const py::object& problem_arg,
                  std::int64_t budget, const py::object& seed_arg, std::optional<double> target,
                  std::optional<std::int64_t> iterations, const py::object& callback,
                  int threads, const py::object& params, const py::object& problem_options,
                  const py::object& x0) {
  const auto problem = resolve_problem(problem_arg, problem_options);
  const auto optimizer = resolve_optimizer(optimizer_arg, params);
  Termination termination;
  termination.max_evaluations = budget;
  if (iterations) {
    if (*iterations <= 0)
      throw ConfigError("iterations = " + std::to_string(*iterations) + " must be positive");
    termination.max_iterations = iterations;
  }
  if (target) {
    if (!std::isfinite(*target)) throw ConfigError("target: must be finite");
    termination.target = target;
  }
  const std::uint64_t seed = seed_from(seed_arg);
  if (!callback.is_none() && !PyCallable_Check(callback.ptr()))
    throw ConfigError("callback: expected a callable (iteration, evaluations, best) -> bool");
  const auto* python_problem = dynamic_cast<const PythonProblem*>(problem.get());
  EvaluatorOptions options = evaluation_options(*problem);
  if (!x0.is_none()) {
    // One point (D values) or one per row; the Evaluator checks the box.
    const Eigen::Index d = problem->dimension();
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(x0);
    if (!a || (a.ndim() != 1 && a.ndim() != 2) || a.shape(a.ndim() - 1) != d)
      throw ConfigError("x0: expected a point of " + std::to_string(d) + " values or an (n, " +
                        std::to_string(d) + ") array of points");
    options.initial_points = population_from(x0, d);
  }

  ConvergenceRecorder recorder;
  PythonObserver watcher(python_problem, callback);
  Observer* observers[] = {&recorder, &watcher};
  PyResult out;
  out.problem = problem->name();
  out.optimizer = optimizer->name();
  out.parameters = optimizer->parameters();
  out.seed = seed;
  RunResult result;
  {
    std::optional<tbb::global_control> limit;
    limit_threads(limit, threads);
    py::gil_scoped_release release;
    const auto start = Clock::now();
    result = run_once(*optimizer, *problem, termination, seed, observers, options);
    out.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  }
  raise_pending(python_problem, watcher);
  out.failure_counts = result.failure_counts;
  out.f_opt = problem->known_optimum();
  out.result = std::move(result);
  out.trace = recorder.trace();
  return out;
}

// ------------------------------------------------------------------- suites

// Python problems and optimisers of a suite are also entered in the global
// registries under their names (origin "python"), so that code reading the
// results directory in this process (report, statistics, resume checks)
// knows them like a plugin's. The entry forwards to the object last used
// under that name; a name taken by a built-in or plugin entry is refused.
class ForwardingProblem final : public Problem {
 public:
  explicit ForwardingProblem(std::shared_ptr<Problem> p) : p_(std::move(p)) {}
  [[nodiscard]] std::string name() const override { return p_->name(); }
  [[nodiscard]] Bounds bounds() const override { return p_->bounds(); }
  [[nodiscard]] double evaluate(const VectorRef& x) const override { return p_->evaluate(x); }
  void evaluate_batch(const Population& xs, Eigen::Index first, Eigen::Index count,
                      Eigen::Ref<Eigen::VectorXd> values) const override {
    p_->evaluate_batch(xs, first, count, values);
  }
  [[nodiscard]] double failure_value() const override { return p_->failure_value(); }
  [[nodiscard]] std::optional<double> known_optimum() const override { return p_->known_optimum(); }
  [[nodiscard]] json describe(const VectorRef& x) const override { return p_->describe(x); }

 private:
  std::shared_ptr<Problem> p_;
};

class ForwardingOptimizer final : public Optimizer {
 public:
  explicit ForwardingOptimizer(std::shared_ptr<Optimizer> o) : o_(std::move(o)) {}
  [[nodiscard]] std::string name() const override { return o_->name(); }
  [[nodiscard]] json parameters() const override { return o_->parameters(); }
  void run(Evaluator& evaluator, Rng& rng) const override { o_->run(evaluator, rng); }

 private:
  std::shared_ptr<Optimizer> o_;
};

template <class T>
std::map<std::string, std::shared_ptr<T>>& python_entries() {
  static auto* entries = new std::map<std::string, std::shared_ptr<T>>();  // never destroyed
  return *entries;
}

// Declared parameters of a Python optimiser, from its parameters dict (so a
// stored suite validates): numbers and strings, any value of their type.
std::vector<ParameterSpec> specs_of(const json& parameters) {
  std::vector<ParameterSpec> specs;
  if (!parameters.is_object()) return specs;
  for (const auto& [key, value] : parameters.items()) {
    if (value.is_number_integer())
      specs.push_back(ParameterSpec::integer(key, value.get<long>(), std::numeric_limits<long>::min() / 2,
                                             std::numeric_limits<long>::max() / 2, "Python optimiser parameter"));
    else if (value.is_number())
      specs.push_back(ParameterSpec::real(key, value.get<double>(), -std::numeric_limits<double>::max(),
                                          std::numeric_limits<double>::max(), "Python optimiser parameter"));
    else if (value.is_string())
      specs.push_back(ParameterSpec::text(key, value.get<std::string>(), "Python optimiser parameter"));
    else
      throw ConfigError("optimizer '" + key + "': parameters of a Python optimiser in a suite must "
                        "be numbers or strings, got " + value.dump());
  }
  return specs;
}

template <class T, class Forwarding, class Registry, class Register>
void enter_in_registry(const std::string& kind, std::shared_ptr<T> object, const Registry& registry,
                       std::vector<ParameterSpec> specs, Register&& add) {
  const std::string name = object->name();
  auto& entries = python_entries<T>();
  if (!entries.count(name)) {
    if (registry.contains(name))
      throw ConfigError(kind + " name '" + name + "' is taken by a registered " + kind +
                        "; give the Python " + kind + " another name");
    add(RegistryEntry<T>{name, "written in Python", std::move(specs),
                         [name](const json&) -> std::unique_ptr<T> {
                           // The object as it is: its options/parameters were
                           // validated against the declared specs.
                           return std::make_unique<Forwarding>(python_entries<T>().at(name));
                         },
                         "python"});
  }
  entries[name] = std::move(object);
}

// The suite with Python problems/optimisers swapped in: parse_suite validates
// everything with stand-ins from the registries (so messages are the CLI's),
// then the real names are put back.
struct PythonSuite {
  Suite suite;
  std::vector<std::shared_ptr<Problem>> problems;      // per suite problem
  std::vector<std::shared_ptr<Optimizer>> optimizers;  // per suite optimiser
  bool any_python = false;
};

PythonSuite prepare_suite(const py::object& source, const py::dict& python_problems,
                          const py::dict& python_optimizers) {
  PythonSuite ps;
  if (py::isinstance<py::str>(source) || py::hasattr(source, "__fspath__")) {
    const std::string path = py::str(py::module_::import("os").attr("fspath")(source));
    if (!python_problems.empty() || !python_optimizers.empty())
      throw ConfigError("run_suite: Python problems and optimisers need the suite as a dict");
    ps.suite = load_suite_file(path);
  } else {
    json document = to_json(source, "suite");
    if (!document.is_object()) throw ConfigError("suite must be an object");
    const auto swap = [&](const char* list, const py::dict& objects, auto&& stand_in) {
      if (!document.contains(list) || !document[list].is_array()) return;
      for (auto& entry : document[list])
        if (entry.is_object() && entry.contains("label") && entry["label"].is_string() &&
            objects.contains(py::str(entry["label"].get<std::string>())))
          stand_in(entry, objects[py::str(entry["label"].get<std::string>())]);
    };
    swap("problems", python_problems, [](json& entry, const py::object& p) {
      entry["name"] = "sphere";
      entry["options"] = {{"dimension", p.cast<std::shared_ptr<Problem>>()->dimension()}};
    });
    swap("optimizers", python_optimizers, [](json& entry, const py::object&) {
      entry["name"] = "de";
      entry["parameters"] = json::object();
    });
    ps.suite = parse_suite(document);
  }
  for (auto& p : ps.suite.problems) {
    const py::str label(p.label);
    if (python_problems.contains(label)) {
      auto problem = python_problems[label].cast<std::shared_ptr<Problem>>();
      p.name = problem->name();
      p.options = json::object();
      enter_in_registry<Problem, ForwardingProblem>("problem", problem, problem_registry(), {},
                                                    [](auto e) { register_problem(std::move(e)); });
      ps.problems.push_back(std::move(problem));
      ps.any_python = true;
    } else {
      ps.problems.push_back(std::shared_ptr<Problem>(
          problem_registry().make(p.name, p.options)));
    }
  }
  for (auto& o : ps.suite.optimizers) {
    const py::str label(o.label);
    if (python_optimizers.contains(label)) {
      auto optimizer = resolve_optimizer(python_optimizers[label], py::none());
      o.name = optimizer->name();
      o.parameters = optimizer->parameters();
      enter_in_registry<Optimizer, ForwardingOptimizer>(
          "optimizer", optimizer, optimizer_registry(), specs_of(optimizer->parameters()),
          [](auto e) { register_optimizer(std::move(e)); });
      ps.optimizers.push_back(std::move(optimizer));
      ps.any_python = true;
    } else {
      ps.optimizers.push_back(std::shared_ptr<Optimizer>(
          optimizer_registry().make(o.name, o.parameters)));
    }
  }
  return ps;
}

// A suite with Python entries, run by the harness's serial back-end
// (run_suite_serially): the runs one after the other on this thread (Python
// code takes the GIL anyway; C++ problems still evaluate their batches in
// parallel), prepared, recorded and written as every back-end does, in suite
// order (no cost estimate: that would call the Python functions). The hooks
// are what Python adds: the GIL released around each run, the run's Python
// problem made known to Python optimisers, an observer that stops the run on
// a pending Python error or Ctrl-C, that error raised after the run (it ends
// the suite; the run is not written), and Python exceptions other than
// Exception subclasses ending the suite instead of failing one run.
RunnerSummary run_python_suite(PythonSuite& ps, const std::filesystem::path& out,
                               const RunnerOptions& options) {
  const SuiteInstances instances(ps.suite, ps.problems, ps.optimizers);
  JobHooks hooks;
  hooks.observer = [](const Job&, const Problem& problem) -> std::unique_ptr<Observer> {
    return std::make_unique<PythonObserver>(dynamic_cast<const PythonProblem*>(&problem),
                                            py::none());
  };
  hooks.evaluator_options = [](const Problem& problem, EvaluatorOptions& o) {
    o.parallel = evaluation_options(problem).parallel;
  };
  hooks.around_run = [](const Problem& problem, const std::function<void()>& run) {
    const CurrentPythonProblem current(problem);
    py::gil_scoped_release release;
    run();
  };
  hooks.after_run = [](const Problem& problem, Observer* observer) {
    raise_pending(dynamic_cast<const PythonProblem*>(&problem),
                  *static_cast<PythonObserver*>(observer));
  };
  hooks.error_text = [](std::exception_ptr thrown) -> std::string {
    try {
      std::rethrow_exception(thrown);
    } catch (py::error_already_set& e) {
      if (!e.matches(PyExc_Exception)) throw;
      return exception_text(e);
    } catch (const std::exception& e) {
      return e.what();
    } catch (...) {
      return "an exception not derived from std::exception";
    }
  };
  return run_suite_serially(instances, out, options, hooks);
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

py::dict summary_dict(const RunnerSummary& s, const std::filesystem::path& out) {
  py::dict d;
  d["out"] = out.string();
  d["selected"] = s.selected;
  d["skipped"] = s.skipped;
  d["completed"] = s.completed;
  d["failed"] = s.failed;
  d["abandoned"] = s.abandoned;
  d["failures"] = s.failures;
  d["interrupted"] = s.interrupted;
  return d;
}

py::dict run_suite(const py::object& source, const std::string& out, int threads, bool resume,
                   const std::vector<std::string>& only, bool quiet, const py::dict& python_problems,
                   const py::dict& python_optimizers) {
  PythonSuite ps = prepare_suite(source, python_problems, python_optimizers);
  const std::filesystem::path out_dir(out);
  RunnerOptions options;
  options.threads = threads;
  options.resume = resume;
  options.quiet = quiet;
  options.only = only;
  if (ps.any_python) {
    std::optional<tbb::global_control> limit;
    limit_threads(limit, threads);
    return summary_dict(run_python_suite(ps, out_dir, options), out_dir);
  }
  // Registry-only suites go to the harness's runner (parallel over runs).
  // Ctrl-C: checked after each run; it cancels the runs in flight.
  std::atomic<bool> cancel{false};
  std::optional<py::error_already_set> interrupt;
  options.cancel = &cancel;
  options.on_run_written = [&](const RunRecord&) {
    py::gil_scoped_acquire gil;
    if (!interrupt && PyErr_CheckSignals() != 0) {
      interrupt.emplace();
      cancel.store(true);
    }
  };
  RunnerSummary summary;
  {
    py::gil_scoped_release release;
    summary = optbench::run_suite(ps.suite, out_dir, options);
  }
  if (interrupt) throw *interrupt;
  return summary_dict(summary, out_dir);
}

// ------------------------------------------------------------------ results

// Every complete run record of DIR as columns (the CSV export's columns).
py::dict read_results(const std::string& dir) {
  const std::filesystem::path path(dir);
  if (!std::filesystem::exists(path / "suite.json"))
    throw ConfigError("'" + dir +
                      "' is not a results directory (no suite.json); run `optbench run SUITE "
                      "--out DIR` or optbench.run_suite first");
  std::vector<std::string> skipped;
  std::vector<RunRecord> failed;
  const auto records = read_all_run_records(path, &skipped, &failed);
  // The CLI's reader and limits (core/json_input.hpp): a corrupt file is a
  // ConfigError naming it, not nlohmann's bare message.
  const std::string suite_field = "suite file '" + (path / "suite.json").string() + "'";
  const auto suite = parse_json_text(suite_field, read_text_file(suite_field, path / "suite.json"));
  py::dict out;
  out["suite"] = from_json(suite);
  const ProblemFactsByLabel facts = problem_facts_of_suite(suite);
  const auto cell_object = [](const TableCell& c) -> py::object {
    return std::visit(
        [](const auto& v) -> py::object {
          if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::monostate>)
            return py::none();
          else
            return py::cast(v);
        },
        c);
  };
  // A column of integers or of numbers (missing: NaN) as a numpy array; text as a list.
  const auto column_object = [&cell_object](const ResultsTable& t, std::size_t k) -> py::object {
    bool integers = !t.rows.empty(), numbers = !t.rows.empty();
    for (const auto& row : t.rows) {
      integers = integers && std::holds_alternative<std::int64_t>(row[k]);
      numbers = numbers && (std::holds_alternative<double>(row[k]) ||
                            std::holds_alternative<std::monostate>(row[k]));
    }
    std::vector<std::int64_t> ints;
    std::vector<double> reals;
    py::list objects;
    for (const auto& row : t.rows) {
      if (integers)
        ints.push_back(std::get<std::int64_t>(row[k]));
      else if (numbers)
        reals.push_back(std::holds_alternative<double>(row[k])
                            ? std::get<double>(row[k])
                            : std::numeric_limits<double>::quiet_NaN());
      else
        objects.append(cell_object(row[k]));
    }
    if (integers) return to_numpy(ints);
    if (numbers) return to_numpy(reals);
    return objects;
  };
  const auto columns_dict = [&column_object](const ResultsTable& t) {
    py::dict d;
    for (std::size_t k = 0; k < t.columns.size(); ++k) d[py::str(t.columns[k])] = column_object(t, k);
    return d;
  };
  // The tables of harness/results_table.hpp, the CSV export's columns.
  const ResultsTable runs_rows = runs_table(records, facts);
  py::list runs;
  for (std::size_t i = 0; i < records.size(); ++i) {
    py::dict row;
    for (std::size_t k = 0; k < runs_rows.columns.size(); ++k)
      row[py::str(runs_rows.columns[k])] = cell_object(runs_rows.rows[i][k]);
    row["best_x"] = to_numpy(as_std_vector(records[i].result.best_x));
    runs.append(row);
  }
  out["runs"] = runs;
  out["convergence"] = columns_dict(convergence_table(records, facts));
  out["iterations"] = columns_dict(iterations_table(records));
  out["skipped"] = skipped;
  py::list failed_runs;
  for (const auto& f : failed) {
    py::dict d;
    d["run_id"] = f.id();
    d["error"] = f.error;
    failed_runs.append(d);
  }
  out["failed"] = failed_runs;
  return out;
}

py::list registry_list(const auto& registry) {
  py::list out;
  for (const auto& e : registry.entries()) {
    py::dict d;
    d["name"] = e.name;
    d["summary"] = e.summary;
    d["parameters"] = from_json(specs_to_json(e.parameters));
    out.append(d);
  }
  return out;
}

}  // namespace

}  // namespace optbench::python

PYBIND11_MODULE(_optbench, m) {
  namespace py = pybind11;
  using namespace optbench;
  using namespace optbench::python;
  m.doc() = "optbench: benchmarking optimisation algorithms (C++ core; see the optbench package)";
  m.attr("__version__") = OPTBENCH_VERSION;

  // ConfigError is a ValueError with the C++ message; numerical failures a
  // NumericalError (an ArithmeticError), Riccati failures its RiccatiError.
  // Never destroyed: they must outlive the interpreter's last use.
  static auto* config_error = new py::exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
  static auto* numerical_error =
      new py::exception<NumericalError>(m, "NumericalError", PyExc_ArithmeticError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      PyErr_SetString(config_error->ptr(), e.what());
    } catch (const NumericalError& e) {
      PyErr_SetString(numerical_error->ptr(), e.what());
    }
  });

  m.def("build_info", [] { return from_json(build_info()); },
        "Version, git commit, compiler, build type and SIMD level of this build.");
  m.def("optimizers", [] { return registry_list(optimizer_registry()); },
        "Every built-in optimiser: name, summary, parameter specs.");
  m.def("problems", [] { return registry_list(problem_registry()); },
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
          "evaluate",
          [](const Problem& p, const py::object& x) {
            const Vector v = vector_from(x, "x", p.dimension());
            double value = 0.0;
            raise_pending_after(p, [&] {
              py::gil_scoped_release release;
              value = p.evaluate(v);
            });
            return value;
          },
          py::arg("x"), "f(x), as the problem computes it (no penalty, no counting).")
      .def(
          "evaluate_batch",
          [](const Problem& p, const py::object& xs) {
            const Population pop = population_from(xs, p.dimension());
            Eigen::VectorXd values(pop.cols());
            raise_pending_after(p, [&] {
              py::gil_scoped_release release;
              p.evaluate_batch(pop, 0, pop.cols(), values);
            });
            return to_numpy(values);
          },
          py::arg("xs"), "f of each row of an (n, D) array.")
      .def(
          "__call__",
          [](const Problem& p, const py::object& x) -> py::object {
            // An (n, D) array is a batch; anything else one point.
            const py::array a = py::array::ensure(x);
            if (a && a.ndim() == 2) {
              const Population pop = population_from(x, p.dimension());
              Eigen::VectorXd values(pop.cols());
              raise_pending_after(p, [&] {
                py::gil_scoped_release release;
                p.evaluate_batch(pop, 0, pop.cols(), values);
              });
              return to_numpy(values);
            }
            const Vector v = vector_from(x, "x", p.dimension());
            double value = 0.0;
            raise_pending_after(p, [&] {
              py::gil_scoped_release release;
              value = p.evaluate(v);
            });
            return py::float_(value);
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
                                                    std::move(name), batch, failure_value,
                                                    optimum);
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

  py::class_<Optimizer, std::shared_ptr<Optimizer>>(m, "Optimizer", "An optimiser.")
      .def_property_readonly("name", &Optimizer::name)
      .def_property_readonly("parameters", [](const Optimizer& o) { return from_json(o.parameters()); })
      .def("__repr__", [](const Optimizer& o) {
        return "<optbench.Optimizer '" + o.name() + "' " + o.parameters().dump() + ">";
      });
  m.def(
      "optimizer",
      [](const std::string& name, const py::object& params) {
        return std::shared_ptr<Optimizer>(optimizer_registry().make(name, to_json(params, "params")));
      },
      py::arg("name"), py::arg("params") = py::none(),
      "A built-in optimiser by name with its parameters (validated like the command line).");
  m.def(
      "python_optimizer",
      [](py::object object) { return std::shared_ptr<Optimizer>(std::make_shared<PythonOptimizer>(std::move(object))); },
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
      .def("end_iteration", [](EvaluatorHandle& h) { h.get().end_iteration(); },
           "Call once per generation/cycle.")
      .def("should_stop", [](EvaluatorHandle& h) { return h.get().should_stop(); })
      .def_property_readonly("remaining", [](EvaluatorHandle& h) { return h.get().remaining(); })
      .def_property_readonly("evaluations", [](EvaluatorHandle& h) { return h.get().evaluations(); })
      .def_property_readonly("iterations", [](EvaluatorHandle& h) { return h.get().iterations(); })
      .def_property_readonly("best_value", [](EvaluatorHandle& h) { return h.get().best_value(); })
      .def_property_readonly("best_x", [](EvaluatorHandle& h) { return to_numpy(h.get().best_x()); })
      .def_property_readonly("dimension", [](EvaluatorHandle& h) { return h.get().bounds().dimension(); })
      .def_property_readonly("lower", [](EvaluatorHandle& h) { return to_numpy(h.get().bounds().lower); })
      .def_property_readonly("upper", [](EvaluatorHandle& h) { return to_numpy(h.get().bounds().upper); })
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
      .def("next_u64", [](RngHandle& h) { return h.get().next_u64(); },
           "The next 64-bit output (e.g. to seed numpy.random.default_rng).");

  py::class_<PyResult, std::shared_ptr<PyResult>>(m, "Result", "The outcome of optbench.optimize.")
      .def_readonly("problem", &PyResult::problem)
      .def_readonly("optimizer", &PyResult::optimizer)
      .def_property_readonly("parameters", [](const PyResult& r) { return from_json(r.parameters); })
      .def_readonly("seed", &PyResult::seed)
      .def_property_readonly("best_x", [](const PyResult& r) { return to_numpy(r.result.best_x); })
      .def_property_readonly("best_value", [](const PyResult& r) { return r.result.best_value; })
      .def_property_readonly("f_opt", [](const PyResult& r) { return r.f_opt; },
                             "The problem's known optimum; None where it is unknown.")
      .def_property_readonly("precision",
                             [](const PyResult& r) { return precision_of(r.result.best_value, r.f_opt); },
                             "best_value - f_opt; None where the optimum is unknown.")
      .def_property_readonly("evaluations", [](const PyResult& r) { return r.result.evaluations; })
      .def_property_readonly("iterations", [](const PyResult& r) { return r.result.iterations; })
      .def_property_readonly("stop_reason",
                             [](const PyResult& r) { return std::string(to_string(r.result.stop_reason)); })
      .def_property_readonly("failures", [](const PyResult& r) { return r.result.failed_evaluations; })
      .def_property_readonly("first_failure", [](const PyResult& r) { return r.result.first_failure; })
      .def_property_readonly("failure_counts",
                             [](const PyResult& r) {
                               py::dict d;
                               d["exceptions"] = r.failure_counts.exceptions;
                               d["not_a_number"] = r.failure_counts.not_a_number;
                               d["infinite"] = r.failure_counts.infinite;
                               d["time_limit"] = r.failure_counts.time_limit;
                               return d;
                             })
      .def_readonly("wall_seconds", &PyResult::wall_seconds)
      .def_property_readonly("trace_evaluations", [](const PyResult& r) { return to_numpy(r.trace.evaluations); })
      .def_property_readonly("trace_best", [](const PyResult& r) { return to_numpy(r.trace.best); })
      .def_property_readonly("iteration_numbers",
                             [](const PyResult& r) { return to_numpy(r.trace.iterations); })
      .def_property_readonly("iteration_evaluations",
                             [](const PyResult& r) { return to_numpy(r.trace.iteration_evaluations); })
      .def_property_readonly("iteration_best", [](const PyResult& r) { return to_numpy(r.trace.iteration_best); });

  m.def("_optimize", &optbench::python::optimize, py::arg("optimizer"), py::arg("problem"), py::arg("budget"),
        py::arg("seed"), py::arg("target"), py::arg("iterations"), py::arg("callback"),
        py::arg("threads"), py::arg("params"), py::arg("problem_options"), py::arg("x0"));
  m.def("_run_suite", &optbench::python::run_suite, py::arg("source"), py::arg("out"), py::arg("threads"),
        py::arg("resume"), py::arg("only"), py::arg("quiet"), py::arg("python_problems"),
        py::arg("python_optimizers"));
  m.def("_read_results", &read_results, py::arg("dir"));
  m.def(
      "_report_stats",
      [](const std::string& dir) { return from_json(compute_report_stats(dir)); }, py::arg("dir"));
  m.def(
      "_write_report",
      [](const std::string& dir, bool plots, const std::string& interpreter,
         const std::string& script) {
        ReportOptions options;
        options.plots = plots;
        options.python = interpreter;
        options.plot_script = script;
        ReportOutcome outcome;
        {
          py::gil_scoped_release release;
          outcome = write_report(dir, options);
        }
        py::dict d;
        d["markdown"] = outcome.markdown.string();
        d["figures"] = outcome.figures;
        d["figure_error"] = outcome.figure_error;
        return d;
      },
      py::arg("dir"), py::arg("plots"), py::arg("python"), py::arg("plot_script"));
  m.def(
      "_export_csv", [](const std::string& dir) { return export_csv(dir); }, py::arg("dir"));
  m.def("derive_run_seed", &derive_run_seed, py::arg("master_seed"), py::arg("problem_label"),
        py::arg("optimizer_label"), py::arg("run"),
        "The seed of one run of a suite (harness/suite.hpp).");

  bind_control(m);
  bind_helicopter(m);
  bind_ask_tell(m);
}
