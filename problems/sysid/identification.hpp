#pragma once
// The identification pipeline of Ma, Wu & Ding 2017 section 2.2 as optbench
// runs it: for each sub-model in turn (attitude first, since the other two
// use its flapping states), a global search on one cost, then a
// Levenberg–Marquardt refinement from the best point (first on the search
// cost, then on the refine cost if it differs), with standard errors; and validation by simulation
// on records kept out of the fit.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "../../core/problem.hpp"
#include "../helicopter/model.hpp"
#include "flight_record.hpp"
#include "levenberg_marquardt.hpp"
#include "submodel.hpp"

namespace optbench::sysid {

// Runs a global optimiser on the problem and returns its best point. Given
// by the caller (the harness, from the optimiser registry), so this layer
// stays free of optimisers.
using GlobalSearch = std::function<Vector(const Problem& problem, std::uint64_t seed)>;

struct IdentifyOptions {
  Cost search_cost = Cost::prediction_error;
  Cost refine_cost = Cost::output_error;
  int passes = 1;  // eq. (2) smoothing passes on measured outputs
  std::vector<SubModel> stages = {SubModel::attitude, SubModel::velocity, SubModel::heave_yaw};
  // Supplies every parameter of a sub-model not in `stages`, and the model's name.
  heli::Model prior = heli::mettler_r50();
  LmOptions lm;
  std::uint64_t seed = 1;
  // Checked after each global search and inside every Levenberg-Marquardt
  // fit; true makes identify throw Interrupted (nothing half-identified is
  // returned). The CLI passes the SIGINT/SIGTERM flag.
  std::function<bool()> stop;
};

// What identify and validate throw when their `stop` asked them to end.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("stopped before the end") {}
};

struct StageReport {
  SubModel sub_model = SubModel::attitude;
  std::vector<std::string> names;
  Vector search_x;
  double search_value = 0.0;  // search_cost at search_x
  LmResult search_refined;    // LM on search_cost from search_x (when the costs differ)
  LmResult refined;           // LM on refine_cost, from search_refined.x (or search_x)
};

struct IdentifyReport {
  heli::Model model;
  std::vector<StageReport> stages;
};

IdentifyReport identify(const std::vector<FlightRecord>& records, const IdentifyOptions& options,
                        const GlobalSearch& search);

// Fit in %, as MATLAB's `compare`: 100 (1 - ||y - yhat|| / ||y - mean(y)||).
double nrmse_fit_percent(const Eigen::VectorXd& measured, const Eigen::VectorXd& model);

struct ChannelFit {
  std::string channel;
  double fit_percent = 0.0;  // -inf if the simulation diverged
};
struct RecordValidation {
  std::string origin;
  std::vector<ChannelFit> fits;  // phi theta p q (attitude), u v (velocity), w r (heave-yaw)
  // time, then measured (as recorded) and simulated phi, theta, r: 7 columns
  // (first record only, and only with ValidateOptions::figure_trace; else empty).
  Eigen::MatrixXd figure_trace;
};

struct ValidateOptions {
  bool figure_trace = true;  // fill the first record's figure_trace
  // Checked before each simulation; true makes validate throw Interrupted.
  std::function<bool()> stop;
};

// Output-error simulation of each sub-model with the recorded inputs (and,
// for the measured signals a sub-model takes as inputs, the records'
// smoothed measurements), compared with the measured outputs as recorded.
// Memory: the records (14 doubles per sample, read by read_flight_records)
// plus, per sample, about 20 doubles of one sub-model's data and simulation
// at a time, and 7 of the first record's figure trace (README.md).
std::vector<RecordValidation> validate(const heli::Model& model,
                                       const std::vector<FlightRecord>& records, int passes,
                                       const ValidateOptions& options = {});

}  // namespace optbench::sysid
