#include "margins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Eigenvalues>

#include "crossings.hpp"

namespace optbench::control {

namespace {

using cd = std::complex<double>;
constexpr double inf = std::numeric_limits<double>::infinity();

// Solves (j omega I - H) X = X in place, H upper Hessenberg: Gaussian
// elimination with partial pivoting between adjacent rows (the only
// candidates below the diagonal), then back substitution. O(n^2 (1 + k)).
void solve_shifted_hessenberg(const Matrix& h, double omega, Eigen::MatrixXcd& x) {
  const Eigen::Index n = h.rows();
  Eigen::MatrixXcd m = (-h).cast<cd>();
  m.diagonal().array() += cd(0.0, omega);
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    if (std::abs(m(k + 1, k)) > std::abs(m(k, k))) {
      for (Eigen::Index j = k; j < n; ++j) std::swap(m(k, j), m(k + 1, j));
      x.row(k).swap(x.row(k + 1));
    }
    if (m(k + 1, k) == cd(0.0) || m(k, k) == cd(0.0)) continue;
    const cd f = m(k + 1, k) / m(k, k);
    for (Eigen::Index j = k + 1; j < n; ++j) m(k + 1, j) -= f * m(k, j);
    x.row(k + 1) -= f * x.row(k);
  }
  for (Eigen::Index k = n - 1; k >= 0; --k) {
    for (Eigen::Index j = k + 1; j < n; ++j) x.row(k) -= m(k, j) * x.row(j);
    x.row(k) /= m(k, k);
  }
}

// Root of g on [lo, hi] (g(lo), g(hi) of opposite signs) by the Illinois
// variant of regula falsi.
template <class G>
double illinois(G&& g, double lo, double hi) {
  double glo = g(lo), ghi = g(hi);
  if (glo == 0.0) return lo;
  if (ghi == 0.0) return hi;
  int side = 0;
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 100 && hi - lo > 1e-13 * (1.0 + std::abs(lo)); ++it) {
    x = (lo * ghi - hi * glo) / (ghi - glo);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    const double gx = g(x);
    if (gx == 0.0) return x;
    if ((gx < 0.0) == (ghi < 0.0)) {
      hi = x;
      ghi = gx;
      if (side == 1) glo *= 0.5;
      side = 1;
    } else {
      lo = x;
      glo = gx;
      if (side == -1) ghi *= 0.5;
      side = -1;
    }
  }
  return x;
}

// Maximum of f on [lo, hi] by golden-section search (f unimodal there).
template <class F>
std::pair<double, double> golden_max(F&& f, double lo, double hi) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 40; ++it) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + r * (hi - lo);
      f2 = f(x2);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - r * (hi - lo);
      f1 = f(x1);
    }
  }
  return f1 > f2 ? std::pair{x1, f1} : std::pair{x2, f2};
}

std::vector<double> log_grid(const MarginGrid& grid) {
  if (!(grid.points >= 2) || !std::isfinite(grid.log10_lo) || !std::isfinite(grid.log10_hi) ||
      !(grid.log10_lo < grid.log10_hi))
    throw ConfigError("margin grid: need points >= 2 and log10_lo < log10_hi (points " +
                      std::to_string(grid.points) + ")");
  std::vector<double> g(static_cast<std::size_t>(grid.points));
  for (std::size_t k = 0; k < g.size(); ++k)
    g[k] = grid.log10_lo + (grid.log10_hi - grid.log10_lo) * static_cast<double>(k) /
                               static_cast<double>(grid.points - 1);
  for (double w : grid.extra_frequencies)
    if (std::isfinite(w) && w > 0.0) g.push_back(std::log10(w));
  std::sort(g.begin(), g.end());
  g.erase(std::unique(g.begin(), g.end()), g.end());
  return g;
}

// All margins of one loop from its sensitivity s(x) = S(j 10^x), given on
// the grid and callable anywhere.
template <class Sens>
LoopMargins margins_of(const std::vector<double>& grid, const std::vector<cd>& s, Sens&& sens) {
  LoopMargins m;
  const auto loop = [&](double x) { return 1.0 / sens(x) - 1.0; };
  std::vector<cd> l(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) l[k] = 1.0 / s[k] - 1.0;
  kernels::classical_margins(
      grid, l, loop, [](auto&& g, double lo, double hi) { return illinois(g, lo, hi); }, m);
  // Disk margin: the peak of |S - 1/2| over the grid (refined) and w -> inf.
  std::vector<double> d(s.size());
  double grid_max = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    d[k] = std::abs(s[k] - 0.5);
    grid_max = std::max(grid_max, d[k]);
  }
  double peak = 0.5, peak_at = inf;  // the strictly proper loop's value at w -> inf
  const auto dist = [&](double x) { return std::abs(sens(x) - 0.5); };
  const std::size_t n = d.size();
  for (std::size_t k = 0; k < n; ++k) {
    const bool local_max = (k == 0 || d[k] >= d[k - 1]) && (k + 1 == n || d[k] >= d[k + 1]);
    if (!local_max || d[k] < 0.5 * grid_max) continue;
    if (d[k] > peak) {
      peak = d[k];
      peak_at = std::pow(10.0, grid[k]);
    }
    const auto [x, v] =
        golden_max(dist, grid[k == 0 ? 0 : k - 1], grid[k + 1 == n ? n - 1 : k + 1]);
    if (v > peak) {
      peak = v;
      peak_at = std::pow(10.0, x);
    }
  }
  m.disk = balanced_disk(1.0 / peak);
  m.disk.frequency = peak_at;
  return m;
}

}  // namespace

FrequencyResponse::FrequencyResponse(const Matrix& a, const Matrix& b, const Matrix& c) {
  if (a.rows() != a.cols() || b.rows() != a.rows() || c.cols() != a.rows())
    throw ConfigError("frequency response: A " + std::to_string(a.rows()) + "x" +
                      std::to_string(a.cols()) + ", B " + std::to_string(b.rows()) + "x" +
                      std::to_string(b.cols()) + ", C " + std::to_string(c.rows()) + "x" +
                      std::to_string(c.cols()) + " do not fit");
  if (a.rows() == 0) {
    h_ = a;
    qtb_ = b;
    cq_ = c;
    return;
  }
  const Eigen::HessenbergDecomposition<Matrix> hess(a);
  h_ = hess.matrixH();
  const Matrix q = hess.matrixQ();
  qtb_ = q.transpose() * b;
  cq_ = c * q;
}

Eigen::MatrixXcd FrequencyResponse::operator()(double omega) const {
  Eigen::MatrixXcd x = qtb_.cast<cd>();
  if (h_.rows() > 0) solve_shifted_hessenberg(h_, omega, x);
  return cq_.cast<cd>() * x;
}

cd FrequencyResponse::entry(double omega, Eigen::Index i, Eigen::Index j) const {
  Eigen::MatrixXcd x = qtb_.col(j).cast<cd>();
  if (h_.rows() > 0) solve_shifted_hessenberg(h_, omega, x);
  return (cq_.row(i).cast<cd>() * x)(0, 0);
}

DiskMargin balanced_disk(double alpha) {
  DiskMargin d;
  d.alpha = alpha;
  if (!(alpha > 0.0)) {
    d.gain_lower = d.gain_upper = 1.0;
    return d;
  }
  d.gain_lower = alpha >= 2.0 ? 0.0 : (2.0 - alpha) / (2.0 + alpha);
  d.gain_upper = alpha >= 2.0 ? inf : (2.0 + alpha) / (2.0 - alpha);
  d.phase_margin_deg = alpha >= 2.0 ? 90.0 : 2.0 * std::atan(0.5 * alpha) * 180.0 / M_PI;
  return d;
}

double LoopMargins::gain_upper_db() const {
  return std::isfinite(gain_upper) ? 20.0 * std::log10(gain_upper) : inf;
}
double LoopMargins::gain_lower_db() const {
  return gain_lower > 0.0 ? 20.0 * std::log10(gain_lower) : -inf;
}

std::vector<LoopMargins> loop_at_a_time_margins(const Matrix& a_closed, const Matrix& b,
                                                const Matrix& c, const MarginGrid& grid) {
  if (b.cols() != c.rows())
    throw ConfigError("loop-at-a-time margins: B has " + std::to_string(b.cols()) + " inputs, C " +
                      std::to_string(c.rows()) + " outputs (must be equal)");
  const FrequencyResponse g(a_closed, b, c);
  const std::vector<double> x = log_grid(grid);
  const auto channels = static_cast<std::size_t>(b.cols());
  std::vector<std::vector<cd>> s(channels, std::vector<cd>(x.size()));
  for (std::size_t k = 0; k < x.size(); ++k) {
    const Eigen::MatrixXcd gk = g(std::pow(10.0, x[k]));
    for (std::size_t i = 0; i < channels; ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      s[i][k] = 1.0 + gk(ii, ii);
    }
  }
  std::vector<LoopMargins> out;
  out.reserve(channels);
  for (std::size_t i = 0; i < channels; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    out.push_back(
        margins_of(x, s[i], [&](double y) { return 1.0 + g.entry(std::pow(10.0, y), ii, ii); }));
  }
  return out;
}

LoopMargins siso_margins(const Matrix& a, const Matrix& b, const Matrix& c,
                         const MarginGrid& grid) {
  if (b.cols() != 1 || c.rows() != 1)
    throw ConfigError("siso margins: need one input and one output (B has " +
                      std::to_string(b.cols()) + " columns, C " + std::to_string(c.rows()) +
                      " rows)");
  const FrequencyResponse g(a, b, c);
  const std::vector<double> x = log_grid(grid);
  const auto sens = [&](double y) { return 1.0 / (1.0 + g.entry(std::pow(10.0, y), 0, 0)); };
  std::vector<cd> s(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) s[k] = sens(x[k]);
  return margins_of(x, s, sens);
}

}  // namespace optbench::control
