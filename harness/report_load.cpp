// Reading a results directory back against its suite.json: the expected
// run files, each checked as `optbench run --resume` checks it, and every
// other file under runs/ named with the reason.
#include <algorithm>
#include <set>
#include <tuple>

#include "../core/errors.hpp"
#include "../core/json_input.hpp"
#include "job_list.hpp"
#include "report_common.hpp"
#include "suite.hpp"

namespace optbench {

namespace report_detail {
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
    others.push_back(p.string() +
                     ": not a run file of this suite (name, run index, problem or "
                     "optimiser not in suite.json)");
  }
  std::sort(others.begin(), others.end());
  return others;
}

}  // namespace
}  // namespace report_detail

std::optional<double> best_after(const RunRecord& r, std::int64_t evaluations) {
  std::optional<double> best;
  for (std::size_t i = 0; i < r.trace.evaluations.size(); ++i) {
    if (r.trace.evaluations[i] > evaluations) break;
    best = r.trace.best[i];
  }
  return best;
}

LoadedResults load_results(const std::filesystem::path& dir) {
  using namespace report_detail;
  LoadedResults r;
  const fs::path suite_path = dir / "suite.json";
  if (!fs::exists(suite_path))
    throw ConfigError("'" + dir.string() +
                      "' is not a results directory (no suite.json); run `optbench run SUITE "
                      "--out DIR` first");
  const std::string field = "suite file '" + suite_path.string() + "'";
  r.suite = parse_json_text(field, read_text_file(field, suite_path));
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
    throw ConfigError(
        "'" + dir.string() + "' holds no complete run files of its suite under runs/" +
        (r.failed.empty() ? std::string()
                          : " (" + std::to_string(r.failed.size()) + " failed runs, e.g. " +
                                r.failed.front().id() + ": " + r.failed.front().error + ")"));
  return r;
}

}  // namespace optbench
