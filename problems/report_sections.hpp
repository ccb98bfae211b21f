#pragma once
// The report's sections contributed by problem families: what `optbench
// report` adds to stats.json, to the results directory and to report.md for
// the problems of one family (the control problems' "Best controller"
// section, problems/control_report/). The harness's report is generic: it
// calls every registered section in registration order; a section that finds
// nothing of its own in the statistics adds nothing. Built-in sections are
// listed in report_sections.cpp (one line each); a program linking optbench
// adds its own with register_report_section before the report is written.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace optbench {

struct ReportSection {
  std::string name;  // unique, e.g. "controller"
  // What stats.json keeps of a best design, as best_design[name]:
  // `description` is the problem's description of the best point; null: the
  // section has nothing to say of it (no field is written).
  std::function<nlohmann::json(const nlohmann::json& description)> best_design_summary;
  // A data file of the results directory drawn on by the figures
  // (scripts/report.py), written before they are drawn: its name under DIR
  // and its content from stats.json; an empty content removes the file, so
  // none is stale. No file when `data_file` is empty.
  std::string data_file;
  std::function<std::string(const nlohmann::json& stats)> data;
  // The section's Markdown in report.md (after the best designs), from
  // stats.json and the stems of the figures drawn; empty: no section.
  std::function<std::string(const nlohmann::json& stats,
                            const std::vector<std::string>& figure_files)>
      markdown;
};

// Every section, built-in first, then those registered, in that order.
[[nodiscard]] const std::vector<ReportSection>& report_sections();

// Adds a section (ConfigError if the name is taken or a function is missing).
// Call before reports are written.
void register_report_section(ReportSection section);

}  // namespace optbench
