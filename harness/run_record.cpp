#include "run_record.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "../core/json_input.hpp"
#include "../core/problem.hpp"
#include "atomic_file.hpp"

namespace optbench {

using nlohmann::json;

std::string RunRecord::id() const {
  return problem_label + "/" + optimizer_label + "/" + std::to_string(run);
}

std::vector<double> as_std_vector(const Vector& x) {
  return std::vector<double>(x.data(), x.data() + x.size());
}

json run_result_to_json(const RunResult& r, std::optional<double> f_opt) {
  const FailureCounts& c = r.failure_counts;
  json out{{"best_value", r.best_value},
           {"best_x", as_std_vector(r.best_x)},
           {"evaluations", r.evaluations},
           {"iterations", r.iterations},
           {"stop_reason", to_string(r.stop_reason)},
           {"failed_evaluations", r.failed_evaluations},
           {"first_failure", r.first_failure},
           {"failure_counts",
            {{"exceptions", c.exceptions},
             {"not_a_number", c.not_a_number},
             {"infinite", c.infinite},
             {"time_limit", c.time_limit}}}};
  if (const auto precision = precision_of(r.best_value, f_opt)) {
    out["f_opt"] = *f_opt;
    out["precision"] = *precision;
  }
  return out;
}

StopReason stop_reason_from_string(const std::string& text) {
  for (StopReason reason :
       {StopReason::budget, StopReason::iterations, StopReason::target, StopReason::observer})
    if (text == to_string(reason)) return reason;
  throw std::runtime_error("stop_reason '" + text +
                           "' is not one of budget, iterations, target, observer");
}

RunResult run_result_from_json(const json& res) {
  RunResult r;
  r.best_value = res.at("best_value").get<double>();
  const auto x = res.at("best_x").get<std::vector<double>>();
  r.best_x = Eigen::Map<const Vector>(x.data(), static_cast<Eigen::Index>(x.size()));
  r.evaluations = res.at("evaluations").get<std::int64_t>();
  r.iterations = res.at("iterations").get<std::int64_t>();
  r.stop_reason = stop_reason_from_string(res.at("stop_reason").get<std::string>());
  r.failed_evaluations = res.at("failed_evaluations").get<std::int64_t>();
  r.first_failure = res.at("first_failure").get<std::string>();
  if (res.contains("failure_counts")) {
    const json& c = res.at("failure_counts");
    r.failure_counts.exceptions = c.at("exceptions").get<std::int64_t>();
    r.failure_counts.not_a_number = c.at("not_a_number").get<std::int64_t>();
    r.failure_counts.infinite = c.at("infinite").get<std::int64_t>();
    r.failure_counts.time_limit = c.at("time_limit").get<std::int64_t>();
    if (r.failure_counts.total() != r.failed_evaluations)
      throw std::runtime_error("failure_counts do not add up to failed_evaluations");
  }
  return r;
}

void store_result(RunRecord& record, const RunResult& result, const ConvergenceTrace& trace,
                  const Problem& problem) {
  record.result = result;
  record.trace = trace;
  record.f_opt = problem.known_optimum();
  record.controller = nullptr;
  try {
    json description = problem.describe(result.best_x);
    if (description.is_object() && description.contains("outcome") &&
        description.at("outcome").is_string())
      record.controller = std::move(description);
  } catch (...) {
    record.controller = nullptr;
  }
}

json run_record_to_json(const RunRecord& r) {
  json budget{{"evaluations", r.budget_evaluations}};
  budget["iterations"] = r.budget_iterations ? json(*r.budget_iterations) : json(nullptr);
  budget["max_evaluation_seconds"] =
      r.max_evaluation_seconds > 0.0 ? json(r.max_evaluation_seconds) : json(nullptr);
  if (r.budget_target) budget["target"] = *r.budget_target;
  json document{
      {"format", run_format},
      {"build", r.build},
      {"suite", r.suite},
      {"problem",
       {{"label", r.problem_label}, {"name", r.problem_name}, {"options", r.problem_options}}},
      {"optimizer",
       {{"label", r.optimizer_label},
        {"name", r.optimizer_name},
        {"parameters", r.optimizer_parameters},
        {"effective_parameters", r.optimizer_effective}}},
      {"budget", budget},
      {"run", r.run},
      {"seed", r.seed},
      {"status", r.failed ? "failed" : "completed"},
  };
  if (!r.host.empty()) document["execution"] = {{"host", r.host}, {"rank", r.rank}};
  if (r.failed) {
    // No result, trace or best value: nothing that could pass for one.
    document["error"] = r.error;
    document["wall_seconds"] = r.wall_seconds;
    return document;
  }
  document["result"] = run_result_to_json(r.result, r.f_opt);
  document["result"]["wall_seconds"] = r.wall_seconds;
  if (!r.controller.is_null()) document["controller"] = r.controller;
  document["convergence"] = {{"evaluations", r.trace.evaluations}, {"best", r.trace.best}};
  document["per_iteration"] = {{"iterations", r.trace.iterations},
                               {"evaluations", r.trace.iteration_evaluations},
                               {"best", r.trace.iteration_best}};
  return document;
}

RunRecord run_record_from_json(const json& d) {
  try {
    if (d.at("format").get<std::string>() != run_format)
      throw std::runtime_error("format is not " + std::string(run_format));
    RunRecord r;
    r.build = d.at("build");
    r.suite = d.at("suite").get<std::string>();
    const json& p = d.at("problem");
    r.problem_label = p.at("label").get<std::string>();
    r.problem_name = p.at("name").get<std::string>();
    r.problem_options = p.at("options");
    const json& o = d.at("optimizer");
    r.optimizer_label = o.at("label").get<std::string>();
    r.optimizer_name = o.at("name").get<std::string>();
    r.optimizer_parameters = o.at("parameters");
    r.optimizer_effective = o.at("effective_parameters");
    const json& budget = d.at("budget");
    r.budget_evaluations = budget.at("evaluations").get<std::int64_t>();
    if (!budget.at("iterations").is_null())
      r.budget_iterations = budget.at("iterations").get<std::int64_t>();
    const json& limit = budget.value("max_evaluation_seconds", json(nullptr));
    if (!limit.is_null()) r.max_evaluation_seconds = limit.get<double>();
    if (budget.contains("target")) r.budget_target = budget.at("target").get<double>();
    r.run = d.at("run").get<int>();
    r.seed = d.at("seed").get<std::uint64_t>();
    if (d.contains("execution")) {
      r.host = d.at("execution").at("host").get<std::string>();
      r.rank = d.at("execution").at("rank").get<int>();
    }
    // Files written before "status" existed are completed runs.
    const std::string status = d.value("status", std::string("completed"));
    if (status == "failed") {
      r.failed = true;
      r.error = d.at("error").get<std::string>();
      r.wall_seconds = d.at("wall_seconds").get<double>();
      return r;
    }
    if (status != "completed")
      throw std::runtime_error("status is '" + status + "', expected 'completed' or 'failed'");
    r.result = run_result_from_json(d.at("result"));
    r.wall_seconds = d.at("result").at("wall_seconds").get<double>();
    if (d.at("result").contains("f_opt")) r.f_opt = d.at("result").at("f_opt").get<double>();
    if (d.contains("controller")) r.controller = d.at("controller");
    const json& c = d.at("convergence");
    r.trace.evaluations = c.at("evaluations").get<std::vector<std::int64_t>>();
    r.trace.best = c.at("best").get<std::vector<double>>();
    const json& it = d.at("per_iteration");
    r.trace.iteration_evaluations = it.at("evaluations").get<std::vector<std::int64_t>>();
    r.trace.iteration_best = it.at("best").get<std::vector<double>>();
    // Files written before the per-iteration trace was thinned hold every
    // iteration, 1, 2, ..., without the numbers.
    if (it.contains("iterations")) {
      r.trace.iterations = it.at("iterations").get<std::vector<std::int64_t>>();
    } else {
      r.trace.iterations.resize(r.trace.iteration_best.size());
      for (std::size_t i = 0; i < r.trace.iterations.size(); ++i)
        r.trace.iterations[i] = static_cast<std::int64_t>(i) + 1;
    }
    if (r.trace.evaluations.size() != r.trace.best.size() ||
        r.trace.iteration_evaluations.size() != r.trace.iteration_best.size() ||
        r.trace.iterations.size() != r.trace.iteration_best.size())
      throw std::runtime_error("convergence arrays differ in length");
    if (r.trace.evaluations.empty() || r.trace.evaluations.back() != r.result.evaluations)
      throw std::runtime_error("convergence trace does not end at the last evaluation");
    return r;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("malformed run record: ") + e.what());
  }
}

std::filesystem::path run_file_path(const std::filesystem::path& out_dir,
                                    const std::string& problem_label,
                                    const std::string& optimizer_label, int run) {
  char name[32];
  std::snprintf(name, sizeof name, "run-%04d.json", run);
  return out_dir / "runs" / problem_label / optimizer_label / name;
}

void write_run_record(const std::filesystem::path& path, const RunRecord& record) {
  std::filesystem::create_directories(path.parent_path());
  write_file_atomically(path, run_record_to_json(record).dump() + "\n");
}

std::optional<RunRecord> read_run_record(const std::filesystem::path& path, std::string* why_not) {
  std::ifstream in(path);
  if (!in) {
    if (why_not) *why_not = "absent";
    return std::nullopt;
  }
  in.close();
  // The limits of every outside JSON (core/json_input.hpp): nesting depth,
  // duplicate keys and 16 MiB, far above a run file's size (the largest of
  // suites/bbob-quick.json is 23 KiB; the per-iteration trace is bounded).
  try {
    const std::string field = "run file";
    return run_record_from_json(parse_json_text(field, read_text_file(field, path)));
  } catch (const std::exception& e) {
    if (why_not) *why_not = e.what();
    return std::nullopt;
  }
}

std::vector<RunRecord> read_all_run_records(const std::filesystem::path& out_dir,
                                            std::vector<std::string>* skipped,
                                            std::vector<RunRecord>* failed) {
  std::vector<std::filesystem::path> files;
  const auto runs = out_dir / "runs";
  if (std::filesystem::is_directory(runs))
    for (const auto& entry : std::filesystem::recursive_directory_iterator(runs))
      if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry);
  std::sort(files.begin(), files.end());
  std::vector<RunRecord> records;
  for (const auto& f : files) {
    std::string why;
    if (auto r = read_run_record(f, &why)) {
      if (!r->failed)
        records.push_back(std::move(*r));
      else if (failed)
        failed->push_back(std::move(*r));
    } else if (skipped)
      skipped->push_back(f.string() + ": " + why);
  }
  return records;
}

}  // namespace optbench
