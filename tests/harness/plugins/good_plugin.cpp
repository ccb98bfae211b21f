// A test plugin: one optimiser (uniform sampling, one batch per generation),
// one problem (a shifted sphere) and a report section that names the
// plugin's problem where a report has it, registered through OPTBENCH_PLUGIN.
#include <nlohmann/json.hpp>

#include "../../../core/plugin.hpp"

namespace {

void run_sampler(const optbench::Parameters& params, optbench::Evaluator& evaluator,
                 optbench::Rng& rng) {
  const optbench::Bounds& b = evaluator.bounds();
  optbench::Population pop(b.dimension(), params.integer("batch"));
  Eigen::VectorXd values;
  while (!evaluator.should_stop()) {
    for (Eigen::Index i = 0; i < pop.cols(); ++i)
      for (Eigen::Index j = 0; j < pop.rows(); ++j) pop(j, i) = rng.uniform(b.lower(j), b.upper(j));
    evaluator.evaluate(pop, values);
    evaluator.end_iteration();
  }
}

class ShiftedSphere final : public optbench::Problem {
 public:
  [[nodiscard]] std::string name() const override { return "test-plugin-sphere"; }
  [[nodiscard]] optbench::Bounds bounds() const override {
    return {optbench::Vector::Constant(3, -1.0), optbench::Vector::Constant(3, 2.0)};
  }
  [[nodiscard]] double evaluate(const optbench::VectorRef& x) const override {
    return (x.array() - 0.5).square().sum();
  }
};

}  // namespace

OPTBENCH_PLUGIN("test-good", host) {
  host.add_optimizer(optbench::optimizer_entry(
      {"test-plugin-sampler",
       "uniform sampling, from a test plugin",
       {optbench::ParameterSpec::integer("batch", 8, 1, 1000, "candidates per batch")},
       {},
       run_sampler}));
  host.add_problem({"test-plugin-sphere",
                    "shifted sphere, from a test plugin",
                    {},
                    [](const nlohmann::json&) -> std::unique_ptr<optbench::Problem> {
                      return std::make_unique<ShiftedSphere>();
                    }});
  optbench::ReportSection section;
  section.name = "test-plugin";
  section.best_design_summary = [](const nlohmann::json&) { return nlohmann::json(); };
  section.markdown = [](const nlohmann::json& stats, const std::vector<std::string>&) {
    for (const auto& p : stats.at("problems"))
      if (p.value("name", std::string()) == "test-plugin-sphere")
        return std::string("\n## From the test plugin\n\n`") + p.at("label").get<std::string>() +
               "` is the plugin's problem.\n";
    return std::string();
  };
  host.add_report_section(std::move(section));
}
