#pragma once
// The five-point cubic least-squares smoothing filter of Ma, Wu & Ding 2017,
// eq. (2) (after Wang & Hu, their ref. 22): each sample is replaced by the
// value at that sample of the cubic fitted by least squares to five adjacent
// samples (Savitzky & Golay, Anal. Chem. 36(8), 1964). Interior points use
// the centred window; the first two and last two points use the same window
// as their nearest interior neighbour, evaluated off-centre — the paper's
// four special formulas. All five formulas reproduce any cubic exactly.
#include <span>
#include <vector>

namespace optbench::sysid {

// One pass of eq. (2) over y (y.size() >= 5, else ConfigError naming the length).
std::vector<double> smooth_five_point_cubic(std::span<const double> y);

// `passes` successive passes (0 returns y unchanged; negative: ConfigError).
// The paper notes that more passes smooth more but eventually bias the fit.
std::vector<double> smooth_five_point_cubic(std::span<const double> y, int passes);

}  // namespace optbench::sysid
