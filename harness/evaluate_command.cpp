// `optbench evaluate`: one candidate of one problem. For the helicopter
// problem it prints the whole design (gains, conversion unit, closed-loop
// eigenvalues, Riccati residuals) next to f, so a control engineer can
// inspect a tuned controller.
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "harness/commands.hpp"
#include "harness/json_io.hpp"
#include "harness/version.hpp"
#include "problems/helicopter/design.hpp"
#include "problems/registry.hpp"

namespace optbench::cli {

namespace {
struct EvaluateOptions {
  std::string problem = "helicopter";
  std::string problem_options = "{}";
  std::string x;
  std::string weights;
  std::string model;
};

Vector parse_list(const std::string& field, const std::string& text) {
  const std::vector<double> values = parse_number_list(field, text);
  return Eigen::Map<const Vector>(values.data(), static_cast<Eigen::Index>(values.size()));
}

nlohmann::json to_json(const control::Matrix& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::vector<double> row(static_cast<std::size_t>(m.cols()));
    for (Eigen::Index j = 0; j < m.cols(); ++j) row[static_cast<std::size_t>(j)] = m(i, j);
    rows.push_back(row);
  }
  return rows;
}
std::vector<double> to_vector(const Vector& v) { return {v.data(), v.data() + v.size()}; }

std::string outcome_name(heli::Fitness::Outcome o) {
  switch (o) {
    case heli::Fitness::Outcome::ok: return "ok";
    case heli::Fitness::Outcome::design_failed: return "design_failed";
    case heli::Fitness::Outcome::unstable: return "unstable";
  }
  return "unknown";
}

int evaluate_helicopter(const EvaluateOptions& o, const nlohmann::json& problem_options) {
  // Same option validation as the registry; --model overrides "model".
  nlohmann::json options = problem_options;
  if (!o.model.empty()) options["model"] = o.model;
  (void)problem_registry().make("helicopter", options);  // validates the options
  const std::string model_path = options.value("model", std::string());
  const heli::Model model = model_path.empty() ? heli::mettler_r50() : heli::load_model_file(model_path);
  const heli::FitnessOptions fitness_options{options.value("l1", 1.0), options.value("l2", 1.0)};

  Vector z;
  heli::Weights weights;
  if (!o.x.empty()) {
    z = parse_list("--x", o.x);
    if (z.size() != 8)
      throw ConfigError("--x: problem 'helicopter' needs 8 values z1..z8, got " +
                        std::to_string(z.size()));
    for (Eigen::Index i = 0; i < 8; ++i)
      if (z(i) < -2.0 || z(i) > 4.0)
        throw ConfigError("--x[" + std::to_string(i) + "] = " + std::to_string(z(i)) +
                          " is outside the problem's box [-2, 4] (use --weights for raw weights)");
    weights = heli::Weights::from_exponents(z);
  } else {
    const Vector n = parse_list("--weights", o.weights);
    if (n.size() != 8)
      throw ConfigError("--weights: problem 'helicopter' needs 8 values n1..n8, got " +
                        std::to_string(n.size()));
    weights = heli::Weights::from_values(n);
    z = n.array().log10();
  }

  const heli::FitnessEvaluator evaluator(model, fitness_options);
  const heli::Fitness fit = evaluator.evaluate(weights, heli::FitnessDetail::with_eigenvalues);
  const heli::Design d = heli::design_controller(model, weights);
  nlohmann::json out{{"problem", "helicopter"},
                     {"model", {{"name", model.name}, {"file", model_path}}},
                     {"l1", fitness_options.l1},
                     {"l2", fitness_options.l2},
                     {"z", to_vector(z)},
                     {"weights", std::vector<double>(weights.n.begin(), weights.n.end())},
                     {"f", fit.f},
                     {"itae", fit.itae},
                     {"effort", fit.effort},
                     {"stable", fit.stable},
                     {"max_real_eig", fit.max_real_eig},
                     {"outcome", outcome_name(fit.outcome)},
                     {"design_status", heli::to_string(d.status)},
                     {"K", to_json(d.K)},
                     {"K_x", to_json(d.K_x)},
                     {"K_i", to_json(d.K_i)},
                     {"F", to_json(d.F_gain)},
                     {"G_a", to_json(d.G_a)},
                     {"G_a_condition", d.G_a_condition},
                     {"inner_riccati_residual", d.inner_residual},
                     {"outer_riccati_residual", d.outer_residual},
                     {"inner_closed_loop_max_real", d.inner_max_real},
                     {"outer_closed_loop_max_real", d.outer_max_real},
                     {"build", build_info()}};
  if (!d.failure.empty()) out["design_failure"] = d.failure;
  if (d.status == heli::DesignStatus::ok) {
    nlohmann::json eig = nlohmann::json::array();
    for (Eigen::Index i = 0; i < d.closed_loop_eigenvalues.size(); ++i)
      eig.push_back({d.closed_loop_eigenvalues(i).real(), d.closed_loop_eigenvalues(i).imag()});
    out["closed_loop_eigenvalues"] = eig;
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}
}  // namespace

void add_evaluate_command(CLI::App& app, Dispatch& dispatch) {
  auto opts = std::make_shared<EvaluateOptions>();
  auto* cmd = app.add_subcommand("evaluate", "Evaluate one candidate (helicopter: show the design)");
  cmd->add_option("--problem", opts->problem, "problem name (default helicopter)");
  cmd->add_option("--problem-options", opts->problem_options, "problem options as JSON");
  auto* x_option = cmd->add_option("--x", opts->x, "decision vector, comma separated (z1,...,z8)");
  auto* weights_option = cmd->add_option("--weights", opts->weights,
                            "helicopter only: raw weights n1,...,n8 (n = 10^z)");
  x_option->excludes(weights_option);
  cmd->add_option("--model", opts->model, "helicopter only: model file (JSON)");
  cmd->callback([opts, &dispatch] {
    dispatch.action = [opts] {
      const nlohmann::json options = parse_json_text("--problem-options", opts->problem_options);
      if (opts->x.empty() && opts->weights.empty())
        throw ConfigError("evaluate: give --x (or --weights for the helicopter)");
      if (opts->problem == "helicopter") return evaluate_helicopter(*opts, options);
      if (!opts->weights.empty() || !opts->model.empty())
        throw ConfigError("--weights/--model: only for problem 'helicopter', not '" +
                          opts->problem + "'");
      const auto problem = problem_registry().make(opts->problem, options);
      const Vector x = parse_list("--x", opts->x);
      if (x.size() != problem->dimension())
        throw ConfigError("--x: problem '" + opts->problem + "' needs " +
                          std::to_string(problem->dimension()) + " values, got " +
                          std::to_string(x.size()));
      const double f = problem->evaluate(x);
      nlohmann::json out{{"problem", problem->name()}, {"x", to_vector(x)}, {"f", f}};
      std::cout << out.dump(2) << "\n";
      return 0;
    };
  });
}

}  // namespace optbench::cli
