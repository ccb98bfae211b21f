#include "paper_common.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../core/file_io.hpp"
#include "../../harness/json_io.hpp"
#include "../../harness/stats.hpp"

namespace optbench::cli::paper {

std::array<double, 8> decision_vector(const std::string& field, const std::vector<double>& z) {
  if (z.size() != 8)
    throw ConfigError(field + " needs 8 numbers z1..z8, got " + std::to_string(z.size()));
  std::array<double, 8> out{};
  for (std::size_t i = 0; i < 8; ++i) {
    if (!std::isfinite(z[i]))
      throw ConfigError(field + "[" + std::to_string(i) + "] = " + std::to_string(z[i]) +
                        " must be finite");
    out[i] = z[i];
  }
  return out;
}

std::array<double, 8> decision_vector(const std::string& field,
                                      const std::vector<std::string>& words) {
  std::string text;
  for (const auto& w : words) text += (text.empty() ? "" : ",") + w;
  return decision_vector(field, parse_number_list(field, text));
}

void check_rho(double rho) {
  if (!(rho > 0.0) || !std::isfinite(rho))
    throw ConfigError("--rho = " + std::to_string(rho) + " must be a positive finite number");
}

namespace {
// JSON has no infinity: an absent margin is null.
nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}
nlohmann::json margins_array(const std::vector<heli::LoopMargins>& margins) {
  static const char* const channels[] = {"lat", "lon", "ped"};
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t j = 0; j < margins.size(); ++j) {
    const auto& m = margins[j];
    out.push_back({{"channel", channels[j]},
                   {"gain_margin_upper_db", finite_or_null(m.gain_upper_db)},
                   {"gain_margin_lower_db", finite_or_null(m.gain_lower_db)},
                   {"phase_margin_deg", finite_or_null(m.phase_margin_deg)},
                   {"phase_crossover_rad_s", m.phase_crossover},
                   {"gain_crossover_rad_s", m.gain_crossover}});
  }
  return out;
}
nlohmann::json summary_json(const std::vector<double>& values) {
  if (values.empty()) return nullptr;
  const stats::Summary s = stats::summarize(values);
  return {{"n", s.n},       {"median", s.median},
          {"q1", s.q1},     {"q3", s.q3},
          {"mean", s.mean}, {"min", s.min},
          {"max", s.max},   {"p95", stats::quantile(values, 0.95)}};
}
}  // namespace

nlohmann::json margins_json(const heli::Design& design) {
  return {{"target", margins_array(heli::loop_at_a_time_margins(heli::target_loop(design)))},
          {"lqg", margins_array(heli::loop_at_a_time_margins(heli::lqg_input_loop(design)))}};
}

nlohmann::json monte_carlo_json(const heli::MonteCarloResult& r) {
  std::vector<double> state, observer;
  for (const auto& s : r.samples) {
    if (s.stable_state) state.push_back(s.cost_state);
    if (s.stable_observer) observer.push_back(s.cost_observer);
  }
  return {{"samples", r.samples.size()},
          {"spread", r.spread},
          {"seed", r.seed},
          {"state_feedback",
           {{"fraction_stable", r.fraction_stable_state},
            {"nominal_F", r.nominal_cost_state},
            {"F_of_stable_samples", summary_json(state)}}},
          {"lqg_ltr",
           {{"fraction_stable", r.fraction_stable_observer},
            {"nominal_F", r.nominal_cost_observer},
            {"F_of_stable_samples", summary_json(observer)}}}};
}

void write_monte_carlo_csv(const std::string& path, const heli::MonteCarloResult& r) {
  TextFile out(path);
  out << std::setprecision(17);
  out << "sample,stable_state,F_state,max_real_state,stable_lqg,F_lqg,max_real_lqg\n";
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const auto& s = r.samples[i];
    out << i << "," << s.stable_state << "," << s.cost_state << "," << s.max_real_state << ","
        << s.stable_observer << "," << s.cost_observer << "," << s.max_real_observer << "\n";
  }
  out.commit();
}

}  // namespace optbench::cli::paper
