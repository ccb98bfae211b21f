#include "submodel.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "../../core/errors.hpp"
#include "discretise.hpp"
#include "smoothing.hpp"

namespace optbench::sysid {

namespace {

using heli::gravity;

struct InputSource {
  bool pilot;   // recorded command (ZOH) or measured output (FOH)
  int channel;  // input_columns index or Measured index
};

struct Layout {
  std::vector<int> measured_of_state;  // Measured index per state, -1 if hidden
  std::vector<InputSource> inputs;
  std::vector<int> fitted_states;
};

const Layout& layout_of(SubModel s) {
  static const Layout attitude{{mtheta, mphi, mq, mp, -1, -1},
                               {{true, 1}, {true, 2}, {false, mu}, {false, mv}},
                               {0, 1, 2, 3}};
  static const Layout velocity{
      {mu, mv, mq, mp, -1, -1},
      {{true, 1}, {true, 2}, {false, mtheta}, {false, mphi}, {false, mu}, {false, mv}},
      {0, 1}};
  static const Layout heave_yaw{
      {mw, mr, mq, mp, -1, -1},
      {{true, 0}, {true, 1}, {true, 2}, {true, 3}, {false, mu}, {false, mv}},
      {0, 1}};
  switch (s) {
    case SubModel::attitude: return attitude;
    case SubModel::velocity: return velocity;
    case SubModel::heave_yaw: return heave_yaw;
  }
  return attitude;
}

// Rows [q p a_s b_s] of eq. (1) starting at state `at`; the body velocities
// come from measured inputs u_in, v_in (Kim et al.'s decoupling).
void fill_attitude_rows(const heli::Model& m, Eigen::MatrixXd& a, Eigen::MatrixXd& b,
                        Eigen::Index at, Eigen::Index lat_in, Eigen::Index lon_in,
                        Eigen::Index u_in, Eigen::Index v_in) {
  const Eigen::Index q = at, p = at + 1, as = at + 2, bs = at + 3;
  const double inv_tau = 1.0 / m.get("tau");
  a(q, as) = m.get("M_a");
  b(q, u_in) = m.get("M_u");
  b(q, v_in) = m.get("M_v");
  a(p, bs) = m.get("L_b");
  b(p, u_in) = m.get("L_u");
  b(p, v_in) = m.get("L_v");
  a(as, q) = -1.0;
  a(as, as) = -inv_tau;
  a(as, bs) = m.get("A_b");
  b(as, lat_in) = m.get("A_lat");
  b(as, lon_in) = m.get("A_lon");
  a(bs, p) = -1.0;
  a(bs, as) = m.get("B_a");
  a(bs, bs) = -inv_tau;
  b(bs, lat_in) = m.get("B_lat");
  b(bs, lon_in) = m.get("B_lon");
}

void build_system(SubModel s, const heli::Model& m, Eigen::MatrixXd& a, Eigen::MatrixXd& b) {
  const Layout& l = layout_of(s);
  a = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(l.measured_of_state.size()),
                            static_cast<Eigen::Index>(l.measured_of_state.size()));
  b = Eigen::MatrixXd::Zero(a.rows(), static_cast<Eigen::Index>(l.inputs.size()));
  switch (s) {
    case SubModel::attitude:  // [theta phi q p a_s b_s]; inputs [lat lon u v]
      a(0, 2) = 1.0;
      a(1, 3) = 1.0;
      fill_attitude_rows(m, a, b, 2, 0, 1, 2, 3);
      break;
    case SubModel::velocity:  // [u v q p a_s b_s]; inputs [lat lon theta phi u v]
      a(0, 0) = m.get("X_u");
      a(0, 4) = -gravity;
      b(0, 2) = -gravity;
      a(1, 1) = m.get("Y_v");
      a(1, 5) = gravity;
      b(1, 3) = gravity;
      fill_attitude_rows(m, a, b, 2, 0, 1, 4, 5);
      break;
    case SubModel::heave_yaw:  // [w r q p a_s b_s]; inputs [col lat lon ped u v]
      a(0, 0) = m.get("Z_w");
      a(0, 1) = m.get("Z_r");
      a(0, 4) = m.get("Z_a");
      a(0, 5) = m.get("Z_b");
      b(0, 0) = m.get("Z_col");
      a(1, 1) = m.get("N_r");
      a(1, 3) = m.get("N_p");
      b(1, 5) = m.get("N_v");
      b(1, 0) = m.get("N_col");
      b(1, 3) = m.get("N_ped");
      fill_attitude_rows(m, a, b, 2, 1, 2, 4, 5);
      break;
  }
}

// A state this large (1e6 m/s or rad) means the simulation diverged.
constexpr double divergence_limit = 1e6;
// Residual assigned to every sample after a divergence (before weighting,
// in the channel's units): large, finite, so the cost stays comparable.
constexpr double diverged_residual = 1e3;

}  // namespace

std::string_view to_string(SubModel s) {
  switch (s) {
    case SubModel::attitude: return "attitude";
    case SubModel::velocity: return "velocity";
    case SubModel::heave_yaw: return "heave-yaw";
  }
  return "?";
}
std::string_view to_string(Cost c) { return c == Cost::output_error ? "oe" : "pem"; }

SubModel parse_submodel(const std::string& text) {
  for (auto s : {SubModel::attitude, SubModel::velocity, SubModel::heave_yaw})
    if (text == to_string(s)) return s;
  throw ConfigError("sub-model = '" + text + "' is not one of attitude, velocity, heave-yaw");
}
Cost parse_cost(const std::string& text) {
  if (text == "oe") return Cost::output_error;
  if (text == "pem") return Cost::prediction_error;
  throw ConfigError("cost = '" + text + "' is not one of oe, pem");
}

const std::vector<std::string_view>& submodel_parameters(SubModel s) {
  static const std::vector<std::string_view> attitude{"M_u",   "M_v",   "M_a",  "L_u", "L_v",
                                                      "L_b",   "tau",   "A_b",  "B_a", "A_lat",
                                                      "A_lon", "B_lat", "B_lon"};
  static const std::vector<std::string_view> velocity{"X_u", "Y_v"};
  static const std::vector<std::string_view> heave_yaw{"Z_w", "Z_a", "Z_b", "Z_r",   "Z_col",
                                                       "N_v", "N_p", "N_r", "N_col", "N_ped"};
  switch (s) {
    case SubModel::attitude: return attitude;
    case SubModel::velocity: return velocity;
    case SubModel::heave_yaw: return heave_yaw;
  }
  return attitude;
}

Bounds submodel_bounds(SubModel s) {
  // Ranges: signs where physics fixes them (damping negative, rotor spring
  // L_b, M_a > 0, pedal power N_ped > 0, tau of a small rotor 10..500 ms),
  // magnitudes several times those of small helicopters in Mettler et al.
  // 2002 and Kim et al. so that the truth is never near a bound.
  struct Range {
    std::string_view name;
    double lo, hi;
  };
  static const Range ranges[] = {
      {"X_u", -2.0, 0.5},   {"Y_v", -2.0, 0.5},   {"Z_w", -5.0, 0.5},   {"Z_a", -100, 100},
      {"Z_b", -100, 100},   {"Z_r", -5.0, 5.0},   {"M_u", -2.0, 2.0},   {"M_v", -2.0, 2.0},
      {"M_a", 0.0, 400.0},  {"L_u", -2.0, 2.0},   {"L_v", -2.0, 2.0},   {"L_b", 0.0, 800.0},
      {"tau", 0.01, 0.5},   {"A_b", -20.0, 20.0}, {"B_a", -20.0, 20.0}, {"N_v", -5.0, 5.0},
      {"N_p", -20.0, 20.0}, {"N_r", -20.0, 2.0},  {"Z_col", -60, 60},   {"A_lat", -10, 10},
      {"A_lon", -10, 10},   {"B_lat", -10, 10},   {"B_lon", -10, 10},   {"N_col", -30, 30},
      {"N_ped", 0.0, 150.0}};
  const auto& names = submodel_parameters(s);
  Bounds b{Vector(static_cast<Eigen::Index>(names.size())),
           Vector(static_cast<Eigen::Index>(names.size()))};
  for (std::size_t i = 0; i < names.size(); ++i)
    for (const auto& r : ranges)
      if (r.name == names[i]) {
        b.lower(static_cast<Eigen::Index>(i)) = r.lo;
        b.upper(static_cast<Eigen::Index>(i)) = r.hi;
      }
  return b;
}

std::vector<std::string_view> submodel_outputs(SubModel s) {
  const Layout& l = layout_of(s);
  std::vector<std::string_view> out;
  for (int st : l.fitted_states)
    out.push_back(measured_columns[static_cast<std::size_t>(
        l.measured_of_state[static_cast<std::size_t>(st)])]);
  return out;
}

SubModelCost::SubModelCost(SubModel sub_model, Cost cost, const std::vector<FlightRecord>& records,
                           int passes, const heli::Model& fixed)
    : sub_model_(sub_model), cost_(cost), fixed_(fixed) {
  if (records.empty()) throw ConfigError("records: no flight record given");
  const Layout& l = layout_of(sub_model_);
  const auto fitted = static_cast<Eigen::Index>(l.fitted_states.size());
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(fitted), sum_sq = Eigen::VectorXd::Zero(fitted);
  double count = 0.0;
  for (const auto& r : records) {
    Prepared p;
    p.step = r.uniform_step();
    const Eigen::Index n = r.samples();
    p.smoothed.resize(n, measured_count);
    for (int c = 0; c < measured_count; ++c) {
      const Eigen::VectorXd column = r.outputs.col(c);
      const auto s =
          smooth_five_point_cubic(std::span<const double>(column.data(), column.size()), passes);
      p.smoothed.col(c) = Eigen::Map<const Eigen::VectorXd>(s.data(), n);
    }
    p.drive.resize(n, static_cast<Eigen::Index>(l.inputs.size()));
    for (std::size_t j = 0; j < l.inputs.size(); ++j) {
      const auto& src = l.inputs[j];
      p.drive.col(static_cast<Eigen::Index>(j)) =
          src.pilot ? Eigen::VectorXd(r.inputs.col(src.channel))
                    : Eigen::VectorXd(p.smoothed.col(src.channel));
    }
    for (Eigen::Index c = 0; c < fitted; ++c) {
      const int channel = l.measured_of_state[static_cast<std::size_t>(
          l.fitted_states[static_cast<std::size_t>(c)])];
      const auto y = p.smoothed.col(channel).tail(n - 1);
      sum(c) += y.sum();
      sum_sq(c) += y.squaredNorm();
    }
    count += static_cast<double>(n - 1);
    residual_count_ += (n - 1) * fitted;
    prepared_.push_back(std::move(p));
  }
  output_weight_.resize(fitted);
  const auto out_names = submodel_outputs(sub_model_);
  for (Eigen::Index c = 0; c < fitted; ++c) {
    const double spread = sum_sq(c) - sum(c) * sum(c) / count;
    if (!(spread > 1e-300))
      throw ConfigError("records: measured " + std::string(out_names[static_cast<std::size_t>(c)]) +
                        " is constant; the " + std::string(to_string(sub_model_)) +
                        " sub-model cannot be identified from these records");
    output_weight_(c) = 1.0 / std::sqrt(spread);
  }
}

Eigen::Index SubModelCost::parameter_count() const {
  return static_cast<Eigen::Index>(submodel_parameters(sub_model_).size());
}

heli::Model SubModelCost::model_with(const VectorRef& x) const {
  const auto& names = submodel_parameters(sub_model_);
  if (x.size() != static_cast<Eigen::Index>(names.size()))
    throw ConfigError("sysid " + std::string(to_string(sub_model_)) + ": decision vector has " +
                      std::to_string(x.size()) + " entries, expected " +
                      std::to_string(names.size()));
  heli::Model m = fixed_;
  for (std::size_t i = 0; i < names.size(); ++i) m.set(names[i], x(static_cast<Eigen::Index>(i)));
  return m;
}

Vector SubModelCost::parameters_of(const heli::Model& m) const {
  const auto& names = submodel_parameters(sub_model_);
  Vector x(static_cast<Eigen::Index>(names.size()));
  for (std::size_t i = 0; i < names.size(); ++i) x(static_cast<Eigen::Index>(i)) = m.get(names[i]);
  return x;
}

const Eigen::MatrixXd& SubModelCost::smoothed_outputs(std::size_t record) const {
  return prepared_.at(record).smoothed;
}

// The sub-model at parameters `model`, discretised for one record's sample
// step: first-order hold on measured-signal inputs, zero-order hold on the
// pilot's sticks.
static DiscreteSystem discretise_sub_model(SubModel sub_model, const heli::Model& model,
                                           double step) {
  Eigen::MatrixXd a, b;
  build_system(sub_model, model, a, b);
  std::vector<bool> foh;
  for (const auto& src : layout_of(sub_model).inputs) foh.push_back(!src.pilot);
  return discretise(a, b, step, foh);
}

// Calls sink(k, predicted_state) for k = 1..N-1; returns early (sink sees
// nothing more) once the state diverges, reporting the first sample lost.
template <class Sink>
void SubModelCost::run(const VectorRef& x, std::size_t record, Sink&& sink) const {
  const Layout& l = layout_of(sub_model_);
  const Prepared& p = prepared_[record];
  const DiscreteSystem d = discretise_sub_model(sub_model_, model_with(x), p.step);
  const Eigen::Index n = p.smoothed.rows();
  const auto states = d.phi.rows();
  Eigen::VectorXd state = Eigen::VectorXd::Zero(states), next(states);
  auto reset_measured = [&](Eigen::Index k) {
    for (Eigen::Index s = 0; s < states; ++s) {
      const int channel = l.measured_of_state[static_cast<std::size_t>(s)];
      if (channel >= 0) state(s) = p.smoothed(k, channel);
    }
  };
  reset_measured(0);
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    if (cost_ == Cost::prediction_error && k > 0) reset_measured(k);
    const auto z0 = p.drive.row(k).transpose();
    const auto z1 = p.drive.row(k + 1).transpose();
    next.noalias() = d.phi * state;
    next.noalias() += d.gamma0 * z0;
    next.noalias() += d.gamma1 * (z1 - z0);
    if (!next.allFinite() || next.cwiseAbs().maxCoeff() > divergence_limit) {
      sink.diverged(k + 1);
      return;
    }
    state = next;
    sink(k + 1, state);
  }
}

Eigen::Index SubModelCost::simulate_output_error(const VectorRef& x, std::size_t record,
                                                 Eigen::MatrixXd& predicted,
                                                 bool keep_sensitivity) const {
  const Layout& l = layout_of(sub_model_);
  const Prepared& p = prepared_[record];
  const DiscreteSystem d = discretise_sub_model(sub_model_, model_with(x), p.step);
  const Eigen::Index n = p.smoothed.rows(), states = d.phi.rows();
  const auto fitted = static_cast<Eigen::Index>(l.fitted_states.size());
  auto fitted_state = [&](Eigen::Index c) { return l.fitted_states[static_cast<std::size_t>(c)]; };
  auto fitted_channel = [&](Eigen::Index c) {
    return l.measured_of_state[static_cast<std::size_t>(fitted_state(c))];
  };
  // Column 0: response from the measured initial state under the inputs;
  // column 1 + c: free response to a unit change of fitted state c at k = 0.
  Eigen::MatrixXd response(states, 1 + fitted), next(states, 1 + fitted);
  auto start = [&] {
    response.setZero();
    for (Eigen::Index s = 0; s < states; ++s) {
      const int channel = l.measured_of_state[static_cast<std::size_t>(s)];
      if (channel >= 0) response(s, 0) = p.smoothed(0, channel);
    }
    for (Eigen::Index c = 0; c < fitted; ++c) response(fitted_state(c), 1 + c) = 1.0;
  };
  // Advances `response` from sample k - 1 to k; false once it diverges.
  auto advance = [&](Eigen::Index k) {
    const auto z0 = p.drive.row(k - 1).transpose();
    const auto z1 = p.drive.row(k).transpose();
    next.noalias() = d.phi * response;
    next.col(0).noalias() += d.gamma0 * z0;
    next.col(0).noalias() += d.gamma1 * (z1 - z0);
    if (!next.allFinite() || next.cwiseAbs().maxCoeff() > divergence_limit) return false;
    response.swap(next);
    return true;
  };
  // The sensitivities (fitted x fitted per sample) are the largest array
  // here; kept, they cost n fitted^2 doubles (128 B per sample for the
  // attitude sub-model). Without them the simulation runs twice, with the
  // same operations, so the prediction is bit for bit the same either way.
  Eigen::MatrixXd forced = Eigen::MatrixXd::Zero(n, fitted);
  Eigen::MatrixXd sensitivity =
      Eigen::MatrixXd::Zero(keep_sensitivity ? n * fitted : fitted, fitted);
  auto sensitivity_rows = [&](Eigen::Index k) {
    return sensitivity.middleRows(keep_sensitivity ? k * fitted : 0, fitted);
  };
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(fitted, fitted);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(fitted);
  Eigen::Index lost = 0;
  start();
  for (Eigen::Index k = 0; k < n; ++k) {
    if (k > 0 && !advance(k)) {
      lost = k;
      break;
    }
    auto g_k = sensitivity_rows(k);
    for (Eigen::Index c = 0; c < fitted; ++c) {
      forced(k, c) = response(fitted_state(c), 0);
      g_k.row(c) = response.row(fitted_state(c)).tail(fitted);
    }
    if (k == 0) continue;  // the initial sample is not a residual
    for (Eigen::Index c = 0; c < fitted; ++c) {
      const double w2 = output_weight_(c) * output_weight_(c);
      const auto g = g_k.row(c);
      normal.noalias() += w2 * g.transpose() * g;
      rhs.noalias() += w2 * (p.smoothed(k, fitted_channel(c)) - forced(k, c)) * g.transpose();
    }
  }
  if (lost > 0) {
    predicted = std::move(forced);  // rows from `lost` on are not used
    return lost;
  }
  const Eigen::VectorXd offset = normal.ldlt().solve(rhs);
  if (!offset.allFinite()) {
    predicted = std::move(forced);
    return 1;
  }
  predicted = std::move(forced);
  if (keep_sensitivity) {
    for (Eigen::Index k = 0; k < n; ++k)
      predicted.row(k) += (sensitivity_rows(k) * offset).transpose();
    return 0;
  }
  start();
  for (Eigen::Index k = 0; k < n; ++k) {
    if (k > 0) (void)advance(k);  // did not diverge the first time
    auto g_k = sensitivity_rows(k);
    for (Eigen::Index c = 0; c < fitted; ++c)
      g_k.row(c) = response.row(fitted_state(c)).tail(fitted);
    predicted.row(k) += (g_k * offset).transpose();
  }
  return 0;
}

void SubModelCost::residuals(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> out) const {
  const Layout& l = layout_of(sub_model_);
  const auto fitted = static_cast<Eigen::Index>(l.fitted_states.size());
  Eigen::Index offset = 0;
  for (std::size_t r = 0; r < prepared_.size(); ++r) {
    const Prepared& p = prepared_[r];
    if (cost_ == Cost::output_error) {
      Eigen::MatrixXd predicted;
      const Eigen::Index lost = simulate_output_error(x, r, predicted, true);
      const Eigen::Index n = p.smoothed.rows();
      for (Eigen::Index k = 1; k < n; ++k)
        for (Eigen::Index c = 0; c < fitted; ++c) {
          const int channel = l.measured_of_state[static_cast<std::size_t>(
              l.fitted_states[static_cast<std::size_t>(c)])];
          out(offset + (k - 1) * fitted + c) =
              (lost > 0 && k >= lost)
                  ? output_weight_(c) * diverged_residual
                  : output_weight_(c) * (p.smoothed(k, channel) - predicted(k, c));
        }
      offset += (n - 1) * fitted;
      continue;
    }
    struct Sink {
      const Layout& l;
      const Prepared& p;
      const Eigen::VectorXd& w;
      Eigen::Ref<Eigen::VectorXd> out;
      Eigen::Index offset, fitted, n;
      void operator()(Eigen::Index k, const Eigen::VectorXd& state) {
        for (Eigen::Index c = 0; c < fitted; ++c) {
          const int s = l.fitted_states[static_cast<std::size_t>(c)];
          const int channel = l.measured_of_state[static_cast<std::size_t>(s)];
          out(offset + (k - 1) * fitted + c) = w(c) * (p.smoothed(k, channel) - state(s));
        }
      }
      void diverged(Eigen::Index k) {
        for (Eigen::Index j = k; j < n; ++j)
          for (Eigen::Index c = 0; c < fitted; ++c)
            out(offset + (j - 1) * fitted + c) = w(c) * diverged_residual;
      }
    } sink{l, p, output_weight_, out, offset, fitted, p.smoothed.rows()};
    run(x, r, sink);
    offset += (p.smoothed.rows() - 1) * fitted;
  }
}

double SubModelCost::cost(const VectorRef& x) const {
  Eigen::VectorXd r(residual_count_);
  residuals(x, r);
  return r.squaredNorm();
}

Eigen::MatrixXd SubModelCost::predict(const VectorRef& x, std::size_t record) const {
  const Layout& l = layout_of(sub_model_);
  const Prepared& p = prepared_.at(record);
  const auto fitted = static_cast<Eigen::Index>(l.fitted_states.size());
  if (cost_ == Cost::output_error) {
    Eigen::MatrixXd predicted;
    const Eigen::Index lost = simulate_output_error(x, record, predicted, false);
    if (lost > 0)
      predicted.bottomRows(predicted.rows() - lost)
          .setConstant(std::numeric_limits<double>::quiet_NaN());
    return predicted;
  }
  Eigen::MatrixXd out(p.smoothed.rows(), fitted);
  for (Eigen::Index c = 0; c < fitted; ++c)
    out(0, c) = p.smoothed(0, l.measured_of_state[static_cast<std::size_t>(
                                  l.fitted_states[static_cast<std::size_t>(c)])]);
  struct Sink {
    const Layout& l;
    Eigen::MatrixXd& out;
    Eigen::Index fitted;
    void operator()(Eigen::Index k, const Eigen::VectorXd& state) {
      for (Eigen::Index c = 0; c < fitted; ++c)
        out(k, c) = state(l.fitted_states[static_cast<std::size_t>(c)]);
    }
    void diverged(Eigen::Index k) {
      out.bottomRows(out.rows() - k).setConstant(std::numeric_limits<double>::quiet_NaN());
    }
  } sink{l, out, fitted};
  run(x, record, sink);
  return out;
}

}  // namespace optbench::sysid
