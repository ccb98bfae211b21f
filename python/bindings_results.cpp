// Reading a results directory: the run/convergence/iteration tables
// (optbench._read_results), report statistics, the Markdown report and the
// CSV export.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "optbench/core/errors.hpp"
#include "optbench/core/json_input.hpp"
#include "optbench/harness/report.hpp"
#include "optbench/harness/run_record.hpp"
#include "optbench/python/bindings.hpp"

namespace optbench::python {

namespace {

const auto report_outcome_fields = dict_fields(
    DictField{"markdown", [](const ReportOutcome& o) { return o.markdown.string(); }},
    DictField{"figures", &ReportOutcome::figures}, DictField{"figure_error", &ReportOutcome::figure_error});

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
  py::dict out;
  out["suite"] =
      from_json(parse_json_text(suite_field, read_text_file(suite_field, path / "suite.json")));
  py::list runs;
  std::vector<std::string> c_id, c_problem, c_optimizer;
  std::vector<std::int64_t> c_run, c_evaluation;
  std::vector<double> c_best;
  std::vector<std::string> i_id, i_problem, i_optimizer;
  std::vector<std::int64_t> i_run, i_iteration, i_evaluations;
  std::vector<double> i_best;
  for (const auto& r : records) {
    py::dict row;
    row["run_id"] = r.id();
    row["problem"] = r.problem_label;
    row["problem_name"] = r.problem_name;
    row["optimizer"] = r.optimizer_label;
    row["optimizer_name"] = r.optimizer_name;
    row["run"] = r.run;
    row["seed"] = r.seed;
    row["best_value"] = r.result.best_value;
    // The run file's result.f_opt and precision (None where the optimum is
    // unknown, and in files written before the fields).
    const auto precision = precision_of(r.result.best_value, r.f_opt);
    row["f_opt"] = r.f_opt ? py::object(py::float_(*r.f_opt)) : py::object(py::none());
    row["precision"] = precision ? py::object(py::float_(*precision)) : py::object(py::none());
    row["evaluations"] = r.result.evaluations;
    row["iterations"] = r.result.iterations;
    row["stop_reason"] = to_string(r.result.stop_reason);
    row["failed_evaluations"] = r.result.failed_evaluations;
    row["wall_seconds"] = r.wall_seconds;
    row["best_x"] = to_numpy(as_std_vector(r.result.best_x));
    runs.append(row);
    for (std::size_t k = 0; k < r.trace.evaluations.size(); ++k) {
      c_id.push_back(r.id());
      c_problem.push_back(r.problem_label);
      c_optimizer.push_back(r.optimizer_label);
      c_run.push_back(r.run);
      c_evaluation.push_back(r.trace.evaluations[k]);
      c_best.push_back(r.trace.best[k]);
    }
    for (std::size_t k = 0; k < r.trace.iteration_evaluations.size(); ++k) {
      i_id.push_back(r.id());
      i_problem.push_back(r.problem_label);
      i_optimizer.push_back(r.optimizer_label);
      i_run.push_back(r.run);
      i_iteration.push_back(r.trace.iterations[k]);
      i_evaluations.push_back(r.trace.iteration_evaluations[k]);
      i_best.push_back(r.trace.iteration_best[k]);
    }
  }
  out["runs"] = runs;
  py::dict convergence;
  convergence["run_id"] = c_id;
  convergence["problem"] = c_problem;
  convergence["optimizer"] = c_optimizer;
  convergence["run"] = to_numpy(c_run);
  convergence["evaluation"] = to_numpy(c_evaluation);
  convergence["best"] = to_numpy(c_best);
  out["convergence"] = convergence;
  py::dict iterations;
  iterations["run_id"] = i_id;
  iterations["problem"] = i_problem;
  iterations["optimizer"] = i_optimizer;
  iterations["run"] = to_numpy(i_run);
  iterations["iteration"] = to_numpy(i_iteration);
  iterations["evaluations"] = to_numpy(i_evaluations);
  iterations["best"] = to_numpy(i_best);
  out["iterations"] = iterations;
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

}  // namespace

void bind_results(py::module_& m) {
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
        return to_dict(outcome, report_outcome_fields);
      },
      py::arg("dir"), py::arg("plots"), py::arg("python"), py::arg("plot_script"));
  m.def(
      "_export_csv", [](const std::string& dir) { return export_csv(dir); }, py::arg("dir"));
}

}  // namespace optbench::python
