// Report sections contributed from outside the harness
// (problems/report_sections.hpp): the built-in control section is
// registered, a registered section adds its field to the best designs of
// stats.json, its data file and its Markdown to the report, and a section
// with nothing to say removes its stale file. An executable of its own: the
// section registered here must not reach the other report tests.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../harness/report.hpp"
#include "../../harness/suite.hpp"
#include "../../problems/report_sections.hpp"
#include "tests/support/quiet_suite.hpp"
#include "tests/support/source_dir.hpp"
#include "tests/support/text_file.hpp"

namespace optbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using optbench::testing::read_text;

using optbench::testing::source_dir;

// A section that keeps the outcome of every described best design, lists
// them in a CSV and says how many in its Markdown.
ReportSection outcome_section() {
  ReportSection s;
  s.name = "outcome-test";
  s.best_design_summary = [](const json& description) {
    return description.contains("outcome") ? json{{"outcome", description["outcome"]}} : json();
  };
  s.data_file = "outcomes.csv";
  s.data = [](const json& stats) {
    std::string csv;
    for (const auto& p : stats["problems"])
      for (const auto& o : p["optimizers"])
        if (o["best_design"].contains("outcome-test"))
          csv += p["label"].get<std::string>() + "," + o["label"].get<std::string>() + "," +
                 o["best_design"]["outcome-test"]["outcome"].get<std::string>() + "\n";
    return csv.empty() ? csv : "problem,optimizer,outcome\n" + csv;
  };
  s.markdown = [](const json& stats, const std::vector<std::string>&) {
    std::size_t n = 0;
    for (const auto& p : stats["problems"])
      for (const auto& o : p["optimizers"]) n += o["best_design"].contains("outcome-test");
    return n ? "## Outcomes (test section)\n\n" + std::to_string(n) + " best designs.\n\n"
             : std::string();
  };
  return s;
}

fs::path run(const std::string& name, const std::string& problems) {
  const fs::path dir = fs::temp_directory_path() / ("optbench_report_sections_" + name);
  fs::remove_all(dir);
  const Suite suite = parse_suite(json::parse(R"({
    "name": "report-sections-test", "master_seed": 5, "runs": 2,
    "budget": {"evaluations": 60}, "problems": )" +
                                              problems + R"(,
    "optimizers": [{"label": "de", "name": "de"}, {"label": "rs", "name": "random"}]})"));
  return testing::run_quiet_suite(suite, dir);
}

TEST(ReportSections, ControllerSectionIsBuiltInAndNamesMustBeUniqueAndComplete) {
  ASSERT_FALSE(report_sections().empty());
  EXPECT_EQ(report_sections().front().name, "controller");
  EXPECT_EQ(report_sections().front().data_file, "step_responses.csv");
  EXPECT_THROW(register_report_section(report_sections().front()), ConfigError);
  ReportSection incomplete;
  incomplete.name = "incomplete";
  EXPECT_THROW(register_report_section(incomplete), ConfigError);
  ReportSection unnamed = outcome_section();
  unnamed.name.clear();
  EXPECT_THROW(register_report_section(unnamed), ConfigError);
}

TEST(ReportSections, ARegisteredSectionAddsItsFieldFileAndMarkdown) {
  if (report_sections().back().name != "outcome-test") register_report_section(outcome_section());
  const std::string plant =
      (source_dir() / "models" / "plants" / "dc-motor-position.json").string();
  const fs::path dir =
      run("control",
          R"([{"label": "dc", "name": "lqi-tuning", "options": {"plant": ")" + plant + R"("}}])");
  ReportOptions options;
  options.plots = false;
  write_report(dir, options);
  const json s = json::parse(read_text(dir / "stats.json"));
  for (const auto& o : s["problems"][0]["optimizers"]) {
    EXPECT_EQ(o["best_design"]["outcome-test"]["outcome"],
              o["best_design"]["description"]["outcome"]);
    EXPECT_TRUE(o["best_design"].contains("controller"));  // the built-in section still runs
  }
  const std::string csv = read_text(dir / "outcomes.csv");
  EXPECT_EQ(csv.rfind("problem,optimizer,outcome\ndc,de,", 0), 0u) << csv;
  const std::string md = read_text(dir / "report.md");
  const auto controller = md.find("## Best controller per optimiser");
  const auto ours = md.find("## Outcomes (test section)\n\n2 best designs.");
  ASSERT_NE(controller, std::string::npos);
  ASSERT_NE(ours, std::string::npos);
  EXPECT_LT(controller, ours);  // registration order
  EXPECT_TRUE(fs::exists(dir / "step_responses.csv"));
}

TEST(ReportSections, ASectionWithNothingToSayRemovesItsStaleFile) {
  if (report_sections().back().name != "outcome-test") register_report_section(outcome_section());
  const fs::path dir = run(
      "bbob",
      R"([{"label": "f1", "name": "bbob", "options": {"function": 1, "instance": 1, "dimension": 2}}])");
  std::ofstream(dir / "outcomes.csv") << "stale\n";
  std::ofstream(dir / "step_responses.csv") << "stale\n";
  ReportOptions options;
  options.plots = false;
  write_report(dir, options);
  EXPECT_FALSE(fs::exists(dir / "outcomes.csv"));
  EXPECT_FALSE(fs::exists(dir / "step_responses.csv"));
  EXPECT_EQ(read_text(dir / "report.md").find("test section"), std::string::npos);
}

}  // namespace
}  // namespace optbench
