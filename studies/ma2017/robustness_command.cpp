// `optbench-ma2017 robustness`: gain/phase margins at the plant input and a Monte
// Carlo over model uncertainty for one weighting z on one model file, as
// JSON. The controller is designed on the nominal model; each
// sample perturbs every model parameter independently (robustness.hpp).
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "../../cli/commands.hpp"
#include "../../core/errors.hpp"
#include "../../core/file_io.hpp"
#include "../../harness/stats.hpp"
#include "../../harness/version.hpp"
#include "paper_common.hpp"
#include "robustness.hpp"

namespace optbench::cli {

namespace {
struct RobustnessOptions {
  std::string model_file;
  std::vector<std::string> z;
  double rho = paper::default_rho;
  int samples = 1000;
  double spread = 0.2;
  std::uint64_t seed = 1;
  std::string samples_csv;
};
}  // namespace

void add_robustness_command(CLI::App& app, Dispatch& dispatch) {
  const auto cmd_and_options = add_command<RobustnessOptions>(
      app, "robustness", "Margins at the plant input and a model-uncertainty Monte Carlo (JSON)");
  CLI::App* const cmd = cmd_and_options.first;
  const auto opts = cmd_and_options.second;
  cmd->add_option("--model", opts->model_file,
                  "helicopter model file (optbench-helicopter-model/1); default: Mettler R-50");
  cmd->add_option("--x", opts->z,
                  "decision vector z1..z8 (n_i = 10^z_i), decimal numbers, spaces or commas")
      ->required()
      ->expected(1, 8);
  cmd->add_option("--rho", opts->rho, "Kalman filter weight Q_f = rho I (LTR)");
  cmd->add_option("--samples", opts->samples, "Monte Carlo samples");
  cmd->add_option("--spread", opts->spread, "each parameter scaled by 1 + U(-spread, spread)");
  cmd->add_option("--seed", opts->seed, "seed of the perturbation draws");
  cmd->add_option("--samples-csv", opts->samples_csv, "also write one CSV row per sample here")
      ->check(output_name());
  on_chosen(cmd, dispatch, [opts] {
    const heli::Model model = heli::load_model_or_default(opts->model_file);
    const auto z = paper::decision_vector("--x", opts->z);
    paper::check_rho(opts->rho);
    if (!opts->samples_csv.empty())
      check_writable("--samples-csv", opts->samples_csv);  // before the work
    const heli::Design design =
        heli::design_lqg(model, heli::Weights::from_exponents(z), opts->rho);
    const heli::MonteCarloResult mc =
        heli::monte_carlo(model, design, opts->samples, opts->spread, opts->seed);
    nlohmann::json out;
    out["model"] = model.name;
    out["z"] = z;
    out["rho"] = opts->rho;
    out["margins"] = paper::margins_json(design);
    out["monte_carlo"] = paper::monte_carlo_json(mc);
    out["build"] = build_info();
    if (!opts->samples_csv.empty()) paper::write_monte_carlo_csv(opts->samples_csv, mc);
    std::cout << out.dump(2) << "\n";
    return 0;
  });
}

OPTBENCH_REGISTER_COMMAND("robustness", 80, add_robustness_command);
}  // namespace optbench::cli
