#pragma once
// The "Best controller" part of a report of a control suite. A control
// problem's describe(x) carries a controller block (format
// "optbench-controller/1", written by the helicopter and lqi-tuning problems):
// the weights that produced it, named gain matrices, the closed loop as
// continuous (A_cl, B_cl, C_cl, D_cl) and ZOH-discretised (Phi, Gamma, at dt)
// state-space matrices and, where the problem computes them, step metrics
// (`step_info`) and loop-at-a-time margins (`margins`). This file reads such
// a block back: it simulates the discrete closed loop's unit step responses
// (one per reference, the on-axis tracked output), measures them with
// python-control's step_info definitions where the block has no metrics of
// its own, and writes the report's Markdown section and the figure data.
//
// Step metric definitions: python-control 0.9, control.step_info (RiseTime
// 10-90 % of the steady-state value, SettlingTime into the 2 % band and
// staying there, SettlingMin/SettlingMax after the rise, Overshoot and
// Undershoot in % of the steady-state value, Peak = max |y|, PeakTime,
// SteadyStateValue = the loop's DC gain C (I - Phi)^-1 Gamma).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace optbench {

// description["controller"] when it is an optbench-controller/1 object with
// the matrices the report needs (Phi, Gamma, C_cl), else nullptr.
const nlohmann::json* controller_block(const nlohmann::json& description);

struct StepResponse {
  std::string experiment;  // the reference stepped (a column name of Gamma)
  std::string output;      // the on-axis output (a row name of C_cl)
  double dt = 0;
  std::vector<double> value;  // y(k dt), k = 0 .. samples
  double steady_state = 0;    // DC gain of that reference to that output
};

// Samples of the step responses: 8 time constants of the slowest mode of Phi
// (so the 2 % band is reached, ~4 time constants, with the tail shown),
// between 100 and 10000 samples; 10000 when Phi is not stable.
int step_samples(const nlohmann::json& controller);

// Unit step of each reference j from rest: x[k+1] = Phi x[k] + Gamma e_j,
// y = row j of C_cl times x (tracked outputs come first in C_cl's rows).
std::vector<StepResponse> step_responses(const nlohmann::json& controller, int samples);

// python-control's step_info of one response, with its names (RiseTime,
// SettlingTime, SettlingMin, SettlingMax, Overshoot, Undershoot, Peak,
// PeakTime, SteadyStateValue) plus "experiment" and "output"; null for a
// metric that is undefined (e.g. never settled within the horizon).
nlohmann::json step_info(const StepResponse& response, double settling_threshold = 0.02,
                         double rise_low = 0.1, double rise_high = 0.9);

// What stats.json keeps of a best design's controller: the step metrics (the
// block's own when it has them, else measured on step_responses), where they
// came from, and the horizon of the simulated responses.
nlohmann::json controller_summary(const nlohmann::json& controller);

// DIR/step_responses.csv rows for one design (columns
// problem,optimizer,experiment,output,time,value): the simulated responses.
void append_step_csv(std::string& csv, const std::string& problem, const std::string& optimizer,
                     const std::vector<StepResponse>& responses);

// The report's "Best controller" section from stats.json (problems whose best
// designs carry a controller block); empty when there are none.
// `figure_files` are the stems of the figures drawn (step_responses_<label>).
std::string best_controller_markdown(const nlohmann::json& stats,
                                     const std::vector<std::string>& figure_files);

}  // namespace optbench
