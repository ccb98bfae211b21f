// Suites: optbench._run_suite (registry-only suites on the harness's runner,
// suites with Python entries on its serial back-end) and the run seeds.
#include <atomic>
#include <exception>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <tbb/global_control.h>

#include "../core/errors.hpp"
#include "../core/optimizer.hpp"
#include "../core/parameters.hpp"
#include "../harness/job_list.hpp"
#include "../harness/run_record.hpp"
#include "../harness/runner.hpp"
#include "../harness/suite.hpp"
#include "../optimizers/registry.hpp"
#include "../problems/registry.hpp"
#include "bindings.hpp"
#include "python_problem.hpp"

namespace optbench::python {

using nlohmann::json;

namespace {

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
      specs.push_back(ParameterSpec::integer(
          key, value.get<long>(), std::numeric_limits<long>::min() / 2,
          std::numeric_limits<long>::max() / 2, "Python optimiser parameter"));
    else if (value.is_number())
      specs.push_back(
          ParameterSpec::real(key, value.get<double>(), -std::numeric_limits<double>::max(),
                              std::numeric_limits<double>::max(), "Python optimiser parameter"));
    else if (value.is_string())
      specs.push_back(
          ParameterSpec::text(key, value.get<std::string>(), "Python optimiser parameter"));
    else
      throw ConfigError("optimizer '" + key +
                        "': parameters of a Python optimiser in a suite must "
                        "be numbers or strings, got " +
                        value.dump());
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
      ps.problems.push_back(std::shared_ptr<Problem>(problem_registry().make(p.name, p.options)));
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
      ps.optimizers.push_back(
          std::shared_ptr<Optimizer>(optimizer_registry().make(o.name, o.parameters)));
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

constexpr auto runner_summary_fields = dict_fields(
    DictField{"selected", &RunnerSummary::selected}, DictField{"skipped", &RunnerSummary::skipped},
    DictField{"completed", &RunnerSummary::completed}, DictField{"failed", &RunnerSummary::failed},
    DictField{"abandoned", &RunnerSummary::abandoned},
    DictField{"failures", &RunnerSummary::failures},
    DictField{"interrupted", &RunnerSummary::interrupted});

// {out, then the summary's fields}.
py::dict summary_dict(const RunnerSummary& s, const std::filesystem::path& out) {
  py::dict d;
  d["out"] = out.string();
  return to_dict(s, runner_summary_fields, d);
}

py::dict run_suite(const py::object& source, const std::string& out, int threads, bool resume,
                   const std::vector<std::string>& only, bool quiet,
                   const py::dict& python_problems, const py::dict& python_optimizers) {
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

}  // namespace

void bind_suites(py::module_& m) {
  m.def("_run_suite", &optbench::python::run_suite, py::arg("source"), py::arg("out"),
        py::arg("threads"), py::arg("resume"), py::arg("only"), py::arg("quiet"),
        py::arg("python_problems"), py::arg("python_optimizers"));
  m.def("derive_run_seed", &derive_run_seed, py::arg("master_seed"), py::arg("problem_label"),
        py::arg("optimizer_label"), py::arg("run"),
        "The seed of one run of a suite (harness/suite.hpp).");
}

}  // namespace optbench::python
