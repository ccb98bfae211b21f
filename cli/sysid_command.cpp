// `optbench sysid generate|identify|validate`: system identification from
// hover flight records (Ma, Wu & Ding 2017, section 2). See problems/sysid/README.md.
// The command parses its options, calls problems/sysid/ and prints the report
// that problems/sysid/report.hpp builds, with its own arguments and the build.
#include <csignal>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "../core/errors.hpp"
#include "../core/optimizer.hpp"
#include "../harness/atomic_file.hpp"
#include "../harness/interrupt.hpp"
#include "../harness/json_io.hpp"
#include "../harness/version.hpp"
#include "../optimizers/registry.hpp"
#include "../problems/sysid/generator.hpp"
#include "../problems/sysid/identification.hpp"
#include "../problems/sysid/report.hpp"
#include "commands.hpp"

namespace optbench::cli {

namespace {

struct GenerateOptions {
  std::string model_file;
  std::string out_dir;
  sysid::GeneratorOptions generator;
};

struct IdentifyCliOptions {
  std::string records;
  std::string out_model;
  std::string prior_file;
  std::string true_model_file;
  std::string submodels = "attitude,velocity,heave-yaw";
  std::string optimizer = "de";
  std::string optimizer_params = "{}";
  std::int64_t budget = 4000;
  std::uint64_t seed = 1;
  int passes = 1;
  std::string search_cost = "pem";
  std::string refine_cost = "oe";
  int lm_iterations = 100;
};

struct ValidateOptions {
  std::string model_file;
  std::string records;
  std::string true_model_file;
  std::string trace_out;
  int passes = 1;
};

// SIGINT and SIGTERM (harness/interrupt.hpp) end a sysid command as they end
// `optbench run`: the work stops at the next check (each global-search
// evaluation, each Levenberg-Marquardt iteration, each record), nothing is
// written or printed on stdout, a message goes to stderr, exit 128 + signal.
struct Interrupted {
  int signal;
};
[[noreturn]] void throw_interrupted() { throw Interrupted{interrupt_signal()}; }
void check_interrupt() {
  if (interrupt_requested()) throw_interrupted();
}
int report_interrupt(const char* command, const Interrupted& i, const std::string& what) {
  std::cerr << "optbench: sysid " << command << " interrupted by "
            << (i.signal == SIGTERM ? "SIGTERM" : "SIGINT") << "; " << what << "\n";
  return 128 + i.signal;
}
// Stops a global search at the next evaluation once a signal arrived.
class StopOnInterrupt final : public Observer {
 public:
  [[nodiscard]] bool wants_stop() const override { return interrupt_requested(); }
};

std::vector<sysid::SubModel> parse_submodel_list(const std::string& text) {
  std::vector<sysid::SubModel> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(sysid::parse_submodel(item));
  if (out.empty()) throw ConfigError("--submodels = '" + text + "' names no sub-model");
  return out;
}

int run_generate(const GenerateOptions& o) {
  namespace fs = std::filesystem;
  const heli::Model model = heli::load_model_or_default(o.model_file);
  if (o.out_dir.empty()) throw ConfigError("--out: an output directory is required");
  fs::create_directories(o.out_dir);
  const auto records = sysid::generate_flight_records(model, o.generator);
  std::vector<std::string> files, written;
  const std::string truth_path = (fs::path(o.out_dir) / "true-model.json").string();
  try {
    check_interrupt();
    for (std::size_t i = 0; i < records.size(); ++i) {
      const std::string path = (fs::path(o.out_dir) / sysid::record_file_name(i)).string();
      sysid::write_flight_record(records[i], path);
      written.push_back(path);
      files.push_back(path);
      check_interrupt();
    }
    heli::save_model_file(model, truth_path);
    written.push_back(truth_path);
  } catch (...) {
    // No partial set of records (Ctrl-C, a failed write): what this run
    // wrote is removed again.
    for (const auto& path : written) remove_written_output(path);
    throw;
  }
  nlohmann::json out = sysid::generate_report(files, truth_path, o.generator);
  out["build"] = build_info();
  write_file_atomically(fs::path(o.out_dir) / "generator.json", out.dump(2) + "\n");
  std::cout << out.dump(2) << "\n";
  return 0;
}

int run_identify(const IdentifyCliOptions& o) {
  if (o.out_model.empty()) throw ConfigError("--out: a model file to write is required");
  check_writable("--out", o.out_model);
  check_interrupt();
  const auto records = sysid::read_flight_records(o.records);
  sysid::IdentifyOptions options;
  options.search_cost = sysid::parse_cost(o.search_cost);
  options.refine_cost = sysid::parse_cost(o.refine_cost);
  options.passes = o.passes;
  options.stages = parse_submodel_list(o.submodels);
  if (!o.prior_file.empty()) options.prior = heli::load_model_file(o.prior_file);
  options.lm.max_iterations = o.lm_iterations;
  options.seed = o.seed;
  options.stop = [] { return interrupt_requested(); };
  const auto optimizer =
      optimizer_registry().make(o.optimizer, parse_json_text("--params", o.optimizer_params));
  Termination termination;
  termination.max_evaluations = o.budget;
  const sysid::GlobalSearch search = [&](const Problem& problem, std::uint64_t seed) {
    StopOnInterrupt stop;
    Observer* const observers[] = {&stop};
    return optimize(*optimizer, problem, termination, seed, observers).best_x;
  };
  sysid::IdentifyReport report;
  try {
    report = sysid::identify(records, options, search);
  } catch (const sysid::Interrupted&) {
    throw_interrupted();
  }
  check_interrupt();
  heli::Model model = report.model;
  model.name = "identified from " + o.records;
  model.source = "optbench sysid identify (" + o.optimizer + " budget " + std::to_string(o.budget) +
                 " on " + o.search_cost + ", LM on " + o.refine_cost + ", " +
                 std::to_string(o.passes) + " smoothing passes, seed " + std::to_string(o.seed) +
                 ")";
  const std::string from_prior = sysid::parameters_not_identified(options.stages);
  model.notes = sysid::identified_model_notes(from_prior, options.prior.name);
  // The identification is never thrown away: when the write fails after
  // all, the model goes to stdout with the rest and the exit status is 1.
  std::string write_error;
  try {
    heli::save_model_file(model, o.out_model);
  } catch (const std::exception& e) {
    write_error = e.what();
  }
  if (interrupt_requested()) {  // arrived during the write: take it back
    if (write_error.empty()) remove_written_output(o.out_model);
    throw_interrupted();
  }
  nlohmann::json out{{"model_file", o.out_model},
                     {"records", sysid::resolve_record_paths(o.records)},
                     {"optimizer", o.optimizer},
                     {"optimizer_parameters", optimizer->parameters()},
                     {"budget_per_stage", o.budget},
                     {"seed", o.seed},
                     {"smoothing_passes", o.passes},
                     {"search_cost", o.search_cost},
                     {"refine_cost", o.refine_cost},
                     {"from_prior", from_prior},
                     {"stages", sysid::stages_report(report.stages)},
                     {"build", build_info()}};
  if (!o.true_model_file.empty())
    out["versus_true_model"] =
        sysid::parameter_errors(model, heli::load_model_file(o.true_model_file));
  if (!write_error.empty()) {
    out["model_file"] = nullptr;
    out["model"] = heli::model_to_json(model);
    out["write_error"] = write_error;
  }
  return print_result(out, "--out", write_error, "model");
}

int run_validate(const ValidateOptions& o) {
  if (!o.trace_out.empty()) check_writable("--trace-out", o.trace_out);
  const heli::Model model = heli::load_model_file(o.model_file);
  const auto records = sysid::read_flight_records(o.records);
  check_interrupt();
  sysid::ValidateOptions options;
  options.figure_trace = !o.trace_out.empty();
  options.stop = [] { return interrupt_requested(); };
  std::vector<sysid::RecordValidation> results;
  try {
    results = sysid::validate(model, records, o.passes, options);
  } catch (const sysid::Interrupted&) {
    throw_interrupted();
  }
  nlohmann::json out = sysid::validation_report(results);
  out["model_file"] = o.model_file;
  out["smoothing_passes"] = o.passes;
  out["build"] = build_info();
  if (!o.true_model_file.empty())
    out["versus_true_model"] =
        sysid::parameter_errors(model, heli::load_model_file(o.true_model_file));
  if (!o.trace_out.empty()) {
    check_interrupt();
    TextFile trace(o.trace_out);
    trace << sysid::validation_trace_csv(results.front(), o.model_file);
    trace.commit();
    if (interrupt_requested()) {  // arrived during the write: take the trace back
      remove_written_output(o.trace_out);
      throw_interrupted();
    }
    out["trace_file"] = o.trace_out;
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace

// A seed is a decimal integer in [0, 2^64-1]: "-1", "2^64" and "0x3" are
// usage errors, never a wrap-around (harness/json_io.hpp parse_unsigned).
static CLI::Validator seed_validator(const std::string& field) {
  return CLI::Validator(
      [field](std::string& text) -> std::string {
        try {
          (void)parse_unsigned(field, text);
          return {};
        } catch (const ConfigError& e) {
          return e.what();
        }
      },
      "UINT64");
}

namespace {

// `sysid NAME` with its options and its action, run(options) with SIGINT and
// SIGTERM caught: an interruption says on stderr that it left `what` (e.g.
// "no model written") and exits 128 + signal.
template <class Options>
std::pair<CLI::App*, std::shared_ptr<Options>> add_sysid_subcommand(
    CLI::App& sysid, Dispatch& dispatch, const char* name, const char* description,
    const char* what, int (*run)(const Options&)) {
  auto command = add_command<Options>(sysid, name, description);
  on_chosen(command.first, dispatch, [name, what, run, options = command.second] {
    const InterruptGuard guard(true);
    try {
      return run(*options);
    } catch (const Interrupted& stopped) {
      return report_interrupt(name, stopped, what);
    }
  });
  return command;
}

// The options identify and validate share.
void add_records_option(CLI::App* command, std::string& records) {
  command->add_option("--records", records, "directory of *.csv or comma-separated files")
      ->required();
}
void add_true_model_option(CLI::App* command, std::string& file) {
  command->add_option("--true-model", file, "known true model: report relative errors");
}
void add_passes_option(CLI::App* command, int& passes) {
  command->add_option("--passes", passes, "eq. (2) smoothing passes")->check(CLI::Range(0, 20));
}

}  // namespace

void add_sysid_command(CLI::App& app, Dispatch& dispatch) {
  auto* sysid = add_command_group(app, "sysid", "System identification from hover flight records");

  const auto gen_and_options = add_sysid_subcommand(*sysid, dispatch, "generate",
                                                    "Simulate hover flight records from a model",
                                                    "no records written", run_generate);
  CLI::App* const gen = gen_and_options.first;
  const auto g = gen_and_options.second;
  gen->add_option("--model", g->model_file, "heli model file (default: built-in Mettler R-50)");
  gen->add_option("--out", g->out_dir, "output directory")->required()->check(output_name());
  gen->add_option("--records", g->generator.records, "number of records (1..20)");
  gen->add_option("--duration", g->generator.duration, "seconds per record (>= 10)");
  gen->add_option("--seed", g->generator.seed, "seed")->check(seed_validator("--seed"));
  gen->add_option("--noise", g->generator.noise, "sensor noise and vibration multiplier (0: none)");
  gen->add_option("--vibration-hz", g->generator.vibration_hz, "structural vibration frequency");
  gen->add_option("--pilot-delay", g->generator.pilot_delay, "pilot delay in seconds");
  gen->add_option("--excitation", g->generator.excitation, "excitation amplitude multiplier");
  gen->add_option("--rate", g->generator.rate, "sample rate in Hz");

  const auto id_and_options = add_sysid_subcommand(*sysid, dispatch, "identify",
                                                   "Identify the model's parameters from records",
                                                   "no model written", run_identify);
  CLI::App* const id = id_and_options.first;
  const auto i = id_and_options.second;
  add_records_option(id, i->records);
  id->add_option("--out", i->out_model, "model file to write (heli format)")
      ->required()
      ->check(output_name());
  id->add_option("--prior", i->prior_file, "model file for parameters not identified");
  add_true_model_option(id, i->true_model_file);
  id->add_option("--submodels", i->submodels, "comma-separated: attitude,velocity,heave-yaw");
  id->add_option("--optimizer", i->optimizer, "global search optimiser (see `optbench list`)");
  id->add_option("--params", i->optimizer_params, "optimiser parameters as JSON");
  id->add_option("--budget", i->budget, "evaluations per sub-model")->check(CLI::PositiveNumber);
  id->add_option("--seed", i->seed, "seed")->check(seed_validator("--seed"));
  add_passes_option(id, i->passes);
  id->add_option("--search-cost", i->search_cost, "oe or pem, for the global search");
  id->add_option("--refine-cost", i->refine_cost, "oe or pem, for Levenberg-Marquardt");
  id->add_option("--lm-iterations", i->lm_iterations, "LM iteration limit")
      ->check(CLI::Range(0, 10000));

  const auto val_and_options = add_sysid_subcommand(
      *sysid, dispatch, "validate", "Fit of a model's simulated responses to records",
      "no result printed", run_validate);
  CLI::App* const val = val_and_options.first;
  const auto v = val_and_options.second;
  val->add_option("--model", v->model_file, "heli model file")->required();
  add_records_option(val, v->records);
  add_true_model_option(val, v->true_model_file);
  val->add_option("--trace-out", v->trace_out,
                  "CSV of measured vs model phi, theta, r (first record)")
      ->check(output_name());
  add_passes_option(val, v->passes);
}

OPTBENCH_REGISTER_COMMAND("sysid", 40, add_sysid_command);
}  // namespace optbench::cli
