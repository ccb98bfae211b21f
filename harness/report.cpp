#include "optbench/harness/report.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "optbench/core/errors.hpp"
#include "optbench/harness/atomic_file.hpp"
#include "optbench/harness/controller_report.hpp"
#include "optbench/harness/job_list.hpp"
#include "optbench/harness/stats.hpp"
#include "optbench/harness/suite.hpp"
#include "optbench/harness/version.hpp"
#include "optbench/problems/registry.hpp"

namespace optbench {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// Significance level of the verdicts in the report (Holm-adjusted p).
constexpr double alpha = 0.05;

json read_json_file(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("'" + path.string() + "' cannot be opened");
  std::stringstream buffer;
  buffer << in.rdbuf();
  try {
    return json::parse(buffer.str());
  } catch (const json::parse_error& e) {
    throw ConfigError("'" + path.string() + "' is not valid JSON: " + e.what());
  }
}

std::string number(double v) { return round_trip_number(v); }

std::string short_number(double v) {
  if (std::isinf(v)) return "∞";
  if (std::isnan(v)) return "undefined";
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}
std::string short_number(const json& v) {
  return v.is_null() ? std::string("undefined") : short_number(v.get<double>());
}

std::string p_text(double p) {
  char text[64];
  if (p < 1e-4)
    std::snprintf(text, sizeof text, "%.1e", p);
  else
    std::snprintf(text, sizeof text, "%.4f", p);
  return text;
}

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

using Results = LoadedResults;

// [problem][optimizer] -> indices into records, sorted by run
using Cells = std::map<std::string, std::map<std::string, std::vector<std::size_t>>>;
Cells cells_of(const Results& r) {
  Cells cells;
  for (std::size_t i = 0; i < r.records.size(); ++i)
    cells[r.records[i].problem_label][r.records[i].optimizer_label].push_back(i);
  return cells;
}

std::vector<std::string> labels_of(const json& suite, const char* key) {
  std::vector<std::string> labels;
  for (const auto& e : suite.at(key)) labels.push_back(e.at("label"));
  return labels;
}

std::optional<std::int64_t> first_hit(const RunRecord& r, double target) {
  for (std::size_t i = 0; i < r.trace.evaluations.size(); ++i)
    if (r.trace.best[i] <= target) return r.trace.evaluations[i];
  return std::nullopt;
}

void write_text(const fs::path& path, const std::string& text) {
  write_file_atomically(path, text);
}

// Problems constructed once per (name, options): facts and descriptions.
struct ProblemCache {
  std::map<std::string, std::shared_ptr<Problem>> problems;
  std::shared_ptr<Problem> get(const std::string& name, const std::string& options) {
    const std::string key = name + "\x1f" + options;
    auto it = problems.find(key);
    if (it != problems.end()) return it->second;
    std::shared_ptr<Problem> p;
    try {
      p = problem_registry().make(name, json::parse(options));
    } catch (...) {
      p = nullptr;  // a problem of a plugin not loaded now: no facts
    }
    problems.emplace(key, p);
    return p;
  }
};

// A run's best is a penalty when the problem describes its best point with an
// "outcome" other than "ok" (e.g. the helicopter's "unstable",
// "design_failed"). Problems without an outcome never have penalties.
struct Outcome {
  bool known = false;
  bool penalty = false;
  json description;
};
// The description is the one the run file stores (its "controller" block,
// written by `optbench run` for control problems) when present, else the
// problem's describe() of the run's best point.
Outcome describe_best(const std::shared_ptr<Problem>& problem, const RunRecord& r) {
  Outcome o;
  const bool stored = r.controller.is_object();
  if ((!stored && !problem) || r.result.best_x.size() == 0) return o;
  try {
    o.description = stored ? r.controller : problem->describe(r.result.best_x);
    if (o.description.is_object() && o.description.contains("outcome") &&
        o.description["outcome"].is_string()) {
      o.known = true;
      o.penalty = o.description["outcome"].get<std::string>() != "ok";
    }
  } catch (...) {
    o.description = nullptr;
  }
  return o;
}

// Targets from the suite, else derived from the data: the quartiles and the
// median of the final values pooled over all optimisers, so the runtime
// ECDFs compare how fast each reaches levels that some runs reached. Finals
// that are penalties are left out of the pool, so no target is a penalty
// level (reaching one would say nothing).
std::pair<std::vector<double>, std::string> targets_for(const Results& r, const Cells& cells,
                                                        const json& problem,
                                                        const std::set<std::size_t>& penalties) {
  std::vector<double> targets = problem.at("targets").get<std::vector<double>>();
  if (!targets.empty()) return {targets, "suite"};
  std::vector<double> pooled;
  auto it = cells.find(problem.at("label").get<std::string>());
  if (it != cells.end())
    for (const auto& [label, indices] : it->second)
      for (std::size_t i : indices)
        if (!penalties.count(i)) pooled.push_back(r.records[i].result.best_value);
  if (pooled.empty())
    return {{}, penalties.empty() ? "none" : "none: every final value is a penalty"};
  for (double q : {0.75, 0.5, 0.25}) targets.push_back(stats::quantile(pooled, q));
  std::sort(targets.begin(), targets.end(), std::greater<>());
  targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
  return {targets, "pooled final-value quartiles of the non-penalty runs (no targets in the suite)"};
}

std::string read_first_line_with(const char* path, const std::string& key) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) {
      const auto colon = line.find(':');
      if (colon == std::string::npos) return {};
      std::string v = line.substr(colon + 1);
      v.erase(0, v.find_first_not_of(" \t"));
      return v;
    }
  return {};
}

// Where and when the report was made, like Google Benchmark's context.
json run_context() {
  json c;
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char when[32];
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &utc);
  c["date_utc"] = when;
  char host[256] = {0};
  if (::gethostname(host, sizeof host - 1) == 0) c["host"] = host;
  c["cpu_model"] = read_first_line_with("/proc/cpuinfo", "model name");
  c["hardware_threads"] = std::thread::hardware_concurrency();
  std::ifstream load("/proc/loadavg");
  double l1 = 0, l5 = 0, l15 = 0;
  if (load >> l1 >> l5 >> l15)
    c["load_average"] = {l1, l5, l15};
  else
    c["load_average"] = nullptr;
  return c;
}

// COCO's 51 target precisions 10^2 ... 10^-8 (five per decade).
std::vector<double> coco_precisions() {
  std::vector<double> t;
  for (int i = 0; i <= 50; ++i) t.push_back(std::pow(10.0, 2.0 - i / 5.0));
  return t;
}

// SplitMix64 (Steele, Lea & Flood 2014): the bootstrap's deterministic stream.
struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) {
    const std::uint64_t range = static_cast<std::uint64_t>(n);
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % range;  // unbiased: reject the tail
    std::uint64_t v = next();
    while (v >= limit) v = next();
    return static_cast<std::size_t>(v % range);
  }
};

}  // namespace

std::optional<double> best_after(const RunRecord& r, std::int64_t evaluations) {
  std::optional<double> best;
  for (std::size_t i = 0; i < r.trace.evaluations.size(); ++i) {
    if (r.trace.evaluations[i] > evaluations) break;
    best = r.trace.best[i];
  }
  return best;
}

namespace {

// The expected run files of `suite` (one per job) sorted into r.records,
// r.failed, r.missing and r.ignored; their paths go to `expected_paths`.
void load_expected_runs(const fs::path& dir, const Suite& suite, LoadedResults& r,
                        std::set<fs::path>& expected_paths) {
  const std::vector<Job> jobs = suite_jobs(suite, {});
  r.expected = jobs.size();
  for (const Job& job : jobs) {
    const auto& p = suite.problems[job.problem];
    const auto& o = suite.optimizers[job.optimizer];
    const fs::path path = run_file_path(dir, p.label, o.label, job.run);
    expected_paths.insert(path.lexically_normal());
    const std::string id = p.label + "/" + o.label + "/" + std::to_string(job.run);
    std::string why;
    const RunFileState state = run_file_state(dir, suite, job, &why);
    if (state == RunFileState::missing) {
      r.missing.push_back(id);
      continue;
    }
    if (state == RunFileState::invalid) {
      r.ignored.push_back(path.string() + ": " + why);
      r.invalid.push_back(r.ignored.back());
      r.missing.push_back(id);
      continue;
    }
    auto record = read_run_record(path, &why);
    if (!record) {  // changed between the two reads
      r.ignored.push_back(path.string() + ": " + why);
      r.missing.push_back(id);
      continue;
    }
    if (state == RunFileState::failed)
      r.failed.push_back(std::move(*record));
    else
      r.records.push_back(std::move(*record));
  }
}

// Every other file under DIR/runs (sorted, with the reason): named, never
// read as a result. Temporaries of an atomic write in progress are skipped.
std::vector<std::string> unexpected_run_files(const fs::path& dir,
                                              const std::set<fs::path>& expected_paths) {
  std::vector<std::string> others;
  const fs::path runs = dir / "runs";
  if (!fs::is_directory(runs)) return others;
  for (const auto& entry : fs::recursive_directory_iterator(runs)) {
    if (!entry.is_regular_file()) continue;
    const fs::path p = entry.path().lexically_normal();
    if (expected_paths.count(p)) continue;
    const std::string ext = p.extension().string();
    if (ext == ".partial" || ext == ".tmp") continue;  // an in-progress atomic write
    others.push_back(p.string() + ": not a run file of this suite (name, run index, problem or "
                                  "optimiser not in suite.json)");
  }
  std::sort(others.begin(), others.end());
  return others;
}

}  // namespace

LoadedResults load_results(const fs::path& dir) {
  LoadedResults r;
  const fs::path suite_path = dir / "suite.json";
  if (!fs::exists(suite_path))
    throw ConfigError("'" + dir.string() +
                      "' is not a results directory (no suite.json); run `optbench run SUITE "
                      "--out DIR` first");
  r.suite = read_json_file(suite_path);
  const Suite suite = parse_suite(r.suite, dir, SuiteUse::results);
  std::set<fs::path> expected_paths;
  load_expected_runs(dir, suite, r, expected_paths);
  const std::vector<std::string> others = unexpected_run_files(dir, expected_paths);
  r.ignored.insert(r.ignored.end(), others.begin(), others.end());
  std::sort(r.records.begin(), r.records.end(), [](const RunRecord& a, const RunRecord& b) {
    return std::tie(a.problem_label, a.optimizer_label, a.run) <
           std::tie(b.problem_label, b.optimizer_label, b.run);
  });
  if (r.records.empty())
    throw ConfigError("'" + dir.string() + "' holds no complete run files of its suite under runs/" +
                      (r.failed.empty() ? std::string()
                                        : " (" + std::to_string(r.failed.size()) +
                                              " failed runs, e.g. " + r.failed.front().id() +
                                              ": " + r.failed.front().error + ")"));
  return r;
}

std::size_t export_csv(const fs::path& dir, std::size_t* failed_runs) {
  const Results r = load_results(dir);
  if (failed_runs) *failed_runs = r.failed.size();
  return export_csv(dir, r);
}

namespace {

// hits.csv: first evaluation reaching each target (suite or data-derived).
std::string hits_csv(const Results& r, const Cells& cells) {
  std::ostringstream hits;
  hits << "run_id,problem,optimizer,run,target,evaluations_to_target,evaluations_used\n";
  for (const auto& problem : r.suite.at("problems")) {
    const auto targets = targets_for(r, cells, problem, {}).first;
    const std::string label = problem.at("label");
    for (const auto& rec : r.records) {
      if (rec.problem_label != label) continue;
      for (double t : targets) {
        const auto hit = first_hit(rec, t);
        hits << rec.id() << "," << rec.problem_label << "," << rec.optimizer_label << ","
             << rec.run << "," << number(t) << "," << (hit ? std::to_string(*hit) : "") << ","
             << rec.result.evaluations << "\n";
      }
    }
  }
  return hits.str();
}

}  // namespace

std::size_t export_csv(const fs::path& dir, const LoadedResults& r) {
  const ProblemFactsByLabel facts = problem_facts_of_suite(r.suite);
  write_text(dir / "runs.csv", table_csv(runs_table(r.records, facts)));
  write_text(dir / "convergence.csv", table_csv(convergence_table(r.records, facts)));
  write_text(dir / "iterations.csv", table_csv(iterations_table(r.records)));
  write_text(dir / "hits.csv", hits_csv(r, cells_of(r)));
  return r.records.size();
}

json compute_report_stats(const fs::path& dir) { return compute_report_stats(load_results(dir)); }

namespace {

// A problem of the aggregated views: its label, the function it instantiates
// (the group key over instances) and its optimum.
struct Member {
  std::string label;
  std::string function;
  double f_opt;
};

// The problems with a known optimum (and runs), by dimension, in suite order.
std::map<std::int64_t, std::vector<Member>> members_by_dimension(const Results& r, const Cells& cells,
                                                                 const ProblemFactsByLabel& facts) {
  std::map<std::int64_t, std::vector<Member>> by_dimension;
  for (const auto& p : r.suite.at("problems")) {
    const std::string label = p.at("label");
    const ProblemFacts& f = facts.at(label);
    if (!f.f_opt || !cells.count(label)) continue;
    std::string function;
    if (f.function) {
      function = "f" + std::to_string(*f.function);
    } else {
      json o = p.at("options");
      if (o.is_object()) {
        o.erase("instance");
        o.erase("dimension");
      }
      function = p.at("name").get<std::string>() + (o.empty() ? "" : " " + o.dump());
    }
    by_dimension[f.dimension].push_back({label, function, *f.f_opt});
  }
  return by_dimension;
}

// First hits of f_opt + precision and evaluations used, per run of one
// optimiser on one member.
struct HitTimes {
  std::vector<std::optional<std::int64_t>> hits;
  std::vector<std::int64_t> used;
};
HitTimes hit_times(const Results& r, const Cells& cells, const std::string& opt, const Member& m,
                   double precision) {
  HitTimes h;
  auto it = cells.at(m.label).find(opt);
  if (it != cells.at(m.label).end())
    for (std::size_t i : it->second) {
      h.hits.push_back(first_hit(r.records[i], m.f_opt + precision));
      h.used.push_back(r.records[i].result.evaluations);
    }
  return h;
}

// Adds one to counts[k] for each hit at or before xs[k] evaluations per dimension.
void count_hits(const std::vector<std::optional<std::int64_t>>& hits, const std::vector<double>& xs,
                double D, std::vector<double>& counts) {
  for (const auto& h : hits)
    if (h)
      for (std::size_t k = 0; k < xs.size(); ++k)
        if (static_cast<double>(*h) / D <= xs[k] * (1 + 1e-12)) counts[k] += 1;
}

// x grid of the ECDF: evaluations / D at 10 points per decade up to the
// largest number of evaluations any member's run used.
std::vector<double> ecdf_grid(const Results& r, const Cells& cells,
                              const std::vector<Member>& members, double D) {
  std::int64_t max_used = 1;
  for (const auto& m : members)
    for (const auto& [opt, idx] : cells.at(m.label))
      for (std::size_t i : idx) max_used = std::max(max_used, r.records[i].result.evaluations);
  std::vector<double> xs;
  const int top = static_cast<int>(std::ceil(10.0 * std::log10(static_cast<double>(max_used) / D)));
  for (int k = 0; k <= std::max(top, 0); ++k) xs.push_back(std::pow(10.0, k / 10.0));
  return xs;
}

// Runtime ECDF of one dimension over all members and COCO's targets, per
// optimiser and for the virtual best.
json ecdf_view(const Results& r, const Cells& cells, const std::vector<std::string>& optimizers,
               const std::vector<Member>& members, double D) {
  const std::vector<double> xs = ecdf_grid(r, cells, members, D);
  json ecdf{{"x_evaluations_per_dimension", xs}};
  std::vector<double> vb_counts(xs.size(), 0.0);
  double vb_pairs = 0;
  std::map<std::string, std::vector<double>> counts;
  std::map<std::string, double> pairs;
  for (const auto& m : members)
    for (double t : coco_precisions()) {
      double best_ert = std::numeric_limits<double>::infinity();
      std::vector<std::optional<std::int64_t>> best_hits;
      for (const auto& opt : optimizers) {
        const HitTimes h = hit_times(r, cells, opt, m, t);
        if (h.hits.empty()) continue;
        auto& c = counts[opt];
        c.resize(xs.size(), 0.0);
        pairs[opt] += static_cast<double>(h.hits.size());
        count_hits(h.hits, xs, D, c);
        const double ert = stats::expected_running_time(t, h.hits, h.used).ert;
        if (best_hits.empty() || ert < best_ert) {
          best_ert = ert;
          best_hits = h.hits;
        }
      }
      vb_pairs += static_cast<double>(best_hits.size());
      count_hits(best_hits, xs, D, vb_counts);
    }
  json curves = json::object();
  for (const auto& opt : optimizers) {
    if (!pairs.count(opt) || pairs[opt] == 0) continue;
    std::vector<double> frac;
    for (double c : counts[opt]) frac.push_back(c / pairs[opt]);
    curves[opt] = frac;
  }
  ecdf["optimizers"] = curves;
  std::vector<double> vb;
  for (double c : vb_counts) vb.push_back(vb_pairs > 0 ? c / vb_pairs : 0.0);
  ecdf["virtual_best"] = vb;
  ecdf["virtual_best_definition"] =
      "per (problem, target) the runs of the optimiser with the smallest ERT (COCO's best-2009 idea "
      "over the compared optimisers)";
  ecdf["pairs_per_optimizer"] = pairs;
  return ecdf;
}

constexpr int bootstrap_samples = 1000;

// 10 % and 90 % order statistics (R type 1: well defined when some samples
// are infinite) of the ERT of `bootstrap_samples` resamples of the runs,
// seeded from the cell's identity only: the same ranges every time.
std::pair<double, double> bootstrap_ert_range(const HitTimes& h, double t, std::int64_t dimension,
                                              const std::string& function, const std::string& opt) {
  std::uint64_t seed = 0xC0C0ull ^ static_cast<std::uint64_t>(dimension) * 0x100000001B3ull;
  for (char ch : function + "\x1f" + opt) seed = (seed ^ static_cast<unsigned char>(ch)) * 0x100000001B3ull;
  seed ^= static_cast<std::uint64_t>(std::llround(-std::log10(t) * 16.0 + 1000.0));
  SplitMix rng{seed};
  std::vector<double> samples;
  samples.reserve(bootstrap_samples);
  std::vector<std::optional<std::int64_t>> bh(h.hits.size());
  std::vector<std::int64_t> bu(h.hits.size());
  for (int b = 0; b < bootstrap_samples; ++b) {
    for (std::size_t i = 0; i < h.hits.size(); ++i) {
      const std::size_t j = rng.below(h.hits.size());
      bh[i] = h.hits[j];
      bu[i] = h.used[j];
    }
    samples.push_back(stats::expected_running_time(t, bh, bu).ert);
  }
  std::sort(samples.begin(), samples.end());
  auto order_stat = [&](double q) {
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())));
    return samples[std::min(samples.size() - 1, k == 0 ? 0 : k - 1)];
  };
  return {order_stat(0.1), order_stat(0.9)};
}

// ERT of one optimiser on one function (its members pooled) at each table
// precision with bootstrap ranges; null when the optimiser has no runs there.
json ert_row(const Results& r, const Cells& cells, const std::string& opt,
             const std::vector<const Member*>& ms, const std::string& function,
             std::int64_t dimension, double D, const std::vector<double>& precisions) {
  json row{{"function", function}, {"optimizer", opt}};
  json per_target = json::array();
  std::size_t runs_total = 0;
  for (double t : precisions) {
    HitTimes pooled;
    for (const Member* m : ms) {
      const HitTimes h = hit_times(r, cells, opt, *m, t);
      pooled.hits.insert(pooled.hits.end(), h.hits.begin(), h.hits.end());
      pooled.used.insert(pooled.used.end(), h.used.begin(), h.used.end());
    }
    runs_total = pooled.hits.size();
    if (pooled.hits.empty()) continue;
    const auto e = stats::expected_running_time(t, pooled.hits, pooled.used);
    const auto [q10, q90] = bootstrap_ert_range(pooled, t, dimension, function, opt);
    per_target.push_back({{"precision", t},
                          {"successes", e.successes},
                          {"runs", e.runs},
                          {"ert", finite_or_null(e.ert)},
                          {"ert_over_dimension", finite_or_null(e.ert / D)},
                          {"ert_q10", finite_or_null(q10)},
                          {"ert_q90", finite_or_null(q90)}});
  }
  if (runs_total == 0) return nullptr;
  row["runs"] = runs_total;
  row["targets"] = per_target;
  return row;
}

// Median precision of one optimiser on one function after each fixed budget
// (null where some run used fewer evaluations).
json fixed_budget_row(const Results& r, const Cells& cells, const std::string& opt,
                      const std::vector<const Member*>& ms, const std::string& function,
                      const std::vector<double>& budgets) {
  json fixed{{"function", function}, {"optimizer", opt}};
  json at = json::array();
  for (double budget : budgets) {
    std::vector<double> precision;
    bool beyond = false;
    for (const Member* m : ms) {
      auto it = cells.at(m->label).find(opt);
      if (it == cells.at(m->label).end()) continue;
      for (std::size_t i : it->second) {
        const auto& rec = r.records[i];
        if (static_cast<double>(rec.result.evaluations) < budget) beyond = true;
        const auto b = best_after(rec, static_cast<std::int64_t>(budget));
        if (b) precision.push_back(*b - m->f_opt);
      }
    }
    if (beyond || precision.empty()) {
      at.push_back({{"evaluations", budget}, {"median_precision", nullptr}, {"runs", 0}});
      continue;
    }
    const auto s = stats::summarize(precision);
    at.push_back({{"evaluations", budget},
                  {"median_precision", s.median},
                  {"q1", s.q1},
                  {"q3", s.q3},
                  {"runs", s.n}});
  }
  fixed["at"] = at;
  return fixed;
}

// The aggregated views of one dimension.
json dimension_view(const Results& r, const Cells& cells, const std::vector<std::string>& optimizers,
                    std::int64_t dimension, const std::vector<Member>& members,
                    const std::vector<double>& table_precisions) {
  const double D = static_cast<double>(std::max<std::int64_t>(dimension, 1));
  std::vector<std::string> functions;  // in suite order
  for (const auto& m : members)
    if (std::find(functions.begin(), functions.end(), m.function) == functions.end())
      functions.push_back(m.function);
  json ert_rows = json::array();
  json fixed_rows = json::array();
  const std::vector<double> budgets{10.0 * D, 100.0 * D, 1000.0 * D};
  for (const auto& function : functions) {
    std::vector<const Member*> ms;
    for (const auto& m : members)
      if (m.function == function) ms.push_back(&m);
    for (const auto& opt : optimizers) {
      json row = ert_row(r, cells, opt, ms, function, dimension, D, table_precisions);
      if (row.is_null()) continue;
      ert_rows.push_back(std::move(row));
      fixed_rows.push_back(fixed_budget_row(r, cells, opt, ms, function, budgets));
    }
  }
  return {{"dimension", dimension},
          {"problems", members.size()},
          {"functions", functions.size()},
          {"ecdf", ecdf_view(r, cells, optimizers, members, D)},
          {"ert", ert_rows},
          {"fixed_budget", fixed_rows}};
}

// COCO-style views over the problems with a known optimum, by dimension:
// the runtime ECDF over functions and COCO's 51 targets (x = evaluations / D)
// with the virtual best of the compared optimisers, ERT per function with
// bootstrapped 10-90 % ranges, and precision after fixed budgets.
json aggregated_view(const Results& r, const Cells& cells, const std::vector<std::string>& optimizers,
                     const ProblemFactsByLabel& facts) {
  const auto by_dimension = members_by_dimension(r, cells, facts);
  if (by_dimension.empty()) return nullptr;
  const std::vector<double> table_precisions{1e1, 1e0, 1e-1, 1e-3, 1e-5, 1e-7};
  json out;
  out["targets"] = "COCO's 51 precisions 10^2 ... 10^-8 (f - f_opt)";
  out["ert_precisions"] = table_precisions;
  out["bootstrap"] = {{"samples", bootstrap_samples},
                      {"quantiles", {0.1, 0.9}},
                      {"method", "runs resampled with replacement, ERT of each resample; SplitMix64 seeded per cell"}};
  json dims = json::array();
  for (const auto& [dimension, members] : by_dimension)
    dims.push_back(dimension_view(r, cells, optimizers, dimension, members, table_precisions));
  out["dimensions"] = dims;
  return out;
}

}  // namespace

namespace {

// What was read, where and by which build: the fields before the problems.
json stats_header(const Results& r) {
  json out;
  out["format"] = "optbench-stats/1";
  out["suite"] = r.suite;
  out["generated_by"] = build_info();
  out["context"] = run_context();
  out["runs_build"] = r.records.front().build;
  std::set<std::string> hosts;
  for (const auto& rec : r.records)
    if (!rec.host.empty()) hosts.insert(rec.host);
  out["run_hosts"] = hosts;
  out["run_files"] = r.records.size();
  out["expected_run_files"] = r.expected;
  out["ignored_files"] = r.ignored;
  out["incomplete_files"] = r.invalid;
  out["missing_runs"] = r.missing;
  json failed_runs = json::array();
  for (const auto& f : r.failed) failed_runs.push_back({{"run_id", f.id()}, {"error", f.error}});
  out["failed_runs"] = failed_runs;
  out["alpha"] = alpha;
  return out;
}

// Which runs of one problem ended on a penalty (only problems whose
// description of a best point has an outcome), with each run's description.
struct PenaltyScan {
  bool describes = false;
  std::set<std::size_t> penalties;
  std::map<std::size_t, Outcome> outcomes;
};
PenaltyScan scan_penalties(const Results& r, const Cells::const_iterator& cell, const Cells& cells,
                           const std::shared_ptr<Problem>& instance) {
  PenaltyScan scan;
  if (cell == cells.end()) return scan;
  const auto& any = cell->second.begin()->second;
  scan.describes = !any.empty() && describe_best(instance, r.records[any.front()]).known;
  if (!scan.describes) return scan;
  for (const auto& [opt, indices] : cell->second)
    for (std::size_t i : indices) {
      scan.outcomes[i] = describe_best(instance, r.records[i]);
      if (scan.outcomes[i].penalty) scan.penalties.insert(i);
    }
  return scan;
}

// Success rate and ERT of the runs `indices` for each target; a run whose
// best is a penalty reached no target that means anything.
json target_stats(const Results& r, const std::vector<std::size_t>& indices,
                  const std::vector<double>& targets, const std::set<std::size_t>& penalties,
                  const std::vector<std::int64_t>& used) {
  json tj = json::array();
  for (double t : targets) {
    std::vector<std::optional<std::int64_t>> hits;
    for (std::size_t i : indices)
      hits.push_back(penalties.count(i) ? std::nullopt : first_hit(r.records[i], t));
    const auto e = stats::expected_running_time(t, hits, used);
    tj.push_back({{"target", t},
                  {"successes", e.successes},
                  {"runs", e.runs},
                  {"success_rate", e.success_rate},
                  {"ert", finite_or_null(e.ert)}});
  }
  return tj;
}

// The best run of a cell: run, value, x and (for problems that describe
// their points) the description; for a controller, its step metrics.
json best_design_of(const RunRecord& best, const PenaltyScan& scan, std::size_t best_index) {
  json best_design{{"run", best.run},
                   {"value", best.result.best_value},
                   {"x", as_std_vector(best.result.best_x)}};
  if (!scan.describes) return best_design;
  const json& description = scan.outcomes.at(best_index).description;
  best_design["description"] = description;
  if (const json* block = controller_block(description))
    best_design["controller"] = controller_summary(*block);
  return best_design;
}

// Where a problem's penalties start and its feasible values end (plots cut
// their y axis there).
struct PenaltyRange {
  double feasible_max = -std::numeric_limits<double>::infinity();
  double penalty_min = std::numeric_limits<double>::infinity();
};

// Statistics of one optimiser on one problem (its runs `indices`).
json optimizer_stats(const Results& r, const std::string& opt, const std::vector<std::size_t>& indices,
                     const ProblemFacts& f, const PenaltyScan& scan,
                     const std::vector<double>& targets, PenaltyRange& range,
                     std::vector<double>& values) {
  std::vector<std::int64_t> used;
  double wall = 0;
  std::int64_t failed = 0;
  std::size_t penalty_runs = 0;
  std::size_t best_index = indices.front();
  for (std::size_t i : indices) {
    const RunRecord& rec = r.records[i];
    values.push_back(rec.result.best_value);
    used.push_back(rec.result.evaluations);
    wall += rec.wall_seconds;
    failed += rec.result.failed_evaluations;
    if (scan.penalties.count(i)) {
      ++penalty_runs;
      range.penalty_min = std::min(range.penalty_min, rec.result.best_value);
    } else if (scan.describes) {
      range.feasible_max = std::max(range.feasible_max, rec.result.best_value);
    }
    if (rec.result.best_value < r.records[best_index].result.best_value) best_index = i;
  }
  const auto s = stats::summarize(values);
  json oj{{"label", opt},
          {"optimizer", r.records[indices.front()].optimizer_name},
          {"effective_parameters", r.records[indices.front()].optimizer_effective},
          {"runs", s.n},
          {"median", s.median},
          {"q1", s.q1},
          {"q3", s.q3},
          {"mean", s.mean},
          {"sd", finite_or_null(s.sd)},
          {"min", s.min},
          {"max", s.max},
          {"mean_evaluations",
           static_cast<double>(std::accumulate(used.begin(), used.end(), std::int64_t{0})) /
               static_cast<double>(used.size())},
          {"failed_evaluations", failed},
          {"mean_wall_seconds", wall / static_cast<double>(indices.size())},
          {"penalty_runs", penalty_runs},
          {"all_penalty", scan.describes && penalty_runs == indices.size()},
          {"best_design", best_design_of(r.records[best_index], scan, best_index)}};
  if (f.f_opt) oj["median_precision"] = s.median - *f.f_opt;
  oj["targets"] = target_stats(r, indices, targets, scan.penalties, used);
  return oj;
}

// Mann-Whitney U and A12 of every pair of optimisers on one problem (Holm's
// adjustment comes later, over the whole report).
json pairwise_tests(const std::vector<std::pair<std::string, std::vector<double>>>& finals) {
  json pairs = json::array();
  for (std::size_t a = 0; a < finals.size(); ++a)
    for (std::size_t b = a + 1; b < finals.size(); ++b) {
      const auto mw = stats::mann_whitney(finals[a].second, finals[b].second);
      pairs.push_back({{"a", finals[a].first},
                       {"b", finals[b].first},
                       {"u", mw.u},
                       {"z", mw.z},
                       {"p", mw.p},
                       {"exact", mw.exact},
                       {"a12", mw.a12},
                       {"magnitude", stats::a12_magnitude(mw.a12)}});
    }
  return pairs;
}

// Everything stats.json says about one problem.
json problem_stats(const Results& r, const Cells& cells, const json& problem, const ProblemFacts& f,
                   ProblemCache& cache, const std::vector<std::string>& optimizer_labels) {
  const std::string label = problem.at("label");
  const auto instance = cache.get(problem.at("name"), problem.at("options").dump());
  json pj;
  pj["label"] = label;
  pj["name"] = problem.at("name");
  pj["options"] = problem.at("options");
  pj["dimension"] = f.dimension;
  pj["f_opt"] = f.f_opt ? json(*f.f_opt) : json(nullptr);
  const auto cell = cells.find(label);
  const PenaltyScan scan = scan_penalties(r, cell, cells, instance);
  const auto [targets, source] = targets_for(r, cells, problem, scan.penalties);
  pj["targets"] = targets;
  pj["targets_source"] = source;
  PenaltyRange range;
  json optimizers = json::array();
  std::vector<std::pair<std::string, std::vector<double>>> finals;
  for (const auto& opt : optimizer_labels) {
    if (cell == cells.end() || !cell->second.count(opt)) continue;
    std::vector<double> values;
    optimizers.push_back(
        optimizer_stats(r, opt, cell->second.at(opt), f, scan, targets, range, values));
    finals.emplace_back(opt, std::move(values));
  }
  pj["optimizers"] = optimizers;
  pj["has_outcome"] = scan.describes;
  pj["penalty_min"] = finite_or_null(range.penalty_min);
  pj["feasible_max"] = finite_or_null(range.feasible_max);
  pj["pairwise"] = pairwise_tests(finals);
  return pj;
}

// Holm over all pairs of all problems (one family), and each pair's verdict.
void adjust_pairwise(json& problems) {
  std::vector<double> all_p;
  for (const auto& pj : problems)
    for (const auto& pair : pj["pairwise"]) all_p.push_back(pair["p"].get<double>());
  const auto adjusted = stats::holm_adjust(all_p);
  std::size_t i = 0;
  for (auto& pj : problems)
    for (auto& pair : pj["pairwise"]) {
      pair["p_holm"] = adjusted[i];
      const bool significant = adjusted[i++] < alpha;
      pair["verdict"] = !significant ? "no significant difference"
                        : pair["a12"].get<double>() > 0.5
                            ? pair["a"].get<std::string>() + " better"
                            : pair["b"].get<std::string>() + " better";
    }
}

// Friedman over problems with every optimiser present, on median finals
// (out["friedman"], or null and out["friedman_note"] saying why not).
void add_friedman(json& out, const json& problems, const std::vector<std::string>& optimizer_labels) {
  std::vector<std::vector<double>> table;
  std::vector<std::string> blocks;
  for (const auto& pj : problems) {
    if (pj["optimizers"].size() != optimizer_labels.size()) continue;
    std::vector<double> row;
    for (const auto& oj : pj["optimizers"]) row.push_back(oj["median"].get<double>());
    table.push_back(row);
    blocks.push_back(pj["label"]);
  }
  if (table.size() < 2 || optimizer_labels.size() < 2) {
    out["friedman"] = nullptr;
    out["friedman_note"] = "needs at least 2 problems (with every optimiser) and 2 optimisers";
    return;
  }
  const auto f = stats::friedman(table);
  json fj{{"problems", blocks},
          {"optimizers", optimizer_labels},
          {"statistic_on", "median final value per problem"},
          {"average_ranks", f.average_ranks},
          {"chi_square", f.chi_square},
          {"chi_square_uncorrected", f.chi_square_uncorrected},
          {"tie_correction", f.tie_correction},
          {"chi_square_df", f.treatments - 1},
          {"chi_square_p", f.chi_square_p},
          {"iman_davenport_f", finite_or_null(f.iman_davenport_f)},
          {"df1", f.df1},
          {"df2", f.df2},
          {"iman_davenport_p", f.iman_davenport_p},
          {"best", optimizer_labels[f.best]}};
  if (!f.warning.empty()) fj["warning"] = f.warning;
  json posthoc = json::array();
  for (std::size_t j = 0; j < f.treatments; ++j) {
    if (j == f.best) continue;
    posthoc.push_back({{"optimizer", optimizer_labels[j]},
                       {"z", f.z[j]},
                       {"p", f.p[j]},
                       {"p_holm", f.p_holm[j]},
                       {"significant", f.p_holm[j] < alpha}});
  }
  fj["posthoc_vs_best"] = posthoc;
  out["friedman"] = fj;
}

}  // namespace

json compute_report_stats(const LoadedResults& r) {
  const Cells cells = cells_of(r);
  const std::vector<std::string> optimizer_labels = labels_of(r.suite, "optimizers");
  json out = stats_header(r);
  ProblemCache cache;
  const ProblemFactsByLabel facts = problem_facts_of_suite(r.suite);
  json problems = json::array();
  for (const auto& problem : r.suite.at("problems"))
    problems.push_back(problem_stats(r, cells, problem, facts.at(problem.at("label")), cache,
                                     optimizer_labels));
  adjust_pairwise(problems);
  out["problems"] = problems;
  out["pairwise_holm_family"] = "all pairs on all problems";
  out["aggregated"] = aggregated_view(r, cells, optimizer_labels, facts);
  add_friedman(out, problems, optimizer_labels);
  return out;
}

namespace {

// Runs `argv` without a shell; returns the exit status (127: cannot start).
int run_program(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// Above this many problems the report shows aggregated views and leaves the
// per-problem tables to stats.json.
constexpr std::size_t many_problems = 30;

bool has_figure(const ReportOutcome& outcome, const std::string& name) {
  return std::find(outcome.figure_files.begin(), outcome.figure_files.end(), name) !=
         outcome.figure_files.end();
}

// The ECDF of one dimension at 1, 10, ... 10^4 evaluations per dimension.
void ecdf_markdown(std::ostringstream& md, const json& d, const ReportOutcome& outcome) {
  const std::string dim = std::to_string(d["dimension"].get<long>());
  const json& e = d["ecdf"];
  md << "Runtime ECDF over all functions and COCO's 51 targets 10^2 … 10^-8, x = evaluations / D"
        " (fraction of (run, target) pairs reached); virtual best: "
     << e["virtual_best_definition"].get<std::string>() << ".\n\n";
  if (outcome.figures && has_figure(outcome, "ecdf_aggregated_d" + dim))
    md << "![ECDF D=" << dim << "](figures/ecdf_aggregated_d" << dim << ".png)\n\n";
  const auto& xs = e["x_evaluations_per_dimension"];
  std::vector<std::size_t> at;
  for (double want : {1.0, 10.0, 100.0, 1000.0, 10000.0})
    for (std::size_t k = 0; k < xs.size(); ++k)
      if (std::fabs(xs[k].get<double>() / want - 1.0) < 1e-9) at.push_back(k);
  md << "| optimiser |";
  for (std::size_t k : at) md << " ECDF at " << short_number(xs[k]) << "·D |";
  md << "\n|---|";
  for (std::size_t i = 0; i < at.size(); ++i) md << "---|";
  md << "\n";
  auto row = [&](const std::string& name, const json& v) {
    md << "| " << name << " |";
    for (std::size_t k : at) md << " " << short_number(v[k]) << " |";
    md << "\n";
  };
  for (const auto& [name, v] : e["optimizers"].items()) row(name, v);
  row("virtual best", e["virtual_best"]);
}

// ERT / D per function of one dimension, with bootstrap ranges.
void ert_markdown(std::ostringstream& md, const json& a, const json& d) {
  md << "\nERT / D per function (10–90 % bootstrap range in brackets; ∞: no run reached the "
        "precision; successes/runs).\n\n| function | optimiser |";
  for (const auto& t : a["ert_precisions"]) md << " Δf ≤ " << short_number(t) << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < a["ert_precisions"].size(); ++i) md << "---|";
  md << "\n";
  const double D = d["dimension"].get<double>();
  auto per_d = [&](const json& v) {
    return v.is_null() ? std::string("∞") : short_number(v.get<double>() / D);
  };
  for (const auto& r : d["ert"]) {
    md << "| " << r["function"].get<std::string>() << " | " << r["optimizer"].get<std::string>()
       << " |";
    for (const auto& t : r["targets"])
      md << " " << per_d(t["ert"]) << " [" << per_d(t["ert_q10"]) << ", " << per_d(t["ert_q90"])
         << "] " << t["successes"] << "/" << t["runs"] << " |";
    md << "\n";
  }
}

// Median precision after the fixed budgets, one dimension.
void fixed_budget_markdown(std::ostringstream& md, const json& d) {
  md << "\nFixed budget: median precision f − f_opt reached after 10·D, 100·D, 1000·D "
        "evaluations (— where the budget is smaller).\n\n| function | optimiser | 10·D | 100·D | "
        "1000·D |\n|---|---|---|---|---|\n";
  for (const auto& r : d["fixed_budget"]) {
    md << "| " << r["function"].get<std::string>() << " | " << r["optimizer"].get<std::string>()
       << " |";
    for (const auto& b : r["at"])
      md << " " << (b["median_precision"].is_null() ? std::string("—")
                                                    : short_number(b["median_precision"]))
         << " |";
    md << "\n";
  }
  md << "\n";
}

std::string aggregated_markdown(const json& a, const ReportOutcome& outcome) {
  std::ostringstream md;
  md << "## Aggregated over functions (COCO style)\n\n"
        "Problems with a known optimum, by dimension; precision = f − f_opt. Instances (and runs) "
        "of a function are pooled as COCO pools them.\n\n";
  for (const auto& d : a["dimensions"]) {
    md << "### D = " << std::to_string(d["dimension"].get<long>()) << " (" << d["functions"]
       << " functions, " << d["problems"] << " problems)\n\n";
    ecdf_markdown(md, d, outcome);
    ert_markdown(md, a, d);
    fixed_budget_markdown(md, d);
  }
  return md.str();
}

// Title, what was read (and what not), budget, builds and where the report was made.
void header_markdown(std::ostringstream& md, const json& s) {
  const json& suite = s["suite"];
  md << "# Benchmark report: " << suite["name"].get<std::string>() << "\n\n";
  if (!suite["description"].get<std::string>().empty())
    md << suite["description"].get<std::string>() << "\n\n";
  const json& build = s["runs_build"];
  md << "- Runs: " << s["run_files"] << " complete run files of " << s["expected_run_files"]
     << " expected (" << suite["runs"] << " per problem × optimiser), master seed "
     << suite["master_seed"] << ".\n";
  if (suite["budget"].contains("evaluations_per_dimension"))
    md << "- Budget: " << suite["budget"]["evaluations_per_dimension"]
       << " × dimension evaluations per run";
  else
    md << "- Budget: " << suite["budget"]["evaluations"] << " evaluations per run";
  if (suite["budget"].contains("iterations"))
    md << ", at most " << suite["budget"]["iterations"] << " iterations";
  md << ".\n";
  md << "- Built by optbench " << build["version"].get<std::string>() << " (commit "
     << build["git_commit"].get<std::string>() << ", " << build["compiler"].get<std::string>()
     << ", " << build["build_type"].get<std::string>() << ").\n";
  if (!s["ignored_files"].empty()) {
    md << "- **" << s["ignored_files"].size()
       << " files under runs/ were ignored** (not run files of this suite, or not matching it):\n";
    std::size_t shown = 0;
    for (const auto& f : s["ignored_files"]) {
      if (++shown > 20) {
        md << "  - ... (all in stats.json `ignored_files`)\n";
        break;
      }
      md << "  - `" << f.get<std::string>() << "`\n";
    }
  }
  if (!s["missing_runs"].empty())
    md << "- **" << s["missing_runs"].size() << " expected runs have no usable file** (e.g. `"
       << s["missing_runs"][0].get<std::string>() << "`; all in stats.json `missing_runs`).\n";
  const json& c = s["context"];
  md << "- Report made " << c["date_utc"].get<std::string>() << " on "
     << c.value("host", std::string("?")) << " (" << c["cpu_model"].get<std::string>() << ", "
     << c["hardware_threads"] << " hardware threads, load average "
     << (c["load_average"].is_null() ? std::string("unknown") : c["load_average"].dump()) << ")";
  if (!s["run_hosts"].empty()) md << "; runs executed on " << s["run_hosts"].dump();
  md << ".\n";
  if (!s["failed_runs"].empty())
    md << "- **" << s["failed_runs"].size()
       << " failed runs were skipped** (no result; errors in stats.json `failed_runs`; "
          "`optbench run ... --resume` re-runs them).\n";
  md << "- Every number here is also in `stats.json`; raw data in `runs.csv`, "
        "`convergence.csv`, `iterations.csv`, `hits.csv`.\n\n";
}

// The optimisers with their effective parameters, and those that found no valid design.
void optimizers_markdown(std::ostringstream& md, const json& s) {
  md << "## Optimisers\n\n| label | optimiser | effective parameters |\n|---|---|---|\n";
  std::map<std::string, json> effective;
  for (const auto& p : s["problems"])
    for (const auto& o : p["optimizers"]) effective.emplace(o["label"], o);
  for (const auto& o : s["suite"]["optimizers"]) {
    const std::string label = o["label"];
    md << "| " << label << " | " << o["name"].get<std::string>() << " | `"
       << (effective.count(label) ? effective[label]["effective_parameters"].dump()
                                  : o["parameters"].dump())
       << "` |\n";
  }
  // Penalty-only optimisers, named before anything else about them.
  for (const auto& p : s["problems"])
    for (const auto& o : p["optimizers"])
      if (o["all_penalty"].get<bool>())
        md << "- **" << o["label"].get<std::string>() << " found no valid design on "
           << p["label"].get<std::string>() << "**: the best value of every one of its "
           << o["runs"] << " runs is a penalty (outcome "
           << o["best_design"]["description"].value("outcome", std::string("?"))
           << "); its values rank penalties only.\n";
}

// The best run's final point per problem and optimiser.
void best_design_markdown(std::ostringstream& md, const json& s) {
  md << "\n## Best design per optimiser\n\n";
  if (s["problems"].size() > many_problems) {
    md << "One per problem and optimiser in stats.json (`problems[].optimizers[].best_design`: "
          "run, value, x).\n\n";
    return;
  }
  md << "The best run's final point (and the problem's description of it, e.g. weights and "
        "gains of a controller).\n\n| problem | optimiser | run | value | x | outcome |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& p : s["problems"])
    for (const auto& o : p["optimizers"]) {
      const json& b = o["best_design"];
      std::string x = "[";
      for (std::size_t i = 0; i < b["x"].size(); ++i) x += (i ? ", " : "") + short_number(b["x"][i]);
      x += "]";
      std::string verdict;
      if (b.contains("description") && b["description"].is_object())
        verdict = b["description"].value("outcome", std::string());
      md << "| " << p["label"].get<std::string>() << " | " << o["label"].get<std::string>()
         << " | " << b["run"] << " | " << short_number(b["value"]) << " | " << x << " | "
         << verdict << " |\n";
    }
  md << "\n";
}

// One problem: summaries, targets (success rate, ERT) and pairwise tests.
void problem_markdown(std::ostringstream& md, const json& p) {
  md << "### " << p["label"].get<std::string>() << " (`" << p["name"].get<std::string>() << " "
     << p["options"].dump() << "`)\n\n";
  md << "| optimiser | runs | median | Q1 | Q3 | mean | sd | min | failed evals | mean wall s |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& o : p["optimizers"])
    md << "| " << o["label"].get<std::string>() << " | " << o["runs"] << " | "
       << short_number(o["median"]) << " | " << short_number(o["q1"]) << " | "
       << short_number(o["q3"]) << " | " << short_number(o["mean"]) << " | "
       << short_number(o["sd"]) << " | " << short_number(o["min"]) << " | "
       << o["failed_evaluations"] << " | " << short_number(o["mean_wall_seconds"]) << " |\n";
  if (!p["targets"].empty()) {
    md << "\nTargets (" << p["targets_source"].get<std::string>()
       << "): success rate and ERT (COCO: evaluations of all runs / successes).\n\n"
          "| optimiser |";
    for (const auto& t : p["targets"]) md << " f ≤ " << short_number(t) << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < p["targets"].size(); ++i) md << "---|";
    md << "\n";
    for (const auto& o : p["optimizers"]) {
      md << "| " << o["label"].get<std::string>() << " |";
      for (const auto& t : o["targets"])
        md << " " << t["successes"] << "/" << t["runs"] << ", ERT "
           << (t["ert"].is_null() ? "∞" : short_number(t["ert"])) << " |";
      md << "\n";
    }
  }
  if (!p["pairwise"].empty()) {
    md << "\nMann–Whitney U (two-sided), Holm over all " << "pairs of the report; "
          "A12 = P(a < b) + ½P(a = b), the chance that *a* gives the better value.\n\n"
          "| a | b | U | p | test | p (Holm) | A12 | effect | verdict (α = 0.05) |\n"
          "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& q : p["pairwise"])
      md << "| " << q["a"].get<std::string>() << " | " << q["b"].get<std::string>() << " | "
         << short_number(q["u"]) << " | " << p_text(q["p"]) << " | "
         << (q["exact"].get<bool>() ? "exact" : "normal") << " | " << p_text(q["p_holm"])
         << " | " << short_number(q["a12"]) << " | " << q["magnitude"].get<std::string>()
         << " | " << q["verdict"].get<std::string>() << " |\n";
  }
  md << "\n";
}

void final_values_markdown(std::ostringstream& md, const json& s) {
  md << "\n## Final best value per problem\n\n"
        "Smaller is better. Quartiles by linear interpolation (R type 7); sd of one run is "
        "undefined.\n\n";
  if (s["problems"].size() > many_problems) {
    md << s["problems"].size() << " problems: the per-problem tables (summaries, ERT, Mann–Whitney) "
          "are in stats.json `problems`; the aggregated views above summarise them.\n\n";
    return;
  }
  for (const auto& p : s["problems"]) problem_markdown(md, p);
}

void friedman_markdown(std::ostringstream& md, const json& s) {
  md << "## Across problems: Friedman test\n\n";
  if (s["friedman"].is_null()) {
    md << "Not computed: " << s["friedman_note"].get<std::string>() << ".\n\n";
    return;
  }
  const json& f = s["friedman"];
  md << "On the median final value of each optimiser on each of " << f["problems"].size()
     << " problems (Demšar 2006, sec. 3.2.2; Derrac et al. 2011). Rank 1 = best.\n\n";
  md << "| optimiser | average rank |\n|---|---|\n";
  for (std::size_t j = 0; j < f["optimizers"].size(); ++j)
    md << "| " << f["optimizers"][j].get<std::string>() << " | "
       << short_number(f["average_ranks"][j]) << " |\n";
  md << "\nFriedman χ² = " << short_number(f["chi_square"]) << " (tie-corrected, as scipy and R; "
     << short_number(f["chi_square_uncorrected"]) << " without; df " << f["chi_square_df"]
     << "), p = " << p_text(f["chi_square_p"]) << "; Iman–Davenport F = "
     << (f["iman_davenport_f"].is_null() ? "∞" : short_number(f["iman_davenport_f"])) << " (df "
     << f["df1"].get<long>() << ", " << f["df2"].get<long>()
     << "), p = " << p_text(f["iman_davenport_p"]) << ".\n\n";
  if (f.contains("warning")) md << "**Warning:** " << f["warning"].get<std::string>() << ".\n\n";
  md << "Post-hoc against the best-ranked (" << f["best"].get<std::string>()
     << "): z = (R_i − R_best)/√(k(k+1)/6N), Holm-adjusted.\n\n"
        "| optimiser | z | p | p (Holm) | worse than best at α = 0.05 |\n|---|---|---|---|---|\n";
  for (const auto& q : f["posthoc_vs_best"])
    md << "| " << q["optimizer"].get<std::string>() << " | " << short_number(q["z"]) << " | "
       << p_text(q["p"]) << " | " << p_text(q["p_holm"]) << " | "
       << (q["significant"].get<bool>() ? "yes" : "no") << " |\n";
  md << "\n";
}

void figures_markdown(std::ostringstream& md, const ReportOutcome& outcome) {
  md << "## Figures\n\n";
  if (!outcome.figures) {
    md << "Figures were not produced: " << outcome.figure_error << "\n\n";
    return;
  }
  if (has_figure(outcome, "convergence"))
    md << "Convergence: median best-so-far across runs with the interquartile band"
          " (penalty values cut off where a problem has them).\n\n"
          "![convergence](figures/convergence.png)\n\n";
  if (has_figure(outcome, "final_values"))
    md << "Final best values.\n\n![final values](figures/final_values.png)\n\n";
  if (has_figure(outcome, "ecdf"))
    md << "Runtime ECDF: fraction of (run, target) pairs reached by each evaluation count.\n\n"
          "![runtime ECDF](figures/ecdf.png)\n\n";
  if (outcome.figure_files.empty())
    md << "No figures for this suite.\n\n";
  else if (!has_figure(outcome, "convergence"))
    md << "Per-problem figures are drawn for at most " << many_problems
       << " problems; the aggregated ECDFs are above.\n\n";
}

std::string markdown(const json& s, const ReportOutcome& outcome) {
  std::ostringstream md;
  header_markdown(md, s);
  optimizers_markdown(md, s);
  best_design_markdown(md, s);
  md << best_controller_markdown(s, outcome.figures ? outcome.figure_files
                                                    : std::vector<std::string>{});
  if (!s["aggregated"].is_null()) md << aggregated_markdown(s["aggregated"], outcome);
  final_values_markdown(md, s);
  friedman_markdown(md, s);
  figures_markdown(md, outcome);
  return md.str();
}

}  // namespace

namespace {

// Figures of an earlier report never outlive it: the script draws them
// afresh, and the report links only those present after it succeeded.
void remove_old_figures(const fs::path& figures) {
  if (!fs::is_directory(figures)) return;
  for (const auto& entry : fs::directory_iterator(figures)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".png" || ext == ".svg")) fs::remove(entry.path());
  }
}

// DIR/step_responses.csv: the simulated step responses of every best design
// that is a controller (removed when there is none, so none is stale).
void write_step_responses(const fs::path& dir, const json& s) {
  std::string csv = "problem,optimizer,experiment,output,time,value\n";
  bool any = false;
  for (const auto& p : s["problems"])
    for (const auto& o : p["optimizers"]) {
      const json& best = o["best_design"];
      if (!best.contains("description") || !best.contains("controller")) continue;
      const json* block = controller_block(best["description"]);
      if (!block) continue;
      append_step_csv(csv, p["label"], o["label"],
                      step_responses(*block, best["controller"]["response_samples"].get<int>()));
      any = true;
    }
  const fs::path path = dir / "step_responses.csv";
  if (any)
    write_text(path, csv);
  else if (fs::exists(path))
    fs::remove(path);
}

// What to tell the user when the plot script exits with `status`.
std::string figure_error_text(int status, const std::string& python) {
  if (status == 3)
    return "matplotlib/numpy are missing for " + python +
           "; install them (Debian: apt-get install python3-matplotlib python3-numpy) and run "
           "`optbench report` again";
  if (status == 127)
    return "cannot run '" + python +
           "'; install Python 3 with matplotlib (Debian: apt-get install python3-matplotlib) or "
           "pass --python";
  return "the plot script failed (exit status " + std::to_string(status) +
         "); see its message above";
}

// Runs the plot script on DIR; records which figures it drew, or why none.
void draw_figures(const fs::path& dir, const ReportOptions& options, ReportOutcome& outcome) {
  if (!options.plots) {
    outcome.figure_error = "disabled with --no-plots";
    return;
  }
  std::string python = options.python;
  if (python.empty()) python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string& script = options.plot_script;
  if (script.empty()) {
    outcome.figure_error = "no plot script given (pass --plot-script)";
    return;
  }
  if (!fs::exists(script)) {
    outcome.figure_error = "plot script '" + script + "' not found (pass --plot-script)";
    return;
  }
  const int status = run_program({python, script, dir.string()});
  if (status != 0) {
    outcome.figure_error = figure_error_text(status, python);
    return;
  }
  outcome.figures = true;
  const fs::path figures = dir / "figures";
  if (fs::is_directory(figures))
    for (const auto& entry : fs::directory_iterator(figures))
      if (entry.path().extension() == ".png")
        outcome.figure_files.push_back(entry.path().stem().string());
  std::sort(outcome.figure_files.begin(), outcome.figure_files.end());
}

}  // namespace

ReportOutcome write_report(const fs::path& dir, const ReportOptions& options) {
  const LoadedResults results = load_results(dir);
  export_csv(dir, results);
  const json s = compute_report_stats(results);
  write_text(dir / "stats.json", s.dump(2) + "\n");
  write_step_responses(dir, s);
  ReportOutcome outcome;
  outcome.markdown = dir / "report.md";
  outcome.ignored = results.ignored;
  outcome.missing = results.missing;
  outcome.failed_runs = results.failed.size();
  remove_old_figures(dir / "figures");
  draw_figures(dir, options, outcome);
  write_text(outcome.markdown, markdown(s, outcome));
  return outcome;
}

}  // namespace optbench
