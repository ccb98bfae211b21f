#include "smoothing.hpp"

#include <string>

#include "../../core/errors.hpp"

namespace optbench::sysid {

std::vector<double> smooth_five_point_cubic(std::span<const double> y) {
  const std::size_t m = y.size();
  if (m < 5)
    throw ConfigError("smoothing filter: record length = " + std::to_string(m) +
                      " is shorter than the 5 points eq. (2) needs");
  std::vector<double> out(m);
  // Eq. (2), first two rows: the cubic through y_1..y_5 evaluated at 1 and 2.
  out[0] = (69.0 * y[0] + 4.0 * (y[1] + y[3]) - 6.0 * y[2] - y[4]) / 70.0;
  out[1] = (2.0 * (y[0] + y[4]) + 27.0 * y[1] + 12.0 * y[2] - 8.0 * y[3]) / 35.0;
  // Interior row, i = 3..m-2 (1-based).
  for (std::size_t i = 2; i + 2 < m; ++i)
    out[i] = (-3.0 * (y[i - 2] + y[i + 2]) + 12.0 * (y[i - 1] + y[i + 1]) + 17.0 * y[i]) / 35.0;
  // Last two rows: the cubic through y_{m-4}..y_m evaluated at m-1 and m.
  const std::size_t e = m - 1;  // 0-based index of y_m
  out[e - 1] =
      (2.0 * (y[e - 4] + y[e]) - 8.0 * y[e - 3] + 12.0 * y[e - 2] + 27.0 * y[e - 1]) / 35.0;
  out[e] = (-y[e - 4] + 4.0 * (y[e - 3] + y[e - 1]) - 6.0 * y[e - 2] + 69.0 * y[e]) / 70.0;
  return out;
}

std::vector<double> smooth_five_point_cubic(std::span<const double> y, int passes) {
  if (passes < 0)
    throw ConfigError("smoothing filter: passes = " + std::to_string(passes) + " must be >= 0");
  if (y.size() < 5)  // checked here too so that passes = 0 rejects short records alike
    throw ConfigError("smoothing filter: record length = " + std::to_string(y.size()) +
                      " is shorter than the 5 points eq. (2) needs");
  std::vector<double> current(y.begin(), y.end());
  for (int pass = 0; pass < passes; ++pass) current = smooth_five_point_cubic(current);
  return current;
}

}  // namespace optbench::sysid
