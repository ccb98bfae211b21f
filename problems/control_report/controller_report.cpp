#include "controller_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>

#include <Eigen/LU>

#include "../../control/control.hpp"
#include "../../control/controller_json.hpp"
#include "../../core/number_text.hpp"

namespace optbench {

namespace {

using control::named_matrix_values;
using nlohmann::json;

// The closed-loop state-space matrices: in stats.json, not in the report's tables.
const std::set<std::string> closed_loop_matrices{"A_cl", "B_cl", "C_cl", "D_cl", "Phi", "Gamma"};

bool is_named_matrix(const json& m) {
  return m.is_object() && m.contains("rows") && m.contains("columns") && m.contains("values") &&
         m["values"].is_array() && m["rows"].is_array() && m["columns"].is_array();
}

std::string name_at(const json& names, Eigen::Index i) {
  const auto k = static_cast<std::size_t>(i);
  return k < names.size() && names[k].is_string() ? names[k].get<std::string>() : std::to_string(i);
}

// Numbers in the controller tables: four significant digits, a dash for a
// missing value.
std::string cell_number(double v) {
  if (std::isnan(v)) return "—";
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}
std::string cell_number(const json& v) {
  return v.is_number() ? cell_number(v.get<double>()) : std::string("—");
}

std::string list_text(const json& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + cell_number(values[i]);
  return out + "]";
}

// The gains shown in the report: every named matrix that is not part of the
// closed loop, except column blocks X_y of a matrix X that is shown (K_x and
// K_i are K's blocks).
std::vector<std::string> gain_names(const json& matrices) {
  std::vector<std::string> names;
  for (const auto& [name, m] : matrices.items()) {
    if (closed_loop_matrices.count(name) || !is_named_matrix(m)) continue;
    const auto underscore = name.find('_');
    if (underscore != std::string::npos && matrices.contains(name.substr(0, underscore))) continue;
    names.push_back(name);
  }
  return names;
}

void gain_table(std::ostringstream& md, const std::string& name, const json& m) {
  md << "`" << name << "` (" << m["rows"].size() << " × " << m["columns"].size() << ")\n\n| "
     << name << " |";
  for (const auto& c : m["columns"]) md << " " << c.get<std::string>() << " |";
  md << "\n|---|";
  for (std::size_t j = 0; j < m["columns"].size(); ++j) md << "---|";
  md << "\n";
  for (std::size_t i = 0; i < m["values"].size(); ++i) {
    md << "| " << name_at(m["rows"], static_cast<Eigen::Index>(i)) << " |";
    for (const auto& v : m["values"][i]) md << " " << cell_number(v) << " |";
    md << "\n";
  }
  md << "\n";
}

void weights_line(std::ostringstream& md, const json& w) {
  md << "Weights:";
  if (w.contains("z")) md << " exponents z = " << list_text(w["z"]) << ";";
  if (w.contains("n")) md << " n = 10^z = " << list_text(w["n"]) << ";";
  md << " F = " << cell_number(w.value("f", json(nullptr))) << " (ITAE "
     << cell_number(w.value("itae", json(nullptr))) << ", effort "
     << cell_number(w.value("effort", json(nullptr)))
     << "; l1 = " << cell_number(w.value("l1", json(nullptr)))
     << ", l2 = " << cell_number(w.value("l2", json(nullptr))) << ").\n\n";
}

void step_table(std::ostringstream& md, const json& summary) {
  md << "Step metrics (" << summary["step_info_source"].get<std::string>()
     << "; python-control step_info names, Overshoot and Undershoot in %):\n\n"
        "| experiment | output | RiseTime | SettlingTime | Overshoot | Undershoot | Peak | "
        "PeakTime | SteadyStateValue |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : summary["step_info"])
    md << "| " << s.value("experiment", std::string("?")) << " | "
       << s.value("output", std::string("?")) << " | " << cell_number(s["RiseTime"]) << " | "
       << cell_number(s["SettlingTime"]) << " | " << cell_number(s["Overshoot"]) << " | "
       << cell_number(s["Undershoot"]) << " | " << cell_number(s["Peak"]) << " | "
       << cell_number(s["PeakTime"]) << " | " << cell_number(s["SteadyStateValue"]) << " |\n";
  md << "\n";
}

// A margin stored as null is infinite (no phase crossover for a gain margin,
// no gain crossover for a phase margin); a crossover frequency of 0 means
// there is none.
std::string margin_text(const json& m, const char* key) {
  const json v = m.value(key, json(nullptr));
  return v.is_null() ? std::string("∞") : cell_number(v);
}
std::string crossover_text(const json& m, const char* key) {
  const json v = m.value(key, json(nullptr));
  return v.is_number() && v.get<double>() > 0 ? cell_number(v) : std::string("none");
}

void margin_table(std::ostringstream& md, const json& margins) {
  const bool disk = margins[0].contains("disk_gain_margin_db");
  md << "Loop-at-a-time margins at the plant input (one channel broken, the others closed"
     << (disk ? "; disk margins: balanced disk of that channel" : "") << "):\n\n"
     << "| input | gain margin up (dB) | gain margin down (dB) | phase margin (deg) | "
        "phase crossover (rad/s) | gain crossover (rad/s) |"
     << (disk ? " disk gain margin (dB) | disk phase margin (deg) |" : "") << "\n"
     << "|---|---|---|---|---|---|" << (disk ? "---|---|" : "") << "\n";
  for (const auto& m : margins) {
    const json lower = m.value("gain_margin_lower_db", json(nullptr));
    md << "| " << m.value("input", std::string("?")) << " | "
       << margin_text(m, "gain_margin_upper_db") << " | "
       << (lower.is_null() ? std::string("−∞") : cell_number(lower)) << " | "
       << margin_text(m, "phase_margin_deg") << " | " << crossover_text(m, "phase_crossover_rad_s")
       << " | " << crossover_text(m, "gain_crossover_rad_s") << " |";
    if (disk)
      md << " " << cell_number(m.value("disk_gain_margin_db", json(nullptr))) << " | "
         << cell_number(m.value("disk_phase_margin_deg", json(nullptr))) << " |";
    md << "\n";
  }
  md << "\n";
}

void design_markdown(std::ostringstream& md, const std::string& optimizer, const json& best) {
  md << "#### " << optimizer << " (run " << best["run"] << ", value " << cell_number(best["value"])
     << ")\n\n";
  const json* block =
      best.contains("description") ? controller_block(best["description"]) : nullptr;
  if (!block) {
    std::string outcome = "?";
    if (best.contains("description") && best["description"].is_object())
      outcome = best["description"].value("outcome", outcome);
    md << "No controller: the best design's outcome is " << outcome << ".\n\n";
    return;
  }
  const json& c = *block;
  if (c.contains("weights")) weights_line(md, c["weights"]);
  if (c.contains("structure") && c["structure"].is_string())
    md << "Structure: " << c["structure"].get<std::string>() << ".\n\n";
  const json& matrices = c["matrices"];
  for (const auto& name : gain_names(matrices)) gain_table(md, name, matrices[name]);
  if (best.contains("controller")) step_table(md, best["controller"]);
  if (c.contains("margins") && c["margins"].is_array() && !c["margins"].empty())
    margin_table(md, c["margins"]);
  else
    md << "Margins: not part of this problem's controller description.\n\n";
}

}  // namespace

const json* controller_block(const json& description) {
  if (!description.is_object() || !description.contains("controller")) return nullptr;
  const json& c = description["controller"];
  if (!c.is_object() || !c.contains("matrices") || !c["matrices"].is_object()) return nullptr;
  const json& m = c["matrices"];
  for (const char* name : {"Phi", "Gamma", "C_cl"})
    if (!m.contains(name) || !is_named_matrix(m[name])) return nullptr;
  if (!c.contains("dt") || !c["dt"].is_number() || !(c["dt"].get<double>() > 0)) return nullptr;
  return &c;
}

int step_samples(const json& controller) {
  constexpr int fewest = 100, most = 10000;
  const Eigen::MatrixXd phi = named_matrix_values(controller["matrices"]["Phi"]);
  if (phi.rows() == 0 || phi.rows() != phi.cols()) return fewest;
  // The control library's eigenvalues (Eigen's EigenSolver, compiled there
  // once): throws NumericalError when the QR iteration fails.
  double radius = 0.0;
  try {
    radius = control::eigenvalues(phi).cwiseAbs().maxCoeff();
  } catch (const NumericalError&) {
    return most;
  }
  if (!(radius < 1.0)) return most;
  if (radius <= 0.0) return fewest;
  // |lambda|^k = exp(-k dt / tau): 8 tau are 8 / -ln|lambda| samples.
  const double samples = 8.0 / -std::log(radius);
  return static_cast<int>(std::clamp(std::ceil(samples), double{fewest}, double{most}));
}

std::vector<StepResponse> step_responses(const json& controller, int samples) {
  const json& m = controller["matrices"];
  const Eigen::MatrixXd phi = named_matrix_values(m["Phi"]);
  const Eigen::MatrixXd gamma = named_matrix_values(m["Gamma"]);
  const Eigen::MatrixXd c = named_matrix_values(m["C_cl"]);
  const double dt = controller["dt"].get<double>();
  std::vector<StepResponse> out;
  const Eigen::Index n = phi.rows();
  if (n == 0 || phi.cols() != n || gamma.rows() != n || c.cols() != n) return out;
  // DC gain: x_ss = (I - Phi)^-1 Gamma e_j.
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(identity - phi);
  for (Eigen::Index j = 0; j < gamma.cols() && j < c.rows(); ++j) {
    StepResponse r;
    r.experiment = name_at(m["Gamma"]["columns"], j);
    r.output = name_at(m["C_cl"]["rows"], j);
    r.dt = dt;
    r.steady_state = c.row(j).dot(lu.solve(gamma.col(j)));
    r.value.reserve(static_cast<std::size_t>(samples) + 1);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    r.value.push_back(0.0);
    for (int k = 1; k <= samples; ++k) {
      x = phi * x + gamma.col(j);
      r.value.push_back(c.row(j).dot(x));
    }
    out.push_back(std::move(r));
  }
  return out;
}

json step_info(const StepResponse& r, double settling_threshold, double rise_low,
               double rise_high) {
  const Eigen::VectorXd y =
      Eigen::Map<const Eigen::VectorXd>(r.value.data(), static_cast<Eigen::Index>(r.value.size()));
  const control::StepInfo s =
      control::step_info(y, r.dt, r.steady_state, settling_threshold, rise_low, rise_high);
  return control::step_info_json(s, r.experiment, r.output);
}

json controller_summary(const json& controller) {
  const int samples = step_samples(controller);
  json summary{{"response_samples", samples},
               {"dt", controller["dt"]},
               {"response_seconds", samples * controller["dt"].get<double>()}};
  if (controller.contains("step_info") && controller["step_info"].is_array() &&
      !controller["step_info"].empty()) {
    summary["step_info"] = controller["step_info"];
    summary["step_info_source"] = "the problem's own step experiments";
    return summary;
  }
  json info = json::array();
  for (const auto& r : step_responses(controller, samples)) info.push_back(step_info(r));
  summary["step_info"] = info;
  summary["step_info_source"] =
      "measured by the report on the ZOH closed loop, " + std::to_string(samples) +
      " samples of dt = " + cell_number(controller["dt"].get<double>()) + " s";
  return summary;
}

void append_step_csv(std::string& csv, const std::string& problem, const std::string& optimizer,
                     const std::vector<StepResponse>& responses) {
  for (const auto& r : responses) {
    const std::string key = problem + "," + optimizer + "," + r.experiment + "," + r.output + ",";
    for (std::size_t k = 0; k < r.value.size(); ++k)
      csv += key + round_trip_number(static_cast<double>(k) * r.dt) + "," +
             round_trip_number(r.value[k]) + "\n";
  }
}

std::string best_controller_markdown(const json& stats,
                                     const std::vector<std::string>& figure_files) {
  std::ostringstream md;
  bool any = false;
  for (const auto& p : stats["problems"]) {
    bool has = false;
    for (const auto& o : p["optimizers"])
      if (o["best_design"].contains("description") &&
          controller_block(o["best_design"]["description"]))
        has = true;
    if (!has) continue;
    if (!any)
      md << "## Best controller per optimiser\n\n"
            "For control problems, the controller of each optimiser's best run (the problem's "
            "description of its final point): the weights, the gains with named rows and "
            "columns, the step metrics and, where the problem computes them, margins. Every "
            "matrix, the closed loop too (A_cl, B_cl, C_cl, D_cl and its ZOH Phi, Gamma), is in "
            "stats.json `problems[].optimizers[].best_design.description.controller`; the "
            "simulated step responses are in `step_responses.csv`.\n\n";
    any = true;
    const std::string label = p["label"].get<std::string>();
    md << "### " << label << "\n\n";
    const std::string figure = "step_responses_" + label;
    if (std::find(figure_files.begin(), figure_files.end(), figure) != figure_files.end())
      md << "Unit step of each reference from rest, on-axis output, best design of each "
            "optimiser.\n\n![step responses "
         << label << "](figures/" << figure << ".png)\n\n";
    for (const auto& o : p["optimizers"]) design_markdown(md, o["label"], o["best_design"]);
  }
  return md.str();
}

}  // namespace optbench
