// Reading a results directory back: exactly the expected run files (others
// listed with the reason), CSV columns for precision and grouping, numbers
// that read back bit for bit, honest statistics (sd of one run, tie-corrected
// Friedman), COCO-style aggregation and no stale figures.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../harness/report.hpp"
#include "../../harness/run_record.hpp"
#include "../../harness/runner.hpp"
#include "../../harness/stats.hpp"
#include "../../harness/suite.hpp"
#include "tests/support/quiet_suite.hpp"
#include "tests/support/text_file.hpp"

namespace optbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using optbench::testing::read_text;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// Two bbob problems (function 1 and 8, D = 2, instance 1) x two optimisers x 2 runs.
fs::path run_small_suite(const std::string& name, int runs = 2) {
  const fs::path dir = fs::temp_directory_path() / ("optbench_report_test_" + name);
  fs::remove_all(dir);
  const Suite suite = parse_suite(json::parse(R"({
    "name": "report-test", "master_seed": 11, "runs": )" +
                                              std::to_string(runs) + R"(,
    "budget": {"evaluations_per_dimension": 150},
    "target_precisions": [100, 1, 0.01],
    "problems": [{"label": "f1", "name": "bbob", "options": {"function": 1, "instance": 1, "dimension": 2}},
                 {"label": "f8", "name": "bbob", "options": {"function": 8, "instance": 1, "dimension": 2}}],
    "optimizers": [{"label": "de", "name": "de"}, {"label": "pso", "name": "pso"}]
  })"));
  return testing::run_quiet_suite(suite, dir);
}

// suite.json is read within the limits of every outside JSON
// (core/json_input.hpp): a repeated key is an error naming the file and the
// key, never "last key wins".
TEST(ReportLoad, ASuiteFileWithARepeatedKeyIsAnErrorNamingIt) {
  const fs::path dir = run_small_suite("suite_limits", 1);
  const std::string text = read_text(dir / "suite.json");
  ASSERT_EQ(text.front(), '{');
  std::ofstream(dir / "suite.json") << "{\"name\": \"other\", " << text.substr(1);
  try {
    load_results(dir);
    FAIL() << "a suite.json with a repeated key was read";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("suite file '" + (dir / "suite.json").string() + "'"), std::string::npos)
        << message;
    EXPECT_NE(message.find("duplicate key 'name'"), std::string::npos) << message;
  }
}

TEST(ReportLoad, ReadsExactlyTheExpectedFilesAndNamesTheOthers) {
  const fs::path dir = run_small_suite("load");
  const fs::path first = run_file_path(dir, "f1", "de", 0);
  const fs::path folder = first.parent_path();
  fs::copy_file(first, folder / "run-0000 (copy).json");
  fs::copy_file(first, folder / "backup.json");
  fs::create_directories(folder / "old");
  fs::copy_file(first, folder / "old" / "run-0000.json");
  fs::copy_file(first, run_file_path(dir, "f1", "de", 5));  // index beyond "runs"
  fs::create_directories(dir / "runs" / "f1" / "cmaes");    // optimiser not in the suite
  fs::copy_file(first, dir / "runs" / "f1" / "cmaes" / "run-0000.json");
  // Another experiment's record in an expected place: checked like --resume.
  json other = json::parse(read_text(run_file_path(dir, "f8", "pso", 1)));
  other["seed"] = other["seed"].get<std::uint64_t>() + 1;
  std::ofstream(run_file_path(dir, "f8", "pso", 1)) << other.dump();

  const LoadedResults r = load_results(dir);
  EXPECT_EQ(r.expected, 8u);
  EXPECT_EQ(r.records.size(), 7u);
  ASSERT_EQ(r.missing.size(), 1u);
  EXPECT_EQ(r.missing[0], "f8/pso/1");
  EXPECT_EQ(r.ignored.size(), 6u);
  auto named = [&](const std::string& part) {
    for (const auto& i : r.ignored)
      if (i.find(part) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(named("run-0000 (copy).json"));
  EXPECT_TRUE(named("backup.json"));
  EXPECT_TRUE(named("old/run-0000.json"));
  EXPECT_TRUE(named("run-0005.json"));
  EXPECT_TRUE(named("cmaes/run-0000.json"));
  EXPECT_TRUE(named("another experiment"));
  EXPECT_FALSE(r.complete());
  EXPECT_EQ(export_csv(dir), 7u);
  const json s = compute_report_stats(dir);
  EXPECT_EQ(s["run_files"], 7);
  EXPECT_EQ(s["ignored_files"].size(), 6u);
  fs::remove_all(dir);
}

TEST(ReportCsv, PrecisionColumnsAndShortestRoundTripNumbers) {
  const fs::path dir = run_small_suite("csv");
  export_csv(dir);
  std::istringstream runs(read_text(dir / "runs.csv"));
  std::string header;
  std::getline(runs, header);
  const auto columns = split(header);
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return i;
    ADD_FAILURE() << "no column " << name << " in " << header;
    return std::size_t{0};
  };
  const std::size_t c_dim = column("dimension"), c_fun = column("function"),
                    c_inst = column("instance"), c_fopt = column("f_opt"),
                    c_prec = column("precision"), c_best = column("best_value"),
                    c_problem = column("problem"), c_opt = column("optimizer"),
                    c_run = column("run");
  std::string line;
  int rows = 0;
  while (std::getline(runs, line)) {
    const auto cells = split(line);
    ++rows;
    EXPECT_EQ(cells[c_dim], "2");
    EXPECT_EQ(cells[c_inst], "1");
    EXPECT_EQ(cells[c_fun], cells[c_problem] == "f1" ? "1" : "8");
    const auto record = read_run_record(
        run_file_path(dir, cells[c_problem], cells[c_opt], std::stoi(cells[c_run])));
    ASSERT_TRUE(record);
    // Shortest round trip, parsed locale-free: the same double, bit for bit.
    double best = 0, fopt = 0, precision = 0;
    const std::string& b = cells[c_best];
    std::from_chars(b.data(), b.data() + b.size(), best);
    std::from_chars(cells[c_fopt].data(), cells[c_fopt].data() + cells[c_fopt].size(), fopt);
    std::from_chars(cells[c_prec].data(), cells[c_prec].data() + cells[c_prec].size(), precision);
    EXPECT_EQ(best, record->result.best_value);
    EXPECT_EQ(b, round_trip_number(record->result.best_value));
    EXPECT_LE(b.size(), 24u);
    EXPECT_EQ(precision, best - fopt);
    EXPECT_GE(precision, 0.0);
  }
  EXPECT_EQ(rows, 8);
  EXPECT_EQ(round_trip_number(0.1), "0.1");
  EXPECT_EQ(round_trip_number(1e-300), "1e-300");
  std::istringstream convergence(read_text(dir / "convergence.csv"));
  std::getline(convergence, header);
  EXPECT_EQ(header, "run_id,problem,optimizer,run,evaluation,best,precision");
  fs::remove_all(dir);
}

TEST(ReportStats, SdOfOneRunIsUndefinedAndContextAndBestDesignAreReported) {
  const fs::path dir = run_small_suite("one", 1);
  const json s = compute_report_stats(dir);
  for (const auto& p : s["problems"])
    for (const auto& o : p["optimizers"]) {
      EXPECT_TRUE(o["sd"].is_null());
      EXPECT_EQ(o["best_design"]["x"].size(), 2u);
      EXPECT_FALSE(o["all_penalty"].get<bool>());  // bbob describes no outcome
    }
  for (const char* key : {"date_utc", "cpu_model", "hardware_threads", "load_average"})
    EXPECT_TRUE(s["context"].contains(key)) << key;
  EXPECT_EQ(s["context"]["date_utc"].get<std::string>().back(), 'Z');
  fs::remove_all(dir);
}

TEST(ReportStats, AggregatedEcdfErtAndFixedBudget) {
  const fs::path dir = run_small_suite("aggregated");
  const json a = compute_report_stats(dir)["aggregated"];
  ASSERT_FALSE(a.is_null());
  ASSERT_EQ(a["dimensions"].size(), 1u);
  const json& d = a["dimensions"][0];
  EXPECT_EQ(d["dimension"], 2);
  EXPECT_EQ(d["functions"], 2);
  const auto xs = d["ecdf"]["x_evaluations_per_dimension"].get<std::vector<double>>();
  EXPECT_DOUBLE_EQ(xs.front(), 1.0);
  EXPECT_GE(xs.back() * 2.0, 150.0);  // reaches the budget of 150 D
  const auto vb = d["ecdf"]["virtual_best"].get<std::vector<double>>();
  for (const auto& [label, curve] : d["ecdf"]["optimizers"].items()) {
    const auto c = curve.get<std::vector<double>>();
    ASSERT_EQ(c.size(), xs.size());
    for (std::size_t k = 0; k < c.size(); ++k) {
      EXPECT_GE(c[k], 0.0);
      EXPECT_LE(c[k], 1.0);
      if (k > 0) {
        EXPECT_GE(c[k], c[k - 1]) << label;  // an ECDF never decreases
      }
    }
  }
  ASSERT_EQ(vb.size(), xs.size());
  for (std::size_t k = 1; k < vb.size(); ++k) EXPECT_GE(vb[k], vb[k - 1]);
  EXPECT_LE(vb.back(), 1.0);
  EXPECT_GT(vb.back(), 0.0);       // f1 at 1e2 is reached at the first evaluation
  ASSERT_EQ(d["ert"].size(), 4u);  // 2 functions x 2 optimisers
  for (const auto& row : d["ert"])
    for (const auto& t : row["targets"]) {
      if (t["ert"].is_null()) {
        EXPECT_EQ(t["successes"], 0);
        continue;
      }
      EXPECT_FALSE(t["ert_q10"].is_null());
      EXPECT_LE(t["ert_q10"].get<double>(), t["ert"].get<double>() * (1 + 1e-12) + 300.0);
    }
  // Deterministic bootstrap: the same ranges every time.
  EXPECT_EQ(compute_report_stats(dir)["aggregated"]["dimensions"][0]["ert"], d["ert"]);
  // Fixed budget: 10 D and 100 D fit the 150 D budget, 1000 D does not.
  for (const auto& row : d["fixed_budget"]) {
    EXPECT_FALSE(row["at"][0]["median_precision"].is_null());
    EXPECT_FALSE(row["at"][1]["median_precision"].is_null());
    EXPECT_TRUE(row["at"][2]["median_precision"].is_null());
    EXPECT_GE(row["at"][0]["median_precision"].get<double>(),
              row["at"][1]["median_precision"].get<double>());
  }
  fs::remove_all(dir);
}

TEST(ReportFigures, AFailedPlotLeavesNoStaleFigureOrLink) {
  const fs::path dir = run_small_suite("figures");
  fs::create_directories(dir / "figures");
  std::ofstream(dir / "figures" / "convergence.png") << "old";
  std::ofstream(dir / "figures" / "ecdf_aggregated_d2.png") << "old";
  const fs::path script = dir / "failing_plot.py";
  std::ofstream(script) << "import sys\nsys.exit(1)\n";
  ReportOptions options;
  options.plot_script = script.string();
  const ReportOutcome outcome = write_report(dir, options);
  EXPECT_FALSE(outcome.figures);
  EXPECT_FALSE(fs::exists(dir / "figures" / "convergence.png"));
  EXPECT_FALSE(fs::exists(dir / "figures" / "ecdf_aggregated_d2.png"));
  const std::string md = read_text(dir / "report.md");
  EXPECT_EQ(md.find("](figures/"), std::string::npos);
  EXPECT_NE(md.find("Figures were not produced"), std::string::npos);
  fs::remove_all(dir);
}

TEST(FriedmanTies, TieCorrectedAsRAndScipy) {
  // R: friedman.test(matrix(c(1,2,3, 2,1,3, 1,1,3, 3,3,1, 1,2,2, 2,3,1), 6, byrow = TRUE))
  // statistic 12 sum (R_j - n(k+1)/2)^2 / (n k (k+1) - sum(t^3 - t)/(k-1)), here
  // evaluated in that form: 1.2380952380952381; uncorrected 1.0833333333333333.
  const auto f =
      stats::friedman({{1, 2, 3}, {2, 1, 3}, {1, 1, 3}, {3, 3, 1}, {1, 2, 2}, {2, 3, 1}});
  EXPECT_NEAR(f.chi_square, 1.2380952380952381, 1e-12);
  EXPECT_NEAR(f.chi_square_uncorrected, 1.0833333333333333, 1e-12);
  EXPECT_NEAR(f.tie_correction, 1.0 - 18.0 / (6 * 3 * 8), 1e-15);  // three tied pairs
  EXPECT_FALSE(f.warning.empty());                                 // 6 problems: too few
  // Without ties nothing changes (Demšar's example keeps 9.28 above).
  const auto g = stats::friedman({{1, 2, 3},
                                  {1, 2, 3},
                                  {1, 3, 2},
                                  {2, 1, 3},
                                  {1, 2, 3},
                                  {1, 2, 3},
                                  {1, 2, 3},
                                  {3, 1, 2},
                                  {1, 2, 3},
                                  {1, 2, 3},
                                  {2, 1, 3}});
  EXPECT_DOUBLE_EQ(g.chi_square, g.chi_square_uncorrected);
  EXPECT_TRUE(g.warning.empty());  // 11 problems
}

}  // namespace
}  // namespace optbench
