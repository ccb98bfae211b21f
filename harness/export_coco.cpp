#include "export_coco.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "atomic_file.hpp"
#include "version.hpp"

namespace optbench {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string printf_text(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

// One data line as logger_bbob_write_data prints it (no x, no constraints).
std::string line(std::int64_t evals, double best, double f_opt) {
  return std::to_string(evals) + " 0 " + printf_text("%+10.9e", best - f_opt) + " " +
         printf_text("%+10.9e", best) + " " + printf_text("%+10.9e", best) + "\n";
}

std::string header(double f_opt) {
  return "% f evaluations | g evaluations | best noise-free fitness - Fopt (" +
         printf_text("%13.12e", f_opt) +
         ") + sum g_i+ | measured fitness | best measured fitness or single-digit g-values | x1 | "
         "x2...\n";
}

}  // namespace

std::size_t export_coco(const LoadedResults& r, const fs::path& out) {
  struct Facts {
    ProblemFacts f;
    std::int64_t id = 0;
  };
  std::map<std::string, Facts> facts;
  std::map<std::string, std::int64_t> other_ids;
  for (const auto& p : r.suite.at("problems")) {
    Facts x{problem_facts(p.at("name"), p.at("options").dump()), 0};
    if (p.at("name") == "bbob" && x.f.function) {
      x.id = *x.f.function;
    } else {
      json o = p.at("options");
      if (o.is_object()) {
        o.erase("instance");
        o.erase("dimension");
      }
      const std::string group = p.at("name").get<std::string>() + o.dump();
      auto it = other_ids.find(group);
      if (it == other_ids.end())  // ids past BBOB's 24 for other problems
        it = other_ids.emplace(group, 100 + static_cast<std::int64_t>(other_ids.size()) + 1).first;
      x.id = it->second;
    }
    facts[p.at("label")] = x;
  }
  struct Data {
    std::string dat, tdat, index;  // index: ", instance:evals|precision" entries
  };
  // optimiser -> function id -> dimension
  std::map<std::string, std::map<std::int64_t, std::map<std::int64_t, Data>>> data;
  std::size_t written = 0;
  for (const auto& rec : r.records) {
    const Facts& x = facts.at(rec.problem_label);
    if (!x.f.f_opt || rec.trace.evaluations.empty()) continue;
    const double f_opt = *x.f.f_opt;
    Data& d = data[rec.optimizer_label][x.id][x.f.dimension];
    d.dat += header(f_opt);
    d.tdat += header(f_opt);
    // Target-triggered: evaluation 1 (or the first traced), then each time the
    // precision reaches the next 10^(k/5) below the last written one.
    double level = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < rec.trace.evaluations.size(); ++i) {
      const double precision = rec.trace.best[i] - f_opt;
      if (i == 0 || precision <= level) {
        d.dat += line(rec.trace.evaluations[i], rec.trace.best[i], f_opt);
        // the next trigger: the largest 10^(k/5) strictly below the precision
        level = precision > 0 ? std::pow(10.0, (std::ceil(5.0 * std::log10(precision)) - 1.0) / 5.0)
                              : -1.0;
      }
    }
    // Evaluation-triggered: floor(10^(k/20)), distinct, then the last evaluation.
    std::int64_t last_written = 0;
    for (int k = 0;; ++k) {
      const auto n = static_cast<std::int64_t>(std::floor(std::pow(10.0, k / 20.0)));
      if (n > rec.result.evaluations) break;
      if (n == last_written) continue;
      if (const auto b = best_after(rec, n)) {
        d.tdat += line(n, *b, f_opt);
        last_written = n;
      }
    }
    if (last_written != rec.result.evaluations)
      d.tdat += line(rec.result.evaluations, rec.result.best_value, f_opt);
    const std::int64_t instance = x.f.instance.value_or(rec.run + 1);
    d.index += ", " + std::to_string(instance) + ":" + std::to_string(rec.result.evaluations) +
               "|" + printf_text("%.1e", rec.result.best_value - f_opt);
    ++written;
  }
  const std::string version = build_info().value("version", std::string("unknown"));
  for (const auto& [opt, by_function] : data) {
    const fs::path folder = out / file_name_of(opt);
    for (const auto& [id, by_dim] : by_function) {
      const std::string fid = std::to_string(id);
      fs::create_directories(folder / ("data_f" + fid));
      std::string info;
      for (const auto& [dim, d] : by_dim) {
        const std::string base = "data_f" + fid + "/bbobexp_f" + fid + "_DIM" + std::to_string(dim);
        write_file_atomically(folder / (base + ".dat"), d.dat);
        write_file_atomically(folder / (base + ".tdat"), d.tdat);
        if (!info.empty()) info += "\n";
        info += "suite = 'bbob', funcId = " + fid + ", DIM = " + std::to_string(dim) +
                ", Precision = 1.000e-08, algId = '" + opt + "', coco_version = 'optbench " +
                version + "', logger = 'bbob', data_format = 'bbob-new2'\n%\n" + base + ".dat" +
                d.index;
      }
      write_file_atomically(folder / ("bbobexp_f" + fid + ".info"), info + "\n");
    }
  }
  return written;
}

}  // namespace optbench
