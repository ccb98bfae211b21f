#pragma once
// JSON forms of the pieces of a controller block (format
// "optbench-controller/1", written by the control problems' describe() and
// read by the report): a matrix with named rows and columns, step metrics
// under python-control's names, loop-at-a-time margins. One writer for every
// control problem, so their blocks have one schema. Non-finite numbers are
// written as null (JSON has no inf or NaN).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "margins.hpp"
#include "step_info.hpp"

namespace optbench::control {

nlohmann::json finite_or_null(double x);

// {"rows": [...], "columns": [...], "values": [[...], ...]}
nlohmann::json named_matrix(const Matrix& m, const std::vector<std::string>& rows,
                            const std::vector<std::string>& columns);
// The matrix of a named_matrix block, from its "values" (0 x 0 when empty).
Matrix named_matrix_values(const nlohmann::json& named);

// {"experiment", "output", RiseTime, SettlingTime, ..., SteadyStateValue}
nlohmann::json step_info_json(const StepInfo& s, const std::string& experiment,
                              const std::string& output);

// One entry per input: classical gain margins (factors and dB), phase margin,
// crossover frequencies (phase_crossover_rad_s the limiting gain margin's,
// nearest 0 dB; phase_crossover_upper_rad_s and _lower_rad_s each margin's;
// 0 where there is none), and the balanced disk margin (alpha, disk gain
// margins as factors and dB, disk phase margin, peak frequency).
nlohmann::json loop_margins_json(const std::vector<LoopMargins>& margins,
                                 const std::vector<std::string>& inputs);

// The "conventions" object every controller block carries: the integrator
// sign (optbench's x_i' = y - r is the opposite of MATLAB's `lqi`, x_i' =
// r - y, so MATLAB's K_i is -K_i: the "*_matlab" matrices), how the loop
// margins follow from the exported matrices, and what null means.
nlohmann::json controller_conventions();

// `gain` with the columns `from`..`from + count - 1` (integrator states)
// negated: the gain for integrators x_i' = r - y (MATLAB's `lqi`).
Matrix matlab_integrator_sign(Matrix gain, Eigen::Index from, Eigen::Index count);

}  // namespace optbench::control
