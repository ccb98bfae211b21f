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

#include "../core/report_section.hpp"

namespace optbench {

// Every section, built-in first, then those registered, in that order.
[[nodiscard]] const std::vector<ReportSection>& report_sections();

// Adds a section (ConfigError if the name is taken or a function is missing).
// Call before reports are written.
void register_report_section(ReportSection section);

}  // namespace optbench
