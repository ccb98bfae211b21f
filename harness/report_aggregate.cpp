// stats.json's "aggregated": COCO-style views over the problems with a
// known optimum, by dimension (runtime ECDFs over COCO's 51 targets with the
// virtual best, ERT with bootstrapped ranges, precision after fixed budgets).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>

#include "report_common.hpp"
#include "stats.hpp"

namespace optbench::report_detail {

namespace {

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

// A problem of the aggregated views: its label, the function it instantiates
// (the group key over instances) and its optimum.
struct Member {
  std::string label;
  std::string function;
  double f_opt;
};

// The problems with a known optimum (and runs), by dimension, in suite order.
std::map<std::int64_t, std::vector<Member>> members_by_dimension(const Results& r,
                                                                 const Cells& cells,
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
      "per (problem, target) the runs of the optimiser with the smallest ERT (COCO's best-2009 "
      "idea "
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
  for (char ch : function + "\x1f" + opt)
    seed = (seed ^ static_cast<unsigned char>(ch)) * 0x100000001B3ull;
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
json dimension_view(const Results& r, const Cells& cells,
                    const std::vector<std::string>& optimizers, std::int64_t dimension,
                    const std::vector<Member>& members,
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

}  // namespace

// COCO-style views over the problems with a known optimum, by dimension:
// the runtime ECDF over functions and COCO's 51 targets (x = evaluations / D)
// with the virtual best of the compared optimisers, ERT per function with
// bootstrapped 10-90 % ranges, and precision after fixed budgets.
json aggregated_view(const Results& r, const Cells& cells,
                     const std::vector<std::string>& optimizers, const ProblemFactsByLabel& facts) {
  const auto by_dimension = members_by_dimension(r, cells, facts);
  if (by_dimension.empty()) return nullptr;
  const std::vector<double> table_precisions{1e1, 1e0, 1e-1, 1e-3, 1e-5, 1e-7};
  json out;
  out["targets"] = "COCO's 51 precisions 10^2 ... 10^-8 (f - f_opt)";
  out["ert_precisions"] = table_precisions;
  out["bootstrap"] = {
      {"samples", bootstrap_samples},
      {"quantiles", {0.1, 0.9}},
      {"method",
       "runs resampled with replacement, ERT of each resample; SplitMix64 seeded per cell"}};
  json dims = json::array();
  for (const auto& [dimension, members] : by_dimension)
    dims.push_back(dimension_view(r, cells, optimizers, dimension, members, table_precisions));
  out["dimensions"] = dims;
  return out;
}

}  // namespace optbench::report_detail
