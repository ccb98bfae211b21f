// The results tables (harness/results_table.hpp) as plain data and as CSV:
// the columns of runs.csv / convergence.csv / iterations.csv, missing cells,
// unsigned seeds, and f_opt from the problem or, where it cannot be
// constructed now, from the run file.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "../../harness/results_table.hpp"

namespace optbench {
namespace {

RunRecord record(const std::string& problem_label, const std::string& problem_name) {
  RunRecord r;
  r.problem_label = problem_label;
  r.problem_name = problem_name;
  r.optimizer_label = "de";
  r.optimizer_name = "de";
  r.run = 1;
  r.seed = std::numeric_limits<std::uint64_t>::max();
  r.result.best_value = 80.25;
  r.result.evaluations = 40;
  r.result.iterations = 4;
  r.wall_seconds = 0.5;
  r.trace.evaluations = {1, 30};
  r.trace.best = {100.5, 80.25};
  r.trace.iterations = {1};
  r.trace.iteration_evaluations = {10};
  r.trace.iteration_best = {100.5};
  return r;
}

std::size_t column(const ResultsTable& t, const std::string& name) {
  for (std::size_t k = 0; k < t.columns.size(); ++k)
    if (t.columns[k] == name) return k;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(ResultsTable, RunsHaveTheExportColumnsAndTheProblemsFacts) {
  ProblemFactsByLabel facts;
  facts["f8"] = problem_facts("bbob", R"({"function":8,"instance":2,"dimension":3})");
  ASSERT_TRUE(facts["f8"].f_opt);
  const double f_opt = *facts["f8"].f_opt;
  const ResultsTable t = runs_table({record("f8", "bbob")}, facts);
  const std::vector<std::string> expected{"run_id",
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
  EXPECT_EQ(t.columns, expected);
  ASSERT_EQ(t.rows.size(), 1u);
  const auto& row = t.rows[0];
  ASSERT_EQ(row.size(), expected.size());
  EXPECT_EQ(std::get<std::string>(row[column(t, "run_id")]), "f8/de/1");
  EXPECT_EQ(std::get<std::int64_t>(row[column(t, "dimension")]), 3);
  EXPECT_EQ(std::get<std::int64_t>(row[column(t, "function")]), 8);
  EXPECT_EQ(std::get<std::int64_t>(row[column(t, "instance")]), 2);
  EXPECT_EQ(std::get<std::uint64_t>(row[column(t, "seed")]),
            std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(std::get<double>(row[column(t, "f_opt")]), f_opt);
  EXPECT_EQ(std::get<double>(row[column(t, "precision")]), 80.25 - f_opt);
}

TEST(ResultsTable, FOptFallsBackToTheRunFileWhereTheProblemIsUnknown) {
  ProblemFactsByLabel facts;
  facts["p"] = problem_facts("no-such-problem", R"({"dimension": 4})");
  RunRecord stored = record("p", "no-such-problem");
  stored.f_opt = 0.25;
  const ResultsTable t = runs_table({stored, record("p", "no-such-problem")}, facts);
  EXPECT_EQ(std::get<std::int64_t>(t.rows[0][column(t, "dimension")]), 4);
  EXPECT_EQ(std::get<double>(t.rows[0][column(t, "f_opt")]), 0.25);
  EXPECT_EQ(std::get<double>(t.rows[0][column(t, "precision")]), 80.0);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(t.rows[1][column(t, "f_opt")]));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(t.rows[1][column(t, "precision")]));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(t.rows[1][column(t, "function")]));
}

TEST(ResultsTable, TracesInLongFormWithPrecision) {
  RunRecord r = record("p", "no-such-problem");
  r.f_opt = 0.5;
  const ResultsTable c = convergence_table({r}, {});
  EXPECT_EQ(c.columns, (std::vector<std::string>{"run_id", "problem", "optimizer", "run",
                                                 "evaluation", "best", "precision"}));
  ASSERT_EQ(c.rows.size(), 2u);
  EXPECT_EQ(std::get<std::int64_t>(c.rows[1][4]), 30);
  EXPECT_EQ(std::get<double>(c.rows[1][6]), 79.75);
  const ResultsTable i = iterations_table({r});
  EXPECT_EQ(i.columns, (std::vector<std::string>{"run_id", "problem", "optimizer", "run",
                                                 "iteration", "evaluations", "best"}));
  ASSERT_EQ(i.rows.size(), 1u);
  EXPECT_EQ(std::get<std::int64_t>(i.rows[0][5]), 10);
}

TEST(ResultsTable, CsvWritesNaForMissingCellsAndNumbersThatReadBack) {
  ResultsTable t;
  t.columns = {"a", "b", "c", "d", "e"};
  t.rows.push_back({std::string("x/y/0"), std::int64_t{-3},
                    std::numeric_limits<std::uint64_t>::max(), 0.1, TableCell()});
  t.rows.push_back({std::string("z"), std::int64_t{0}, std::uint64_t{7},
                    std::numeric_limits<double>::infinity(), 1e-300});
  EXPECT_EQ(table_csv(t),
            "a,b,c,d,e\n"
            "x/y/0,-3,18446744073709551615,0.1,NA\n"
            "z,0,7,inf,1e-300\n");
  EXPECT_EQ(table_csv(runs_table({}, {})).substr(0, 7), "run_id,");
}

}  // namespace
}  // namespace optbench
