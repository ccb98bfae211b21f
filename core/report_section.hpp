#pragma once
// A section of `optbench report` contributed by a problem family (the
// contract; the registry that the report reads is problems/report_sections.hpp,
// and a plugin adds one through PluginHost::add_report_section).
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

}  // namespace optbench
