#pragma once
// COCO's bbob data format (numbbo/coco code-experiments/src/logger_bbob.c,
// read by cocopp), for problems with a known optimum: per optimiser a folder
// with bbobexp_f<id>.info (per dimension: a line "suite = 'bbob', funcId = F,
// DIM = D, Precision = 1.000e-08, algId = '...', ...", a "%" comment line and
// "data_f<id>/bbobexp_f<id>_DIM<d>.dat, <instance>:<evals>|<precision>, ...")
// and data_f<id>/bbobexp_f<id>_DIM<d>.dat (target-triggered lines: the first
// evaluation and whenever the precision f - f_opt falls below the next
// 10^(k/5)) and .tdat (evaluation-triggered lines at floor(10^(k/20)) and the
// last evaluation). Each run starts with the header line "% f evaluations |
// g evaluations | best noise-free fitness - Fopt (<f_opt>) + sum g_i+ |
// measured fitness | best measured fitness or single-digit g-values | x1 |
// x2...". Lines are "evals 0 precision f best_f" in COCO's printf formats;
// optbench's traces keep the best-so-far, not every evaluated value, so the
// "measured fitness" column holds the best-so-far (it equals the evaluated
// value on .dat lines, which fall on improvements) and no x is written
// (COCO also omits x above 21 variables).
#include <cstddef>
#include <filesystem>

#include "report.hpp"

namespace optbench {

// Writes OUT/<optimizer label>/...; returns the number of runs written
// (problems without a known optimum are skipped).
std::size_t export_coco(const LoadedResults& results, const std::filesystem::path& out);

}  // namespace optbench
