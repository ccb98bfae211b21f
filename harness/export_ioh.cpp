#include "export_ioh.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../core/errors.hpp"
#include "atomic_file.hpp"

namespace optbench {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// IOHexperimenter's names of the 24 BBOB functions (ioh::problem::bbob).
const char* bbob_name(std::int64_t f) {
  static const char* names[] = {"Sphere",
                                "Ellipsoid",
                                "Rastrigin",
                                "BuecheRastrigin",
                                "LinearSlope",
                                "AttractiveSector",
                                "StepEllipsoid",
                                "Rosenbrock",
                                "RosenbrockRotated",
                                "EllipsoidRotated",
                                "Discus",
                                "BentCigar",
                                "SharpRidge",
                                "DifferentPowers",
                                "RastriginRotated",
                                "Weierstrass",
                                "Schaffers10",
                                "Schaffers1000",
                                "GriewankRosenBrock",
                                "Schwefel",
                                "Gallagher101",
                                "Gallagher21",
                                "Katsuura",
                                "LunacekBiRastrigin"};
  return f >= 1 && f <= 24 ? names[f - 1] : nullptr;
}

}  // namespace

std::size_t export_ioh(const LoadedResults& r, const fs::path& out) {
  // Function id and name per problem: BBOB's own, else one id per distinct
  // problem (name and options without instance/dimension) in suite order.
  struct Key {
    std::int64_t id;
    std::string name;
    std::int64_t dimension;
    std::int64_t instance_or_zero;
    std::optional<double> f_opt;
  };
  std::map<std::string, Key> keys;
  std::map<std::string, std::int64_t> other_ids;
  for (const auto& p : r.suite.at("problems")) {
    const ProblemFacts f = problem_facts(p.at("name"), p.at("options").dump());
    Key k{0, "", f.dimension, f.instance.value_or(0), f.f_opt};
    if (p.at("name") == "bbob" && f.function && bbob_name(*f.function)) {
      k.id = *f.function;
      k.name = bbob_name(*f.function);
    } else {
      json o = p.at("options");
      if (o.is_object()) {
        o.erase("instance");
        o.erase("dimension");
      }
      const std::string group = p.at("name").get<std::string>() + (o.empty() ? "" : o.dump());
      auto it = other_ids.find(group);
      if (it == other_ids.end())
        it = other_ids.emplace(group, static_cast<std::int64_t>(other_ids.size()) + 1).first;
      k.id = it->second;
      k.name = file_name_of(p.at("name").get<std::string>() + (o.empty() ? "" : "_" + o.dump()));
    }
    keys[p.at("label")] = k;
  }
  const std::string suite_name = r.suite.at("name");
  std::size_t written = 0;
  // optimiser -> file -> dimension -> (dat text, runs json)
  struct Scenario {
    std::string dat;
    json runs = json::array();
  };
  std::map<std::string, std::map<std::string, std::map<std::int64_t, Scenario>>> files;
  std::map<std::string, std::pair<std::int64_t, std::string>> file_ids;
  for (const auto& rec : r.records) {
    const Key& k = keys.at(rec.problem_label);
    const std::string file = "IOHprofiler_f" + std::to_string(k.id) + "_" + k.name;
    file_ids[file] = {k.id, k.name};
    Scenario& s = files[rec.optimizer_label][file][k.dimension];
    // raw_y as the Analyzer logger writes it: the untransformed objective,
    // which for IOH's BBOB problems is f - f_opt (the optimum's shift is part
    // of IOH's objective transformation), so every problem with a known
    // optimum is written as f - f_opt and the instances of a function pool.
    const auto raw_y = [&](double f) { return precision_of(f, k.f_opt).value_or(f); };
    s.dat += "evaluations raw_y\n";
    bool any = false;
    double last = 0;
    std::int64_t last_written = 0;
    for (std::size_t i = 0; i < rec.trace.evaluations.size(); ++i) {
      if (any && !(rec.trace.best[i] < last)) continue;  // improvements only
      s.dat += std::to_string(rec.trace.evaluations[i]) + " " +
               round_trip_number(raw_y(rec.trace.best[i])) + "\n";
      last = rec.trace.best[i];
      last_written = rec.trace.evaluations[i];
      any = true;
    }
    // The logger writes the run's last evaluation when it was no improvement
    // (handle_last_eval); IOHanalyzer takes the block's last evaluation count
    // as the run's budget (maxRT), so unsuccessful runs are charged in full.
    // The trace keeps the best-so-far, which this line repeats.
    if (any && last_written < rec.result.evaluations)
      s.dat += std::to_string(rec.result.evaluations) + " " + round_trip_number(raw_y(last)) + "\n";
    std::int64_t best_evals = 0;
    for (std::size_t i = 0; i < rec.trace.evaluations.size(); ++i)
      if (rec.trace.best[i] <= rec.result.best_value) {
        best_evals = rec.trace.evaluations[i];
        break;
      }
    s.runs.push_back({{"instance", k.instance_or_zero > 0 ? k.instance_or_zero : rec.run + 1},
                      {"evals", rec.result.evaluations},
                      {"best",
                       {{"evals", best_evals},
                        {"y", raw_y(rec.result.best_value)},
                        {"x", as_std_vector(rec.result.best_x)}}}});
    ++written;
  }
  for (const auto& [opt, by_file] : files) {
    std::string info;
    for (const auto& rec : r.records)
      if (rec.optimizer_label == opt) {
        info = rec.optimizer_name + " " + rec.optimizer_effective.dump();
        break;
      }
    const fs::path folder = out / file_name_of(opt);
    for (const auto& [file, by_dim] : by_file) {
      const auto& [id, name] = file_ids.at(file);
      const std::string data_dir = "data_f" + std::to_string(id) + "_" + name;
      fs::create_directories(folder / data_dir);
      json scenarios = json::array();
      for (const auto& [dim, s] : by_dim) {
        const std::string path = data_dir + "/IOHprofiler_f" + std::to_string(id) + "_DIM" +
                                 std::to_string(dim) + ".dat";
        write_file_atomically(folder / path, s.dat);
        scenarios.push_back({{"dimension", dim}, {"path", path}, {"runs", s.runs}});
      }
      json meta{{"version", "0.3.3"},
                {"suite", suite_name},
                {"function_id", id},
                {"function_name", name},
                {"maximization", false},
                {"algorithm", {{"name", opt}, {"info", info}}},
                {"attributes", {"evaluations", "raw_y"}},
                {"scenarios", scenarios}};
      write_file_atomically(folder / (file + ".json"), meta.dump(1) + "\n");
    }
  }
  return written;
}

}  // namespace optbench
