// A results directory whose suite names an optimiser this process has not
// registered (a Python optimiser, a plugin's that is not loaded): `report`,
// `export` and `status` read it from the run files and suite.json alone and
// give the numbers of the same directory with a registered optimiser; `run
// --resume` still refuses it, naming the entry. Starts the optbench
// executable.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "../../harness/atomic_file.hpp"
#include "../../harness/json_io.hpp"
#include "../../harness/report.hpp"
#include "../../harness/run_record.hpp"
#include "../../harness/suite.hpp"
#include "tests/support/quiet_suite.hpp"

namespace optbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string text_of(const fs::path& path) { return read_text_file("test file", path); }

int optbench_cli(const std::string& args, const fs::path& out) {
  const std::string command =
      "'" + std::string(OPTBENCH_BIN) + "' " + args + " > '" + out.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Renames the optimiser "de" to the unregistered name "es11-run" in suite.json
// and in every run file (labels, hence seeds and paths, are unchanged).
void rename_optimizer(const fs::path& dir) {
  json suite = json::parse(text_of(dir / "suite.json"));
  for (auto& o : suite["optimizers"])
    if (o["name"] == "de") o["name"] = "es11-run";
  write_file_atomically(dir / "suite.json", suite.dump(2) + "\n");
  for (const auto& e : fs::recursive_directory_iterator(dir / "runs")) {
    if (e.path().extension() != ".json") continue;
    json run = json::parse(text_of(e.path()));
    if (run["optimizer"]["name"] == "de") run["optimizer"]["name"] = "es11-run";
    write_file_atomically(e.path(), run.dump() + "\n");
  }
}

// stats.json without what differs between two reports of the same runs.
json comparable(json stats) {
  stats.erase("context");
  stats.erase("run_hosts");
  stats.erase("build");
  return stats;
}

TEST(UnregisteredOptimizer, ReportExportAndStatusReadTheRunFilesAlone) {
  const fs::path base = fs::temp_directory_path() / "optbench_unregistered_reader_test";
  fs::remove_all(base);
  const Suite suite = parse_suite(json::parse(R"({
    "name": "readers", "master_seed": 5, "runs": 3, "budget": {"evaluations": 200},
    "target_precisions": [10, 1e-2],
    "problems": [{"label": "f{function}-i{instance}", "name": "bbob",
                  "grid": {"function": [1, 3], "instance": [1, 2], "dimension": [2]}}],
    "optimizers": [{"label": "es", "name": "de", "parameters": {"F": 0.7}},
                   {"label": "pso", "name": "pso"}]
  })"));
  const fs::path registered = testing::run_quiet_suite(suite, base / "registered");
  fs::copy(registered, base / "unregistered", fs::copy_options::recursive);
  const fs::path dir = base / "unregistered";
  rename_optimizer(dir);
  ASSERT_NE(text_of(dir / "suite.json").find("es11-run"), std::string::npos);

  for (const fs::path& d : {registered, dir}) {
    EXPECT_EQ(optbench_cli("report '" + d.string() + "' --no-plots", base / "out"), 0)
        << d << ": " << text_of(base / "out");
    EXPECT_EQ(optbench_cli("export '" + d.string() + "' --format ioh", base / "out"), 0)
        << d << ": " << text_of(base / "out");
    EXPECT_EQ(optbench_cli("status '" + d.string() + "'", base / "out"), 0)
        << d << ": " << text_of(base / "out");
  }
  EXPECT_NE(text_of(base / "out").find("24 runs"), std::string::npos) << text_of(base / "out");
  // The same numbers: stats.json apart from the optimiser's name and when it
  // was made, runs.csv apart from the optimizer_name column.
  json a = comparable(json::parse(text_of(registered / "stats.json")));
  json b = comparable(json::parse(text_of(dir / "stats.json")));
  std::string a_text = a.dump(), b_text = b.dump();
  for (std::size_t at = 0; (at = b_text.find("es11-run", at)) != std::string::npos;)
    b_text.replace(at, 8, "de");
  EXPECT_EQ(a_text, b_text);
  std::string runs_a = text_of(registered / "runs.csv"), runs_b = text_of(dir / "runs.csv");
  for (std::size_t at = 0; (at = runs_b.find(",es11-run,", at)) != std::string::npos;)
    runs_b.replace(at, 10, ",de,");
  EXPECT_EQ(runs_a, runs_b);
  // The IOHprofiler meta file names the optimiser in algorithm.info only.
  std::string ioh_b = text_of(dir / "ioh" / "es" / "IOHprofiler_f3_Rastrigin.json");
  ASSERT_NE(ioh_b.find("\"es11-run {"), std::string::npos);
  ioh_b.replace(ioh_b.find("\"es11-run {") + 1, 8, "de");
  EXPECT_EQ(text_of(registered / "ioh" / "es" / "IOHprofiler_f3_Rastrigin.json"), ioh_b);
  // Running needs the optimiser: --resume refuses, naming the entry.
  EXPECT_EQ(optbench_cli("run '" + (dir / "suite.json").string() + "' --out '" + dir.string() +
                             "' --resume --quiet",
                         base / "out"),
            2);
  EXPECT_NE(text_of(base / "out").find("suite.optimizers[0].name"), std::string::npos)
      << text_of(base / "out");
  fs::remove_all(base);
}

}  // namespace
}  // namespace optbench
