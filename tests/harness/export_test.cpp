// IOHprofiler and COCO exports of a small bbob suite: the files IOHanalyzer
// and cocopp read, checked field by field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "../../harness/export_coco.hpp"
#include "../../harness/export_ioh.hpp"
#include "../../harness/report.hpp"
#include "../../harness/runner.hpp"
#include "../../harness/suite.hpp"
#include "tests/support/quiet_suite.hpp"
#include "tests/support/text_file.hpp"

namespace optbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using optbench::testing::read_text;

fs::path small_suite(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("optbench_export_test_" + name);
  fs::remove_all(dir);
  const Suite suite = parse_suite(json::parse(R"({
    "name": "export-test", "master_seed": 3, "runs": 1,
    "budget": {"evaluations_per_dimension": 100},
    "problems": [{"label": "f{function}-i{instance}-d{dimension}", "name": "bbob",
                  "grid": {"function": [1, 8], "instance": [1, 2], "dimension": [2, 3]}}],
    "optimizers": [{"label": "de", "name": "de"}]
  })"));
  return testing::run_quiet_suite(suite, dir);
}

TEST(ExportIoh, MetaFileAndDatFilesAsTheAnalyzerLoggerWritesThem) {
  const fs::path dir = small_suite("ioh");
  const LoadedResults r = load_results(dir);
  EXPECT_EQ(export_ioh(r, dir / "ioh"), 8u);
  const fs::path meta_path = dir / "ioh" / "de" / "IOHprofiler_f8_Rosenbrock.json";
  ASSERT_TRUE(fs::exists(meta_path));
  const json meta = json::parse(read_text(meta_path));
  EXPECT_EQ(meta["function_id"], 8);
  EXPECT_EQ(meta["function_name"], "Rosenbrock");
  EXPECT_EQ(meta["maximization"], false);
  EXPECT_EQ(meta["suite"], "export-test");
  EXPECT_EQ(meta["algorithm"]["name"], "de");
  EXPECT_EQ(meta["attributes"], json({"evaluations", "raw_y"}));
  ASSERT_EQ(meta["scenarios"].size(), 2u);
  EXPECT_EQ(meta["scenarios"][0]["dimension"], 2);
  EXPECT_EQ(meta["scenarios"][0]["path"], "data_f8_Rosenbrock/IOHprofiler_f8_DIM2.dat");
  ASSERT_EQ(meta["scenarios"][1]["runs"].size(), 2u);
  const json& run = meta["scenarios"][1]["runs"][1];
  EXPECT_EQ(run["instance"], 2);
  EXPECT_EQ(run["evals"], 300);
  EXPECT_EQ(run["best"]["x"].size(), 3u);
  const auto record = read_run_record(run_file_path(dir, "f8-i2-d3", "de", 0));
  ASSERT_TRUE(record);
  const double f_opt = *problem_facts("bbob", R"({"function":8,"instance":2,"dimension":3})").f_opt;
  EXPECT_EQ(run["best"]["y"].get<double>(), record->result.best_value - f_opt);  // f - f_opt
  // .dat: per run the header, then strictly improving raw_y at increasing
  // evaluations, and the last evaluation (the budget) repeating the best.
  std::istringstream dat(
      read_text(dir / "ioh" / "de" / "data_f8_Rosenbrock" / "IOHprofiler_f8_DIM3.dat"));
  std::string line;
  int headers = 0;
  long last_e = 0;
  double last_y = 0;
  while (std::getline(dat, line)) {
    if (line == "evaluations raw_y") {
      ++headers;
      last_e = 0;
      continue;
    }
    std::istringstream fields(line);
    long e = 0;
    double y = 0;
    ASSERT_TRUE(fields >> e >> y) << line;
    std::string rest;
    EXPECT_FALSE(fields >> rest) << line;  // two columns only
    if (last_e > 0) {
      EXPECT_GT(e, last_e);
      if (e < 300)
        EXPECT_LT(y, last_y);
      else
        EXPECT_LE(y, last_y);
    }
    last_e = e;
    last_y = y;
  }
  EXPECT_EQ(headers, 2);
  EXPECT_EQ(last_e, 300);  // the run's last evaluation
  EXPECT_EQ(last_y, record->result.best_value - f_opt);
  fs::remove_all(dir);
}

// What IOHanalyzer computes from an IOHprofiler folder (R/DataSet.R,
// R/stats.R), written independently of optbench's statistics: per meta file
// and scenario, the .dat blocks of all runs (instances pooled) of one
// function and dimension; a run's first hit of a target is the first line with
// raw_y <= target (minimisation), its maxRT the evaluation count of its block's
// last line; ERT = (sum of first hits + sum of maxRT of runs without a hit)
// / number of hits ("SP" estimator).
struct AnalyzerRun {
  std::vector<std::pair<long, double>> lines;
  long max_rt() const { return lines.back().first; }
};
std::vector<AnalyzerRun> read_analyzer_dat(const fs::path& path) {
  std::istringstream dat(read_text(path));
  std::vector<AnalyzerRun> runs;
  std::string line;
  while (std::getline(dat, line)) {
    if (line == "evaluations raw_y") {
      runs.emplace_back();
      continue;
    }
    std::istringstream fields(line);
    long e = 0;
    double y = 0;
    if (!(fields >> e >> y) || runs.empty())
      ADD_FAILURE() << path << ": " << line;
    else
      runs.back().lines.emplace_back(e, y);
  }
  return runs;
}
double analyzer_ert(const std::vector<AnalyzerRun>& runs, double target, int* successes) {
  double total = 0;
  *successes = 0;
  for (const auto& run : runs) {
    long hit = -1;
    for (const auto& [e, y] : run.lines)
      if (y <= target) {
        hit = e;
        break;
      }
    if (hit >= 0) ++*successes;
    total += static_cast<double>(hit >= 0 ? hit : run.max_rt());
  }
  return *successes ? total / *successes : std::numeric_limits<double>::infinity();
}

TEST(ExportIoh, IohAnalyzersErtFromTheFilesEqualsTheReportsErt) {
  // Several instances per function (each its own f_opt) and budgets too small
  // for the finest targets, so pooling and the maxRT of unsuccessful runs count.
  const fs::path dir = fs::temp_directory_path() / "optbench_export_test_ioh_ert";
  fs::remove_all(dir);
  testing::run_quiet_suite(parse_suite(json::parse(R"({
    "name": "ioh-ert", "master_seed": 11, "runs": 2,
    "budget": {"evaluations_per_dimension": 150},
    "problems": [{"label": "f{function}-i{instance}-d{dimension}", "name": "bbob",
                  "grid": {"function": [1, 2, 8], "instance": [1, 2, 3], "dimension": [2, 3]}}],
    "optimizers": [{"label": "de", "name": "de"}, {"label": "random", "name": "random"}]
  })")),
                           dir);
  const LoadedResults r = load_results(dir);
  ASSERT_EQ(export_ioh(r, dir / "ioh"), 72u);
  const json stats = compute_report_stats(r);
  const json& aggregated = stats.at("aggregated");
  int cells = 0, finite = 0, infinite = 0, unsuccessful_runs = 0;
  for (const json& d : aggregated.at("dimensions"))
    for (const json& row : d.at("ert")) {
      const std::string function = row.at("function");  // "f8"
      const std::string opt = row.at("optimizer");
      const int fid = std::stoi(function.substr(1));
      const fs::path folder = dir / "ioh" / opt;
      fs::path meta_path;
      for (const auto& e : fs::directory_iterator(folder))
        if (e.path().filename().string().rfind("IOHprofiler_f" + std::to_string(fid) + "_", 0) ==
                0 &&
            e.path().extension() == ".json")
          meta_path = e.path();
      ASSERT_FALSE(meta_path.empty()) << function << " " << opt;
      const json meta = json::parse(read_text(meta_path));
      const json* scenario = nullptr;
      for (const json& sc : meta.at("scenarios"))
        if (sc.at("dimension") == d.at("dimension")) scenario = &sc;
      ASSERT_NE(scenario, nullptr);
      const auto runs = read_analyzer_dat(folder / scenario->at("path").get<std::string>());
      ASSERT_EQ(runs.size(), scenario->at("runs").size());
      ASSERT_EQ(runs.size(), 6u);  // 3 instances x 2 runs, pooled
      for (std::size_t i = 0; i < runs.size(); ++i) {
        // maxRT is the run's budget, as the meta file and the run file say.
        EXPECT_EQ(runs[i].max_rt(), scenario->at("runs")[i].at("evals").get<long>());
        EXPECT_EQ(runs[i].max_rt(), 150 * d.at("dimension").get<long>());
      }
      for (const json& t : row.at("targets")) {
        int successes = 0;
        const double ert = analyzer_ert(runs, t.at("precision").get<double>(), &successes);
        EXPECT_EQ(successes, t.at("successes").get<int>()) << function << " " << opt << " " << t;
        if (t.at("ert").is_null()) {
          EXPECT_TRUE(std::isinf(ert)) << function << " " << opt << " " << t;
          ++infinite;
        } else {
          EXPECT_EQ(ert, t.at("ert").get<double>()) << function << " " << opt << " " << t;
          ++finite;
        }
        unsuccessful_runs += static_cast<int>(runs.size()) - successes;
        ++cells;
      }
    }
  EXPECT_EQ(cells, 3 * 2 * 2 * 6);  // functions x dimensions x optimisers x precisions
  EXPECT_GT(finite, 0);
  EXPECT_GT(infinite, 0);
  EXPECT_GT(unsuccessful_runs, 0);
  fs::remove_all(dir);
}

TEST(ExportCoco, InfoDatAndTdatFilesInTheBbobFormat) {
  const fs::path dir = small_suite("coco");
  const LoadedResults r = load_results(dir);
  EXPECT_EQ(export_coco(r, dir / "coco"), 8u);
  const std::string info = read_text(dir / "coco" / "de" / "bbobexp_f1.info");
  std::istringstream lines(info);
  std::string l1, l2, l3;
  std::getline(lines, l1);
  std::getline(lines, l2);
  std::getline(lines, l3);
  EXPECT_EQ(l1.rfind("suite = 'bbob', funcId = 1, DIM = 2, Precision = 1.000e-08, algId = 'de'", 0),
            0u)
      << l1;
  EXPECT_EQ(l2, "%");
  EXPECT_TRUE(std::regex_match(
      l3, std::regex(
              R"(data_f1/bbobexp_f1_DIM2\.dat, 1:200\|\d\.\de[+-]\d\d, 2:200\|\d\.\de[+-]\d\d)")))
      << l3;
  std::string l4;
  std::getline(lines, l4);
  EXPECT_EQ(l4.rfind("suite = 'bbob', funcId = 1, DIM = 3,", 0), 0u) << l4;
  const auto record = read_run_record(run_file_path(dir, "f1-i1-d2", "de", 0));
  ASSERT_TRUE(record);
  const double f_opt = *problem_facts("bbob", R"({"function":1,"instance":1,"dimension":2})").f_opt;
  char fopt_text[64];
  std::snprintf(fopt_text, sizeof fopt_text, "%13.12e", f_opt);
  const std::string header =
      std::string("% f evaluations | g evaluations | best noise-free fitness - Fopt (") +
      fopt_text +
      ") + sum g_i+ | measured fitness | best measured fitness or single-digit g-values | x1 | "
      "x2...";
  for (const char* ext : {".dat", ".tdat"}) {
    std::istringstream data(
        read_text(dir / "coco" / "de" / "data_f1" / (std::string("bbobexp_f1_DIM2") + ext)));
    std::string line;
    std::getline(data, line);
    EXPECT_EQ(line, header) << ext;
    const std::regex row(
        R"((\d+) 0 ([+-]\d\.\d{9}e[+-]\d\d) ([+-]\d\.\d{9}e[+-]\d\d) ([+-]\d\.\d{9}e[+-]\d\d))");
    long first = -1, last = 0;
    double last_precision = 1e300;
    int rows = 0;
    while (std::getline(data, line)) {
      if (line[0] == '%') break;  // the next run (instance 2)
      std::smatch m;
      ASSERT_TRUE(std::regex_match(line, m, row)) << ext << ": " << line;
      const long e = std::stol(m[1]);
      const double precision = std::stod(m[2]);
      EXPECT_NEAR(precision, std::stod(m[4]) - f_opt, 1e-8 * std::fabs(f_opt) + 1e-9);
      EXPECT_LE(precision, last_precision);
      if (first < 0) first = e;
      EXPECT_GT(e, last);
      last = e;
      last_precision = precision;
      ++rows;
    }
    EXPECT_EQ(first, 1) << ext;
    if (std::string(ext) == ".tdat") {
      EXPECT_EQ(last, 200);  // the last evaluation
    }
    EXPECT_GT(rows, 2) << ext;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace optbench
