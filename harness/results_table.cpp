#include "results_table.hpp"

#include <sstream>

#include "../problems/registry.hpp"

namespace optbench {

namespace {

using nlohmann::json;

TableCell optional_cell(const std::optional<std::int64_t>& v) {
  return v ? TableCell(*v) : TableCell();
}
TableCell optional_cell(const std::optional<double>& v) { return v ? TableCell(*v) : TableCell(); }

const ProblemFacts& facts_for(const ProblemFactsByLabel& facts, const std::string& label) {
  static const ProblemFacts none;
  const auto it = facts.find(label);
  return it == facts.end() ? none : it->second;
}

// The first four columns of the trace tables: which run a row belongs to.
std::vector<TableCell> run_key(const RunRecord& rec) {
  return {rec.id(), rec.problem_label, rec.optimizer_label, std::int64_t{rec.run}};
}

}  // namespace

ProblemFacts problem_facts(const std::string& name, const std::string& options_json) {
  ProblemFacts f;
  const json options = json::parse(options_json);
  if (options.is_object()) {
    if (options.contains("function") && options["function"].is_number_integer())
      f.function = options["function"].get<std::int64_t>();
    if (options.contains("instance") && options["instance"].is_number_integer())
      f.instance = options["instance"].get<std::int64_t>();
  }
  try {
    const auto p = problem_registry().make(name, options);
    f.dimension = static_cast<std::int64_t>(p->bounds().lower.size());
    f.f_opt = p->known_optimum();
  } catch (...) {
    if (options.is_object() && options.contains("dimension") &&
        options["dimension"].is_number_integer())
      f.dimension = options["dimension"].get<std::int64_t>();
  }
  return f;
}

ProblemFactsByLabel problem_facts_of_suite(const json& suite) {
  ProblemFactsByLabel facts;
  for (const auto& p : suite.at("problems"))
    facts[p.at("label")] = problem_facts(p.at("name"), p.at("options").dump());
  return facts;
}

ResultsTable runs_table(const std::vector<RunRecord>& records, const ProblemFactsByLabel& facts) {
  ResultsTable t;
  t.columns = {"run_id",
               "problem",
               "problem_name",
               "dimension",
               "function",
               "instance",
               "optimizer",
               "optimizer_name",
               "run",
               "seed",
               "best_value",
               "f_opt",
               "precision",
               "evaluations",
               "iterations",
               "stop_reason",
               "failed_evaluations",
               "wall_seconds"};
  for (const auto& rec : records) {
    const ProblemFacts& f = facts_for(facts, rec.problem_label);
    const std::optional<double> f_opt = f.f_opt ? f.f_opt : rec.f_opt;
    t.rows.push_back(
        {rec.id(), rec.problem_label, rec.problem_name, f.dimension, optional_cell(f.function),
         optional_cell(f.instance), rec.optimizer_label, rec.optimizer_name, std::int64_t{rec.run},
         rec.seed, rec.result.best_value, optional_cell(f_opt),
         optional_cell(precision_of(rec.result.best_value, f_opt)), rec.result.evaluations,
         rec.result.iterations, std::string(to_string(rec.result.stop_reason)),
         rec.result.failed_evaluations, rec.wall_seconds});
  }
  return t;
}

ResultsTable convergence_table(const std::vector<RunRecord>& records,
                               const ProblemFactsByLabel& facts) {
  ResultsTable t;
  t.columns = {"run_id", "problem", "optimizer", "run", "evaluation", "best", "precision"};
  for (const auto& rec : records) {
    const ProblemFacts& f = facts_for(facts, rec.problem_label);
    const std::optional<double> f_opt = f.f_opt ? f.f_opt : rec.f_opt;
    for (std::size_t i = 0; i < rec.trace.evaluations.size(); ++i) {
      std::vector<TableCell> row = run_key(rec);
      row.insert(row.end(), {rec.trace.evaluations[i], rec.trace.best[i],
                             optional_cell(precision_of(rec.trace.best[i], f_opt))});
      t.rows.push_back(std::move(row));
    }
  }
  return t;
}

ResultsTable iterations_table(const std::vector<RunRecord>& records) {
  ResultsTable t;
  t.columns = {"run_id", "problem", "optimizer", "run", "iteration", "evaluations", "best"};
  for (const auto& rec : records)
    for (std::size_t i = 0; i < rec.trace.iteration_evaluations.size(); ++i) {
      std::vector<TableCell> row = run_key(rec);
      row.insert(row.end(), {rec.trace.iterations[i], rec.trace.iteration_evaluations[i],
                             rec.trace.iteration_best[i]});
      t.rows.push_back(std::move(row));
    }
  return t;
}

std::string table_csv(const ResultsTable& table) {
  std::ostringstream csv;
  const auto line = [&csv](const auto& cells, const auto& text) {
    for (std::size_t i = 0; i < cells.size(); ++i) csv << (i ? "," : "") << text(cells[i]);
    csv << "\n";
  };
  line(table.columns, [](const std::string& s) { return s; });
  const auto cell_text = [](const TableCell& c) {
    return std::visit(
        [](const auto& v) -> std::string {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::monostate>)
            return "NA";
          else if constexpr (std::is_same_v<T, std::string>)
            return v;
          else if constexpr (std::is_same_v<T, double>)
            return round_trip_number(v);
          else
            return std::to_string(v);
        },
        c);
  };
  for (const auto& row : table.rows) line(row, cell_text);
  return csv.str();
}

}  // namespace optbench
