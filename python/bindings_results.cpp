// Reading a results directory: the run/convergence/iteration tables
// (optbench._read_results), report statistics, the Markdown report and the
// CSV export.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <pybind11/stl.h>

#include "../core/errors.hpp"
#include "../core/json_input.hpp"
#include "../harness/report.hpp"
#include "../harness/results_table.hpp"
#include "../harness/run_record.hpp"
#include "bindings.hpp"

namespace optbench::python {

namespace {

const auto report_outcome_fields =
    dict_fields(DictField{"markdown", [](const ReportOutcome& o) { return o.markdown.string(); }},
                DictField{"figures", &ReportOutcome::figures},
                DictField{"figure_error", &ReportOutcome::figure_error});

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
    for (std::size_t k = 0; k < t.columns.size(); ++k)
      d[py::str(t.columns[k])] = column_object(t, k);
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

}  // namespace

void bind_results(py::module_& m) {
  m.def("_read_results", &read_results, py::arg("dir"));
  m.def(
      "_report_stats", [](const std::string& dir) { return from_json(compute_report_stats(dir)); },
      py::arg("dir"));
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
