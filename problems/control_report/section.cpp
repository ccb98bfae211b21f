#include "section.hpp"

#include "controller_report.hpp"

namespace optbench::control_report {
namespace {

using nlohmann::json;

json summary_of(const json& description) {
  const json* block = controller_block(description);
  return block ? controller_summary(*block) : json();
}

// step_responses.csv: the simulated step responses of every best design that
// is a controller; empty when there is none.
std::string step_responses_csv(const json& stats) {
  std::string csv = "problem,optimizer,experiment,output,time,value\n";
  bool any = false;
  for (const auto& p : stats["problems"])
    for (const auto& o : p["optimizers"]) {
      const json& best = o["best_design"];
      if (!best.contains("description") || !best.contains("controller")) continue;
      const json* block = controller_block(best["description"]);
      if (!block) continue;
      append_step_csv(csv, p["label"], o["label"],
                      step_responses(*block, best["controller"]["response_samples"].get<int>()));
      any = true;
    }
  return any ? csv : std::string();
}

}  // namespace

ReportSection controller_section() {
  ReportSection s;
  s.name = "controller";
  s.best_design_summary = summary_of;
  s.data_file = "step_responses.csv";
  s.data = step_responses_csv;
  s.markdown = best_controller_markdown;
  return s;
}

}  // namespace optbench::control_report
