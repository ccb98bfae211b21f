#include "report.hpp"

#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "flight_record.hpp"

namespace optbench::sysid {

namespace {

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace

std::string record_file_name(std::size_t index) {
  std::ostringstream name;
  name << "record-" << std::setw(2) << std::setfill('0') << index + 1 << ".csv";
  return name.str();
}

nlohmann::json generate_report(const std::vector<std::string>& record_files,
                               const std::string& true_model_file, const GeneratorOptions& g) {
  return {{"records", record_files},
          {"true_model", true_model_file},
          {"options",
           {{"records", g.records},
            {"duration_s", g.duration},
            {"rate_hz", g.rate},
            {"seed", g.seed},
            {"noise", g.noise},
            {"vibration_hz", g.vibration_hz},
            {"pilot_delay_s", g.pilot_delay},
            {"excitation", g.excitation}}},
          {"sensor_noise_sigma_at_noise_1", sensor_noise_sigma()},
          {"vibration_amplitude_at_noise_1", vibration_amplitude()},
          {"channels", std::vector<std::string>(measured_columns.begin(), measured_columns.end())}};
}

std::string parameters_not_identified(const std::vector<SubModel>& stages) {
  std::string out;
  for (auto name : heli::parameter_names) {
    bool identified = false;
    for (auto s : stages)
      for (auto n : submodel_parameters(s)) identified = identified || n == name;
    if (identified) continue;
    if (!out.empty()) out += ' ';
    out += name;
  }
  return out;
}

std::string identified_model_notes(const std::string& not_identified,
                                   const std::string& prior_name) {
  return not_identified.empty()
             ? "all 25 parameters identified"
             : "taken from the prior model '" + prior_name + "', not identified: " + not_identified;
}

nlohmann::json stages_report(const std::vector<StageReport>& stages) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& s : stages) {
    nlohmann::json params = nlohmann::json::object();
    for (std::size_t i = 0; i < s.names.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      params[s.names[i]] = {{"search", s.search_x(k)},
                            {"value", s.refined.x(k)},
                            {"standard_error", finite_or_null(s.refined.standard_errors(k))}};
    }
    out.push_back({{"sub_model", std::string(to_string(s.sub_model))},
                   {"search_value", s.search_value},
                   {"search_lm_cost", s.search_refined.cost},
                   {"search_lm_iterations", s.search_refined.iterations},
                   {"refined_initial_cost", s.refined.initial_cost},
                   {"refined_cost", s.refined.cost},
                   {"lm_iterations", s.refined.iterations},
                   {"lm_residual_evaluations", s.refined.residual_evaluations},
                   {"lm_stop", s.refined.stop_reason},
                   {"sigma2", s.refined.sigma2},
                   {"at_bound", s.refined.at_bound},
                   {"parameters", params}});
  }
  return out;
}

nlohmann::json validation_report(const std::vector<RecordValidation>& results) {
  nlohmann::json per_record = nlohmann::json::array();
  std::map<std::string, double> sum;
  for (const auto& r : results) {
    nlohmann::json fits = nlohmann::json::object();
    for (const auto& f : r.fits) {
      fits[f.channel] = finite_or_null(f.fit_percent);
      sum[f.channel] += f.fit_percent;
    }
    per_record.push_back({{"record", r.origin}, {"fit_percent", fits}});
  }
  nlohmann::json mean = nlohmann::json::object();
  for (const auto& [k, v] : sum) mean[k] = finite_or_null(v / static_cast<double>(results.size()));
  return {{"fit_definition",
           "100 (1 - ||y - yhat|| / ||y - mean y||), output-error "
           "simulation with the recorded inputs"},
          {"records", per_record},
          {"mean_fit_percent", mean}};
}

std::string validation_trace_csv(const RecordValidation& first, const std::string& model_file) {
  std::ostringstream trace;
  trace << "# " << first.origin << ", model " << model_file << "\n";
  trace << "time,phi_measured,phi_model,theta_measured,theta_model,r_measured,r_model\n";
  trace << std::setprecision(9);
  const auto& t = first.figure_trace;
  for (Eigen::Index k = 0; k < t.rows(); ++k) {
    for (Eigen::Index c = 0; c < t.cols(); ++c) trace << (c ? "," : "") << t(k, c);
    trace << "\n";
  }
  return trace.str();
}

nlohmann::json parameter_errors(const heli::Model& identified, const heli::Model& truth) {
  nlohmann::json out = nlohmann::json::object();
  double worst = 0.0;
  std::string worst_name;
  for (auto name : heli::parameter_names) {
    const double t = truth.get(name), e = identified.get(name);
    const double rel = t != 0.0 ? (e - t) / std::abs(t) : e - t;
    out[std::string(name)] = {{"true", t}, {"identified", e}, {"relative_error", rel}};
    if (std::abs(rel) > worst) {
      worst = std::abs(rel);
      worst_name = name;
    }
  }
  return {{"parameters", out}, {"max_abs_relative_error", worst}, {"worst_parameter", worst_name}};
}

}  // namespace optbench::sysid
