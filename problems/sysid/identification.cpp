#include "identification.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include "../../core/errors.hpp"
#include "../../core/rng.hpp"
#include "sysid_problem.hpp"

namespace optbench::sysid {

IdentifyReport identify(const std::vector<FlightRecord>& records, const IdentifyOptions& options,
                        const GlobalSearch& search) {
  IdentifyReport report;
  report.model = options.prior;
  LmOptions lm = options.lm;
  if (options.stop) lm.stop = options.stop;
  // Attitude first whatever the order given: the others need its flapping.
  std::vector<SubModel> order;
  for (auto s : {SubModel::attitude, SubModel::velocity, SubModel::heave_yaw})
    for (auto g : options.stages)
      if (g == s) {
        order.push_back(s);
        break;
      }
  std::uint64_t stage_seed = options.seed;
  for (SubModel s : order) {
    StageReport stage;
    stage.sub_model = s;
    for (auto n : submodel_parameters(s)) stage.names.emplace_back(n);
    const auto search_cost = std::make_shared<const SubModelCost>(s, options.search_cost, records,
                                                                  options.passes, report.model);
    const SubModelProblem problem(search_cost);
    stage.search_x = search(problem, splitmix64(stage_seed));
    if (options.stop && options.stop()) throw Interrupted();
    stage.search_value = search_cost->cost(stage.search_x);
    auto least_squares = [&s](const SubModelCost& c) {
      LeastSquares ls;
      ls.residual_count = c.residual_count();
      ls.bounds = submodel_bounds(s);
      ls.residuals = [&c](const VectorRef& x, Eigen::Ref<Eigen::VectorXd> out) {
        c.residuals(x, out);
      };
      return ls;
    };
    // A global search rarely lands in the refine cost's basin to LM
    // precision; polishing on the search cost first (the classical
    // equation-error start for an output-error fit; Ljung, System
    // Identification, 2nd ed., 1999, on initialising OE models)
    // makes the final LM start close.
    Vector start = stage.search_x;
    if (options.search_cost != options.refine_cost) {
      stage.search_refined = levenberg_marquardt(least_squares(*search_cost), start, lm);
      start = stage.search_refined.x;
    }
    const SubModelCost refine(s, options.refine_cost, records, options.passes, report.model);
    stage.refined = levenberg_marquardt(least_squares(refine), start, lm);
    if (options.stop && options.stop()) throw Interrupted();
    report.model = refine.model_with(stage.refined.x);
    report.stages.push_back(std::move(stage));
  }
  return report;
}

double nrmse_fit_percent(const Eigen::VectorXd& measured, const Eigen::VectorXd& model) {
  if (!model.allFinite()) return -std::numeric_limits<double>::infinity();
  const double spread = (measured.array() - measured.mean()).matrix().norm();
  if (!(spread > 0.0)) throw ConfigError("validation: measured signal is constant; fit undefined");
  return 100.0 * (1.0 - (measured - model).norm() / spread);
}

std::vector<RecordValidation> validate(const heli::Model& model,
                                       const std::vector<FlightRecord>& records, int passes,
                                       const ValidateOptions& options) {
  // One sub-model at a time, one record at a time: only one sub-model's
  // prepared data (smoothed outputs and inputs) and one simulation are alive
  // at once, and the figure trace is kept for the first record only.
  struct Channel {
    const char* name;
    int measured;   // column of FlightRecord::outputs
    int simulated;  // column of the sub-model's prediction
  };
  struct Stage {
    SubModel sub_model;
    std::vector<Channel> channels;
  };
  const Stage stages[] = {
      {SubModel::attitude, {{"phi", mphi, 1}, {"theta", mtheta, 0}, {"p", mp, 3}, {"q", mq, 2}}},
      {SubModel::velocity, {{"u", mu, 0}, {"v", mv, 1}}},
      {SubModel::heave_yaw, {{"w", mw, 0}, {"r", mr, 1}}}};
  std::vector<RecordValidation> out(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) out[i].origin = records[i].origin;
  if (options.figure_trace && !records.empty()) {
    const FlightRecord& r = records.front();
    Eigen::MatrixXd& t = out.front().figure_trace;
    t.resize(r.samples(), 7);
    t.col(0) = r.time;
    t.col(1) = r.outputs.col(mphi);
    t.col(3) = r.outputs.col(mtheta);
    t.col(5) = r.outputs.col(mr);
  }
  for (const Stage& stage : stages) {
    const SubModelCost cost(stage.sub_model, Cost::output_error, records, passes, model);
    const Vector x = cost.parameters_of(model);
    for (std::size_t i = 0; i < records.size(); ++i) {
      if (options.stop && options.stop()) throw Interrupted();
      const Eigen::MatrixXd sim = cost.predict(x, i);
      for (const Channel& c : stage.channels)
        out[i].fits.push_back(
            {c.name, nrmse_fit_percent(records[i].outputs.col(c.measured), sim.col(c.simulated))});
      if (i == 0 && options.figure_trace) {
        Eigen::MatrixXd& t = out.front().figure_trace;
        if (stage.sub_model == SubModel::attitude) {
          t.col(2) = sim.col(1);  // phi
          t.col(4) = sim.col(0);  // theta
        } else if (stage.sub_model == SubModel::heave_yaw) {
          t.col(6) = sim.col(1);  // r
        }
      }
    }
  }
  return out;
}

}  // namespace optbench::sysid
