#pragma once
// The control problems' report section (problems/report_sections.hpp):
// for best designs that carry a controller block (helicopter, lqi-tuning),
// stats.json's best_design.controller (step metrics, controller_summary),
// DIR/step_responses.csv (the simulated step responses the figures draw)
// and report.md's "Best controller per optimiser".
#include "../report_sections.hpp"

namespace optbench::control_report {

ReportSection controller_section();

}  // namespace optbench::control_report
