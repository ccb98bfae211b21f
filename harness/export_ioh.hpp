#pragma once
// IOHprofiler's data format, as IOHexperimenter's Analyzer logger (v2,
// include/ioh/logger/analyzer.hpp) writes it, so that IOHanalyzer loads the
// folder as it is: per optimiser a folder with, per function,
// IOHprofiler_f<id>_<name>.json (meta data: suite, function_id,
// function_name, maximization, algorithm, attributes, scenarios per dimension
// with the runs' instance, evaluations and best point) and
// data_f<id>_<name>/IOHprofiler_f<id>_DIM<d>.dat (per run a header line
// "evaluations raw_y", then one line per improvement of the best-so-far and
// a last line at the run's last evaluation when that was no improvement).
// raw_y and best.y are f - f_opt where the problem's optimum is known (what
// the logger writes for IOH's BBOB problems, whose raw objective excludes
// the shift f_opt), the raw f otherwise. IOHanalyzer (R/DataSet.R, stats.R)
// then reads maxRT = the block's last evaluation count and ERT = (sum of
// first hits and of maxRT of unsuccessful runs) / successes.
#include <cstddef>
#include <filesystem>

#include "report.hpp"

namespace optbench {

// Writes OUT/<optimizer label>/...; returns the number of runs written.
std::size_t export_ioh(const LoadedResults& results, const std::filesystem::path& out);

}  // namespace optbench
