#include "report_common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "atomic_file.hpp"
#include "stats.hpp"

namespace optbench::report_detail {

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
  return {targets,
          "pooled final-value quartiles of the non-penalty runs (no targets in the suite)"};
}

}  // namespace optbench::report_detail
