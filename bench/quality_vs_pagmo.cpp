// Solution quality of optbench's optimisers side by side with pagmo2's at
// equal evaluation budgets (a benchmark, not a timed test).
//
//   quality_vs_pagmo run [--seeds 15] [--classic-budget 200000]
//                        [--bbob-budget 100000] [--bbob-dimension 10]
//                        [--functions all|classic|bbob|LABEL,...] [--jobs 2]
//                        [--algorithms NAME,...] --out FILE.csv
//   quality_vs_pagmo report FILE.csv          (Markdown tables on stdout)
//
// Problems: Sphere, Rastrigin, Rosenbrock, Ackley at D = 30 (problems/classic)
// and, when the `bbob` family is registered, the 24 BBOB functions at D = 10.
// Run s of a BBOB function uses instance s (COCO's practice: one run on each
// of 15 instances); both sides see exactly the same objective (pagmo calls
// the optbench Problem through a small user-defined problem).
//
// Budgets are exact on both sides: the pagmo problem counts evaluations and
// throws once the budget is spent, so the value of a pagmo run is the best of
// exactly `budget` evaluations. pagmo algorithms get their default parameters
// and population 20 (bee_colony: 20 food sources, cmaes: lambda = 4 + floor(3
// ln D) as in optbench); ftol/xtol are 1e-300 for de, sade and de1220 (never
// stop early, as in bench_optimizers.cpp) and 1e-12 for cmaes, whose numerics
// degrade otherwise; whenever an evolve() returns with budget left the
// algorithm restarts from a fresh random population (independent restarts).
// optbench optimisers run with their registry defaults, one thread.
// --algorithms restricts the run to some algorithms; an optbench name may
// carry parameter overrides as NAME/KEY=VALUE[/KEY=VALUE...] (VALUE is JSON,
// e.g. jde/population=20), which is also its label in the CSV.
//
// Report: per function and pair, Mann-Whitney U (two-sided), Vargha-Delaney
// A12 and Holm's correction over the pairs of that function
// (harness/stats.hpp); a win/loss needs Holm-adjusted p < 0.05. Values are
// f - f_opt floored at 1e-8, COCO's final target precision: two runs that
// both reached it count as equal.
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include "../core/optimizer.hpp"
#include "../harness/stats.hpp"
#include "../optimizers/registry.hpp"
#include "../problems/registry.hpp"
#include "quality_pagmo_side.hpp"

namespace {

constexpr double kFloor = 1e-8;

struct ProblemCase {
  std::string label;  // e.g. "sphere-30" or "bbob-f01"
  std::string suite;  // "classic" or "bbob"
  std::string name;
  nlohmann::json options;
  bool per_seed_instance = false;
  std::int64_t budget = 0;
};

std::unique_ptr<optbench::Problem> make_problem(const ProblemCase& c, int seed) {
  nlohmann::json options = c.options;
  if (c.per_seed_instance) options["instance"] = seed;
  return optbench::problem_registry().make(c.name, options);
}

// ---- pagmo side: bench/quality_pagmo_side.cpp -------------------------

double run_pagmo(const std::string& name, const optbench::Problem& problem, std::int64_t budget,
                 unsigned seed) {
  const optbench::Bounds bounds = problem.bounds();
  const std::vector<double> lower(bounds.lower.data(), bounds.lower.data() + bounds.lower.size());
  const std::vector<double> upper(bounds.upper.data(), bounds.upper.data() + bounds.upper.size());
  const auto objective = [&problem](const double* x, std::size_t n) {
    const Eigen::Map<const Eigen::VectorXd> v(x, static_cast<Eigen::Index>(n));
    double f = problem.failure_value();
    try {
      f = problem.evaluate(v);
    } catch (const std::exception&) {
    }
    return std::isfinite(f) ? f : problem.failure_value();
  };
  return quality::run_pagmo(name, objective, lower, upper, budget, seed);
}

// ---- optbench side -----------------------------------------------------

// "jde/population=20/tau1=0.2" -> registry name "jde" and {"population": 20, "tau1": 0.2}.
std::pair<std::string, nlohmann::json> parse_algorithm(const std::string& label) {
  nlohmann::json parameters = nlohmann::json::object();
  std::size_t slash = label.find('/');
  const std::string name = label.substr(0, slash);
  while (slash != std::string::npos) {
    const std::size_t next = label.find('/', slash + 1);
    const std::string item =
        label.substr(slash + 1, next == std::string::npos ? next : next - slash - 1);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument("algorithm override without '=': " + item);
    parameters[item.substr(0, eq)] = nlohmann::json::parse(item.substr(eq + 1));
    slash = next;
  }
  return {name, parameters};
}

double run_optbench(const std::string& label, const optbench::Problem& problem, std::int64_t budget,
                    unsigned seed) {
  const auto [name, parameters] = parse_algorithm(label);
  const auto opt = optbench::optimizer_registry().make(name, parameters);
  optbench::Termination t;
  t.max_evaluations = budget;
  optbench::EvaluatorOptions options;
  options.parallel = false;
  return optbench::optimize(*opt, problem, t, seed, {}, options).best_value;
}

// ---- run ---------------------------------------------------------------

struct Task {
  const ProblemCase* problem;
  std::string algorithm;
  int seed;
};

std::string arg_value(int argc, char** argv, const std::string& key, const std::string& def) {
  for (int i = 2; i + 1 < argc; ++i)
    if (argv[i] == key) return argv[i + 1];
  return def;
}

int run_command(int argc, char** argv) {
  const int seeds = std::stoi(arg_value(argc, argv, "--seeds", "15"));
  const std::int64_t classic_budget =
      std::stoll(arg_value(argc, argv, "--classic-budget", "200000"));
  const std::int64_t bbob_budget = std::stoll(arg_value(argc, argv, "--bbob-budget", "100000"));
  const int bbob_dimension = std::stoi(arg_value(argc, argv, "--bbob-dimension", "10"));
  const std::string which = arg_value(argc, argv, "--functions", "all");
  const int jobs = std::max(1, std::stoi(arg_value(argc, argv, "--jobs", "2")));
  const std::string out = arg_value(argc, argv, "--out", "");
  if (out.empty()) {
    std::cerr << "run: --out FILE.csv is required\n";
    return 2;
  }

  std::vector<ProblemCase> problems;
  const bool listed = which != "all" && which != "classic" && which != "bbob";
  auto wanted_label = [&](const std::string& label) {
    return (',' + which + ',').find(',' + label + ',') != std::string::npos;
  };
  if (which == "all" || which == "classic" || listed)
    for (const char* f : {"sphere", "rastrigin", "rosenbrock", "ackley"})
      if (!listed || wanted_label(std::string(f) + "-30"))
        problems.push_back(
            {std::string(f) + "-30", "classic", f, {{"dimension", 30}}, false, classic_budget});
  const bool have_bbob = optbench::problem_registry().contains("bbob");
  if (have_bbob && (which == "all" || which == "bbob" || listed))
    for (int f = 1; f <= 24; ++f) {
      char label[16];
      std::snprintf(label, sizeof label, "bbob-f%02d", f);
      if (listed && !wanted_label(label)) continue;
      problems.push_back({label,
                          "bbob",
                          "bbob",
                          {{"function", f}, {"dimension", bbob_dimension}},
                          true,
                          bbob_budget});
    }

  // optbench optimisers present in the registry, then the pagmo ones.
  std::vector<std::string> algorithms;
  const std::string only = arg_value(argc, argv, "--algorithms", "");
  if (!only.empty()) {
    std::stringstream list(only);
    for (std::string a; std::getline(list, a, ',');)
      if (!a.empty()) algorithms.push_back(a);
  } else {
    for (const char* a : {"cmaes", "lshade", "jade", "jde", "de", "ga", "pso", "abc", "random"})
      if (optbench::optimizer_registry().contains(a)) algorithms.emplace_back(a);
    for (const char* a : {"pagmo-cmaes", "pagmo-sade", "pagmo-de1220", "pagmo-de", "pagmo-sga",
                          "pagmo-pso", "pagmo-bee_colony"})
      algorithms.emplace_back(a);
  }

  std::vector<Task> tasks;
  for (const auto& p : problems)
    for (const auto& a : algorithms)
      for (int s = 1; s <= seeds; ++s) tasks.push_back({&p, a, s});

  std::vector<double> values(tasks.size());
  std::vector<double> seconds(tasks.size());
  std::vector<double> optimum(tasks.size());
  std::atomic<std::size_t> next{0};
  std::mutex log_mutex;
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  auto worker = [&] {
    for (std::size_t i = next++; i < tasks.size(); i = next++) {
      const Task& t = tasks[i];
      const auto problem = make_problem(*t.problem, t.seed);
      const auto start = std::chrono::steady_clock::now();
      const auto seed = static_cast<unsigned>(t.seed);
      values[i] = t.algorithm.rfind("pagmo-", 0) == 0
                      ? run_pagmo(t.algorithm, *problem, t.problem->budget, seed)
                      : run_optbench(t.algorithm, *problem, t.problem->budget, seed);
      seconds[i] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      optimum[i] = problem->known_optimum().value_or(0.0);
      if (t.seed == 1) {
        std::lock_guard lock(log_mutex);
        std::cerr << t.problem->label << " " << t.algorithm << " seed 1: " << values[i] - optimum[i]
                  << " (" << seconds[i] << " s)\n";
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& th : pool) th.join();

  std::ofstream csv(out);
  csv << "suite,function,algorithm,seed,budget,best,f_opt,precision,seconds\n";
  csv.precision(17);
  for (std::size_t i = 0; i < tasks.size(); ++i)
    csv << tasks[i].problem->suite << ',' << tasks[i].problem->label << ',' << tasks[i].algorithm
        << ',' << tasks[i].seed << ',' << tasks[i].problem->budget << ',' << values[i] << ','
        << optimum[i] << ',' << values[i] - optimum[i] << ',' << seconds[i] << '\n';
  std::cerr << "wrote " << out << " (" << tasks.size() << " runs)\n";
  return 0;
}

// ---- report ------------------------------------------------------------

struct Row {
  std::string suite, function, algorithm;
  double precision;
  double seconds;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fmt(double v) {
  char buf[32];
  if (v <= kFloor) return "≤1e-8";
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

int report_command(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "report FILE.csv\n";
    return 2;
  }
  std::ifstream in(argv[2]);
  std::string line;
  std::getline(in, line);
  // values[function][algorithm] = floored precisions
  std::map<std::string, std::map<std::string, std::vector<double>>> values;
  std::map<std::string, std::string> suite_of;
  std::vector<std::string> function_order;
  std::set<std::string> algorithms_seen;
  std::map<std::string, double> time_of;
  std::map<std::string, std::int64_t> budget_of;
  while (std::getline(in, line)) {
    const auto f = split(line);
    if (f.size() < 9) continue;
    if (!suite_of.count(f[1])) function_order.push_back(f[1]);
    suite_of[f[1]] = f[0];
    budget_of[f[0]] = std::stoll(f[4]);
    const double p = std::stod(f[7]);
    values[f[1]][f[2]].push_back(std::isfinite(p) ? std::max(p, kFloor) : 1e300);
    time_of[f[2]] += std::stod(f[8]);
    algorithms_seen.insert(f[2]);
  }
  // The pairs of the comparison: optbench name vs pagmo name.
  const std::vector<std::pair<std::string, std::string>> wanted = {
      {"cmaes", "pagmo-cmaes"}, {"lshade", "pagmo-sade"},   {"lshade", "pagmo-de1220"},
      {"jade", "pagmo-sade"},   {"jade", "pagmo-de1220"},   {"jde", "pagmo-sade"},
      {"jde", "pagmo-de1220"},  {"de", "pagmo-de"},         {"ga", "pagmo-sga"},
      {"pso", "pagmo-pso"},     {"abc", "pagmo-bee_colony"}};
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const auto& p : wanted)
    if (algorithms_seen.count(p.first) && algorithms_seen.count(p.second)) pairs.push_back(p);

  // outcome[pair][function]: +1 win, 0 tie, -1 loss
  std::vector<std::map<std::string, int>> outcome(pairs.size());
  std::vector<std::map<std::string, double>> a12_of(pairs.size());
  for (const auto& fn : function_order) {
    std::vector<double> p;
    std::vector<double> a12;
    for (const auto& [ours, theirs] : pairs) {
      const auto mw = optbench::stats::mann_whitney(values[fn][ours], values[fn][theirs]);
      p.push_back(mw.p);
      a12.push_back(optbench::stats::a12_smaller_is_better(values[fn][ours], values[fn][theirs]));
    }
    const auto adjusted = optbench::stats::holm_adjust(p);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      int o = 0;
      if (adjusted[k] < 0.05) o = a12[k] > 0.5 ? 1 : -1;
      outcome[k][fn] = o;
      a12_of[k][fn] = a12[k];
    }
  }

  std::cout
      << "### Win / tie / loss (optbench vs pagmo2; Mann-Whitney, Holm per function, p < 0.05)\n\n";
  std::cout
      << "| optbench | pagmo2 | classic-30 W/T/L | BBOB W/T/L | losses |\n|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    std::map<std::string, std::array<int, 3>> wtl;
    std::string losses;
    for (const auto& fn : function_order) {
      auto& c = wtl[suite_of[fn]];
      const int o = outcome[k][fn];
      ++c[o == 1 ? 0 : o == 0 ? 1 : 2];
      if (o == -1) losses += (losses.empty() ? "" : ", ") + fn;
    }
    auto cell = [&](const std::string& s) {
      if (!wtl.count(s)) return std::string("—");
      const auto& c = wtl[s];
      return std::to_string(c[0]) + "/" + std::to_string(c[1]) + "/" + std::to_string(c[2]);
    };
    std::cout << "| " << pairs[k].first << " | " << pairs[k].second << " | " << cell("classic")
              << " | " << cell("bbob") << " | " << (losses.empty() ? "none" : losses) << " |\n";
  }

  std::vector<std::string> columns(algorithms_seen.begin(), algorithms_seen.end());
  std::stable_partition(columns.begin(), columns.end(),
                        [](const std::string& a) { return a.rfind("pagmo-", 0) != 0; });
  for (const std::string suite : {"classic", "bbob"}) {
    bool any = false;
    for (const auto& fn : function_order) any = any || suite_of[fn] == suite;
    if (!any) continue;
    std::cout << "\n### Median f - f_opt, " << suite << " (budget " << budget_of[suite]
              << " evaluations; ≤1e-8 = reached COCO's final target)\n\n| function |";
    for (const auto& a : columns) std::cout << ' ' << a << " |";
    std::cout << "\n|---|";
    for (std::size_t i = 0; i < columns.size(); ++i) std::cout << "---|";
    std::cout << '\n';
    for (const auto& fn : function_order) {
      if (suite_of[fn] != suite) continue;
      std::cout << "| " << fn << " |";
      for (const auto& a : columns)
        std::cout << ' ' << (values[fn][a].empty() ? "—" : fmt(median(values[fn][a]))) << " |";
      std::cout << '\n';
    }
  }
  std::cout << "\n### Wall seconds per algorithm, summed over its runs (two runs at a time on a "
               "shared machine; function cost included)\n\n| algorithm | s |\n|---|---|\n";
  for (const auto& a : columns) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", time_of[a]);
    std::cout << "| " << a << " | " << buf << " |\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string command = argc > 1 ? argv[1] : "";
    if (command == "run") return run_command(argc, argv);
    if (command == "report") return report_command(argc, argv);
    std::cerr << "usage: quality_vs_pagmo run --out FILE.csv [options] | report FILE.csv\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
}
