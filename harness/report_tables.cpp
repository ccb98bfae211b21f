// The CSV export: runs.csv, convergence.csv and iterations.csv from the
// results tables (results_table.hpp), hits.csv from the report's targets.
#include <sstream>

#include "report_common.hpp"

namespace optbench {

namespace report_detail {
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
        hits << rec.id() << "," << rec.problem_label << "," << rec.optimizer_label << "," << rec.run
             << "," << number(t) << "," << (hit ? std::to_string(*hit) : "") << ","
             << rec.result.evaluations << "\n";
      }
    }
  }
  return hits.str();
}

}  // namespace
}  // namespace report_detail

std::size_t export_csv(const std::filesystem::path& dir, std::size_t* failed_runs) {
  const LoadedResults r = load_results(dir);
  if (failed_runs) *failed_runs = r.failed.size();
  return export_csv(dir, r);
}

std::size_t export_csv(const std::filesystem::path& dir, const LoadedResults& r) {
  using namespace report_detail;
  const ProblemFactsByLabel facts = problem_facts_of_suite(r.suite);
  write_text(dir / "runs.csv", table_csv(runs_table(r.records, facts)));
  write_text(dir / "convergence.csv", table_csv(convergence_table(r.records, facts)));
  write_text(dir / "iterations.csv", table_csv(iterations_table(r.records)));
  write_text(dir / "hits.csv", hits_csv(r, cells_of(r)));
  return r.records.size();
}

}  // namespace optbench
