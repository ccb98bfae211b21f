// `optbench-ma2017 paper`: the data behind results/paper/, in plain CSV.
//   optbench-ma2017 paper figures --best z1..z8 --baseline z1..z8 --out DIR
//       Fig. 9 step responses and their metrics, Fig. 10 loop transfer
//       recovery sweep, margins, Figs. 11-13 simulated flight test.
//   optbench-ma2017 paper convergence --runs RESULTS_DIR --out DIR
//       Fig. 8: best-so-far per evaluation and per iteration (quartiles over
//       runs), final values, Mann-Whitney U + A12 + Holm at several budgets.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <set>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "../../cli/commands.hpp"
#include "../../core/errors.hpp"
#include "../../core/file_io.hpp"
#include "../../harness/json_io.hpp"
#include "../../harness/run_record.hpp"
#include "../../harness/stats.hpp"
#include "../../harness/version.hpp"
#include "flight/mission.hpp"
#include "paper_common.hpp"

namespace optbench::cli {

namespace fs = std::filesystem;
using heli::Design;

namespace {

// A CSV built in memory; its `commit()` writes it (core/file_io.hpp).
TextFile open_csv(const fs::path& path) {
  TextFile out(path);
  out << std::setprecision(10);
  return out;
}

struct FiguresOptions {
  std::string model_file;
  std::vector<std::string> best, baseline;  // words of z1..z8 (decision_vector)
  double rho = paper::default_rho;
  std::uint64_t seed = 1;
  std::string out = "results/paper/data";
};

void write_steps(const fs::path& dir, const std::map<std::string, Design>& designs,
                 const heli::Model& model) {
  static const char* const axes[] = {"north", "east", "down", "heading"};
  auto traces = open_csv(dir / "fig9_steps.csv");
  auto metrics = open_csv(dir / "fig9_metrics.csv");
  traces << "design,step,t,north,east,down,psi,col,lat,lon,ped\n";
  metrics << "design,step,overshoot_percent,rise_time_s,settling_time_s,peak_cross_position_m,"
             "peak_cross_heading_rad,F\n";
  for (const auto& [label, design] : designs) {
    const auto loop = heli::flight::hover_closed_loop(model.a_matrix(), model.b_matrix(), design,
                                                      heli::flight::InnerFeedback::state);
    const double cost = heli::flight::step_cost(loop);
    for (int axis = 0; axis < 4; ++axis) {
      Eigen::Vector4d ref = Eigen::Vector4d::Zero();
      ref(axis) = 1.0;  // 1 m, or 1 rad of heading
      const auto trace = heli::flight::simulate_step(loop, ref, 20.0, 0.01);
      for (Eigen::Index k = 0; k < trace.outputs.rows(); k += 5) {  // 20 Hz to plot
        traces << label << "," << axes[axis] << "," << static_cast<double>(k) * trace.dt;
        for (int c = 0; c < 3; ++c) traces << "," << trace.outputs(k, c);
        traces << "," << trace.outputs(k, heli::flight::output_state + heli::State::psi);
        for (int c = 0; c < 4; ++c)
          traces << "," << trace.outputs(k, heli::flight::output_input + c);
        traces << "\n";
      }
      // Metrics on a longer horizon so slow settling is measured, not cut off.
      const auto long_trace = heli::flight::simulate_step(loop, ref, 60.0, 0.01);
      const auto m = heli::flight::step_metrics(long_trace, axis, 1.0);
      metrics << label << "," << axes[axis] << "," << m.overshoot_percent << "," << m.rise_time
              << "," << m.settling_time << "," << m.peak_cross_position << ","
              << m.peak_cross_heading << "," << cost << "\n";
    }
  }
  traces.commit();
  metrics.commit();
}

void write_recovery(const fs::path& dir, const std::map<std::string, Design>& designs) {
  const control::Vector omegas = control::logspace(-2, 3, 301);
  auto sv = open_csv(dir / "fig10_singular_values.csv");
  auto gap = open_csv(dir / "fig10_recovery_gap.csv");
  sv << "design,loop,rho,omega,s1,s2,s3\n";
  gap << "design,rho,gap_db,gap_low_db,closed_loop_stable\n";
  for (const auto& [label, design] : designs) {
    const control::Matrix target = control::singular_values(heli::target_loop(design), omegas);
    for (Eigen::Index i = 0; i < omegas.size(); ++i)
      sv << label << ",target,0," << omegas(i) << "," << target(0, i) << "," << target(1, i) << ","
         << target(2, i) << "\n";
    for (int e = 0; e <= 10; ++e) {
      const double rho = std::pow(10.0, e);
      const heli::LoopRecovery c = heli::loop_recovery(design, rho, omegas);
      gap << label << "," << rho << "," << c.gap_db << "," << c.gap_low_db << ","
          << c.closed_loop_stable << "\n";
      if (e % 2 != 0) continue;  // the figure shows every second decade
      for (Eigen::Index i = 0; i < omegas.size(); ++i)
        sv << label << ",lqg," << rho << "," << omegas(i) << "," << c.loop(0, i) << ","
           << c.loop(1, i) << "," << c.loop(2, i) << "\n";
    }
  }
  sv.commit();
  gap.commit();
}

void write_margins(const fs::path& dir, const std::map<std::string, Design>& designs) {
  auto out = open_csv(dir / "margins.csv");
  out << "design,loop,channel,gain_margin_upper_db,gain_margin_lower_db,phase_margin_deg,"
         "phase_crossover_rad_s,gain_crossover_rad_s\n";
  static const char* const channels[] = {"lat", "lon", "ped"};
  for (const auto& [label, design] : designs) {
    for (const char* loop : {"target", "lqg"}) {
      const auto margins = heli::loop_at_a_time_margins(
          std::string(loop) == "target" ? heli::target_loop(design) : heli::lqg_input_loop(design));
      for (std::size_t j = 0; j < margins.size(); ++j) {
        const auto& m = margins[j];
        out << label << "," << loop << "," << channels[j] << "," << m.gain_upper_db << ","
            << m.gain_lower_db << "," << m.phase_margin_deg << "," << m.phase_crossover << ","
            << m.gain_crossover << "\n";
      }
    }
  }
  out.commit();
}

void write_flight(const fs::path& dir, const std::map<std::string, Design>& designs,
                  const heli::Model& model, std::uint64_t seed) {
  const heli::flight::Mission mission = heli::flight::paper_mission();
  auto legs = open_csv(dir / "flight_legs.csv");
  legs << "design,condition,leg,start_s,end_s,rms_m,max_m,heading_rms_deg,heading_max_deg\n";
  for (const auto& [label, design] : designs) {
    for (const char* condition : {"ideal", "noise", "noise+gust"}) {
      heli::flight::FlightConditions c;
      c.seed = seed;
      c.noise = std::string(condition) != "ideal";
      c.gust = std::string(condition) == "noise+gust";
      const heli::flight::FlightLog log = heli::flight::fly(model, design, mission, c);
      for (const auto& e : heli::flight::leg_errors(mission, log))
        legs << label << "," << condition << "," << e.name << "," << e.start << "," << e.end << ","
             << e.rms << "," << e.max << "," << e.heading_rms_deg << "," << e.heading_max_deg
             << "\n";
      if (std::string(condition) != "noise+gust") continue;
      auto trace = open_csv(dir / ("flight_trace_" + label + ".csv"));  // 10 Hz is enough to plot
      for (std::size_t j = 0; j < log.columns.size(); ++j)
        trace << (j ? "," : "") << log.columns[j];
      trace << "\n";
      const auto stride = static_cast<Eigen::Index>(std::lround(0.1 / c.dt));
      for (Eigen::Index k = 0; k < log.data.rows(); k += stride) {
        for (Eigen::Index j = 0; j < log.data.cols(); ++j)
          trace << (j ? "," : "") << log.data(k, j);
        trace << "\n";
      }
      trace.commit();
    }
  }
  const heli::flight::FlightConditions c;
  const nlohmann::json conditions{
      {"dt_s", c.dt},
      {"seed", seed},
      {"gps_position_sigma_m", c.gps_position_sigma},
      {"gps_velocity_sigma_m_s", c.gps_velocity_sigma},
      {"gps_rate_hz", c.gps_rate_hz},
      {"attitude_sigma_deg", c.attitude_sigma_deg},
      {"heading_sigma_deg", c.heading_sigma_deg},
      {"turbulence_sigma_horizontal_m_s", c.turbulence_sigma_horizontal},
      {"turbulence_sigma_vertical_m_s", c.turbulence_sigma_vertical},
      {"turbulence_length_horizontal_m", c.turbulence_length_horizontal},
      {"turbulence_length_vertical_m", c.turbulence_length_vertical},
      {"turbulence_airspeed_m_s", c.turbulence_airspeed},
      {"duration_s", heli::flight::mission_duration(mission)}};
  write_file_atomically(dir / "flight_conditions.json", conditions.dump(2) + "\n");
  auto waypoints = open_csv(dir / "flight_mission.csv");
  waypoints << "leg,kind,north,east,down,speed_m_s,hover_s,yaw_deg\n";
  for (const auto& leg : mission.legs)
    waypoints << leg.name << "," << (leg.hover ? "hover" : "move") << "," << leg.target(0) << ","
              << leg.target(1) << "," << leg.target(2) << "," << leg.speed << ","
              << leg.hover_seconds << "," << leg.yaw_deg << "\n";
  waypoints.commit();
  legs.commit();
}

struct ConvergenceOptions {
  std::string runs;
  std::string out = "results/paper/data";
  std::vector<double> budget_fractions = {0.05, 0.1, 0.25, 0.5, 1.0};
};

// Best-so-far of a run after `evaluation` evaluations (its trace is a step function).
double best_after(const ConvergenceTrace& t, std::int64_t evaluation) {
  const auto it = std::upper_bound(t.evaluations.begin(), t.evaluations.end(), evaluation);
  if (it == t.evaluations.begin()) return std::numeric_limits<double>::quiet_NaN();
  return t.best[static_cast<std::size_t>(it - t.evaluations.begin() - 1)];
}

// The complete run records under --runs, all of one problem: Fig. 8
// compares optimisers on one problem, so runs of several problems (or
// budgets) would be pooled into one sample and are refused.
std::vector<RunRecord> read_one_problem_runs(const ConvergenceOptions& o,
                                             std::vector<std::string>& skipped) {
  auto records = read_all_run_records(o.runs, &skipped);
  if (records.empty()) throw ConfigError("--runs = '" + o.runs + "' holds no complete run files");
  std::set<std::string> problems;
  for (const auto& r : records) problems.insert(r.problem_label);
  if (problems.size() > 1) {
    std::string names;
    for (const auto& p : problems) names += (names.empty() ? "" : ", ") + p;
    throw ConfigError("--runs = '" + o.runs + "' holds runs of " + std::to_string(problems.size()) +
                      " problems (" + shorten_for_message(names, 200) +
                      "); the convergence figure needs the runs of one problem (a directory "
                      "of a one-problem suite)");
  }
  return records;
}

using ByOptimizer = std::map<std::string, std::vector<const RunRecord*>>;

// Per evaluation: 100 log-spaced checkpoints up to the budget.
void write_per_evaluation(const fs::path& dir, const ByOptimizer& by_optimizer,
                          std::int64_t budget) {
  auto per_eval = open_csv(dir / "fig8_per_evaluation.csv");
  per_eval << "optimizer,evaluations,runs,median,q1,q3\n";
  for (const auto& [label, runs] : by_optimizer) {
    std::int64_t last = -1;
    for (int i = 0; i < 100; ++i) {
      const auto e = static_cast<std::int64_t>(
          std::ceil(std::pow(static_cast<double>(budget), (i + 1) / 100.0)));
      if (e == last) continue;
      last = e;
      std::vector<double> v;
      for (const auto* r : runs) {
        const double b = best_after(r->trace, e);
        if (std::isfinite(b)) v.push_back(b);
      }
      if (v.size() != runs.size()) continue;  // quartiles only once every run has a value
      const auto s = stats::summarize(v);
      per_eval << label << "," << e << "," << v.size() << "," << s.median << "," << s.q1 << ","
               << s.q3 << "\n";
    }
  }
  per_eval.commit();
}

// Per iteration, as the paper plots it (with the evaluations that costs).
void write_per_iteration(const fs::path& dir, const ByOptimizer& by_optimizer) {
  auto per_iter = open_csv(dir / "fig8_per_iteration.csv");
  per_iter << "optimizer,iteration,runs,median,q1,q3,median_evaluations\n";
  for (const auto& [label, runs] : by_optimizer) {
    std::size_t iterations = std::numeric_limits<std::size_t>::max();
    for (const auto* r : runs) iterations = std::min(iterations, dense_iteration_prefix(r->trace));
    for (std::size_t i = 0; i < iterations; ++i) {
      std::vector<double> v, e;
      for (const auto* r : runs) {
        v.push_back(r->trace.iteration_best[i]);
        e.push_back(static_cast<double>(r->trace.iteration_evaluations[i]));
      }
      const auto s = stats::summarize(v);
      per_iter << label << "," << i + 1 << "," << v.size() << "," << s.median << "," << s.q1 << ","
               << s.q3 << "," << stats::summarize(e).median << "\n";
    }
  }
  per_iter.commit();
}

// Final values per optimiser.
void write_finals(const fs::path& dir, const ByOptimizer& by_optimizer) {
  auto finals = open_csv(dir / "fig8_final.csv");
  finals << "optimizer,runs,median,q1,q3,mean,sd,min,max,iterations_median\n";
  for (const auto& [label, runs] : by_optimizer) {
    std::vector<double> v, it;
    for (const auto* r : runs) {
      v.push_back(r->result.best_value);
      it.push_back(static_cast<double>(r->result.iterations));
    }
    const auto s = stats::summarize(v);
    finals << label << "," << s.n << "," << s.median << "," << s.q1 << "," << s.q3 << "," << s.mean
           << "," << s.sd << "," << s.min << "," << s.max << "," << stats::summarize(it).median
           << "\n";
  }
  finals.commit();
}

// Pairwise tests at fixed evaluation budgets and at fixed iteration counts;
// Holm over all pairs at one budget (the family of one table row).
void write_tests(const fs::path& dir, const ByOptimizer& by_optimizer,
                 const std::vector<RunRecord>& records, std::int64_t budget,
                 const std::vector<double>& budget_fractions) {
  auto tests = open_csv(dir / "fig8_tests.csv");
  tests << "unit,at,a,b,median_a,median_b,u,z,p,p_holm,exact,a12,magnitude\n";
  std::vector<std::string> labels;
  for (const auto& [label, runs] : by_optimizer) labels.push_back(label);
  const auto compare = [&](const std::string& unit, std::int64_t at, auto&& value_of) {
    struct Row {
      std::string a, b;
      double ma, mb;
      stats::MannWhitney mw;
    };
    std::vector<Row> rows;
    std::vector<double> p;
    for (std::size_t i = 0; i < labels.size(); ++i)
      for (std::size_t j = i + 1; j < labels.size(); ++j) {
        std::vector<double> x, y;
        for (const auto* r : by_optimizer.at(labels[i])) x.push_back(value_of(*r));
        for (const auto* r : by_optimizer.at(labels[j])) y.push_back(value_of(*r));
        if (std::any_of(x.begin(), x.end(), [](double v) { return !std::isfinite(v); }) ||
            std::any_of(y.begin(), y.end(), [](double v) { return !std::isfinite(v); }))
          continue;
        Row row{labels[i], labels[j], stats::summarize(x).median, stats::summarize(y).median,
                stats::mann_whitney(x, y)};
        p.push_back(row.mw.p);
        rows.push_back(row);
      }
    const auto holm = stats::holm_adjust(p);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const auto& r = rows[k];
      tests << unit << "," << at << "," << r.a << "," << r.b << "," << r.ma << "," << r.mb << ","
            << r.mw.u << "," << r.mw.z << "," << r.mw.p << "," << holm[k] << "," << r.mw.exact
            << "," << r.mw.a12 << "," << stats::a12_magnitude(r.mw.a12) << "\n";
    }
  };
  for (double f : budget_fractions) {
    const auto at = static_cast<std::int64_t>(std::llround(f * static_cast<double>(budget)));
    compare("evaluations", at, [at](const RunRecord& r) { return best_after(r.trace, at); });
  }
  std::size_t common_iterations = std::numeric_limits<std::size_t>::max();
  for (const auto& r : records)
    common_iterations = std::min(common_iterations, dense_iteration_prefix(r.trace));
  for (double f : budget_fractions) {
    const auto at = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(std::llround(f * static_cast<double>(common_iterations))));
    compare("iterations", at, [at](const RunRecord& r) {
      return r.trace.iteration_best[static_cast<std::size_t>(at - 1)];
    });
  }
  tests.commit();
}

// The best weighting found by any run: the controller of Figs. 9-13.
void write_best(const fs::path& dir, const std::vector<RunRecord>& records) {
  const RunRecord* best = &records.front();
  for (const auto& r : records)
    if (r.result.best_value < best->result.best_value) best = &r;
  auto best_out = open_csv(dir / "fig8_best.csv");
  best_out << std::setprecision(17) << "optimizer,run,F,z1,z2,z3,z4,z5,z6,z7,z8\n"
           << best->optimizer_label << "," << best->run << "," << best->result.best_value;
  for (double z : as_std_vector(best->result.best_x)) best_out << "," << z;
  best_out << "\n";
  best_out.commit();
}

int write_convergence(const ConvergenceOptions& o) {
  std::vector<std::string> skipped;
  const std::vector<RunRecord> records = read_one_problem_runs(o, skipped);
  const fs::path dir(o.out);
  fs::create_directories(dir);
  ByOptimizer by_optimizer;  // one problem expected
  std::int64_t budget = 0;
  for (const auto& r : records) {
    by_optimizer[r.optimizer_label].push_back(&r);
    budget = std::max(budget, r.budget_evaluations);
  }
  write_per_evaluation(dir, by_optimizer, budget);
  write_per_iteration(dir, by_optimizer);
  write_finals(dir, by_optimizer);
  write_tests(dir, by_optimizer, records, budget, o.budget_fractions);
  write_best(dir, records);
  std::cout << "wrote Fig. 8 data for " << records.size() << " runs (" << skipped.size()
            << " incomplete files skipped) to " << dir.string() << "\n";
  return 0;
}

}  // namespace

void add_paper_command(CLI::App& app, Dispatch& dispatch) {
  auto* cmd = add_command_group(app, "paper", "Data of the paper reproduction (results/paper)");

  const auto figures_and_options =
      add_command<FiguresOptions>(*cmd, "figures", "Figs. 9-13 and margins for two weightings");
  CLI::App* const figures = figures_and_options.first;
  const auto fo = figures_and_options.second;
  figures->add_option("--model", fo->model_file, "model file; default: Mettler R-50");
  figures->add_option("--best", fo->best, "tuned z1..z8, spaces or commas")
      ->required()
      ->expected(1, 8);
  figures->add_option("--baseline", fo->baseline, "hand-tuned z1..z8, spaces or commas")
      ->required()
      ->expected(1, 8);
  figures->add_option("--rho", fo->rho, "Kalman weight of the LQG/LTR controller");
  figures->add_option("--seed", fo->seed, "seed of the flight test's noise and gusts");
  figures->add_option("--out", fo->out, "output folder")->check(output_name());
  on_chosen(figures, dispatch, [fo] {
    const heli::Model model = heli::load_model_or_default(fo->model_file);
    paper::check_rho(fo->rho);
    std::map<std::string, Design> designs;
    designs["best"] = heli::design_lqg(
        model, heli::Weights::from_exponents(paper::decision_vector("--best", fo->best)), fo->rho);
    designs["baseline"] = heli::design_lqg(
        model, heli::Weights::from_exponents(paper::decision_vector("--baseline", fo->baseline)),
        fo->rho);
    const fs::path dir(fo->out);
    fs::create_directories(dir);
    write_steps(dir, designs, model);
    write_recovery(dir, designs);
    write_margins(dir, designs);
    write_flight(dir, designs, model, fo->seed);
    std::cout << "wrote Figs. 9-13 data to " << dir.string() << "\n";
    return 0;
  });

  const auto conv_and_options =
      add_command<ConvergenceOptions>(*cmd, "convergence", "Fig. 8 data from a results directory");
  CLI::App* const conv = conv_and_options.first;
  const auto co = conv_and_options.second;
  conv->add_option("--runs", co->runs, "results directory of `optbench run`")->required();
  conv->add_option("--out", co->out, "output folder")->check(output_name());
  on_chosen(conv, dispatch, [co] { return write_convergence(*co); });
}

OPTBENCH_REGISTER_COMMAND("paper", 90, add_paper_command);
}  // namespace optbench::cli
