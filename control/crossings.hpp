#pragma once
// The crossing scan behind the classical margins of a scalar loop, shared by
// control/margins.cpp (Hessenberg frequency response, Illinois refinement)
// and the dense reference scalar_margins of problems/helicopter (dense
// solves, bisection), and the bisection both that reference and the paper
// study's scalar_loop_margins refine crossings with. The two margin
// implementations differ in how they evaluate the loop and find its roots,
// which is what the reference checks; the scan itself is the textbook
// definition (Skogestad & Postlethwaite, Multivariable Feedback Control,
// 2nd ed. 2005, sec. 2.4.3).
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

namespace optbench::control::kernels {

// A root of g on [lo, hi] (g(lo), g(hi) of opposite signs) by `iterations`
// halvings of the bracket at midpoint(lo, hi); the last bracket's midpoint.
template <class G, class Midpoint>
double bisect_sign_change(G&& g, double lo, double hi, Midpoint&& midpoint, int iterations = 60) {
  double glo = g(lo);
  for (int i = 0; i < iterations; ++i) {
    const double mid = midpoint(lo, hi);
    const double gm = g(mid);
    if ((gm < 0.0) == (glo < 0.0)) {
      lo = mid;
      glo = gm;
    } else {
      hi = mid;
    }
  }
  return midpoint(lo, hi);
}

// Classical margins of the scalar loop l under negative feedback: `l[k]` is
// its value at grid[k] (log10 rad/s, increasing), `loop(x)` its value at any
// x, `root(g, lo, hi)` a root of g on a bracket of one grid step. Sets
// `gain_upper` to the smallest factor > 1 at a phase crossover (+inf if
// none), `gain_lower` to the largest < 1 (0 if none), `phase_margin_deg` to
// the smallest 180 - |arg l| over gain crossovers (+inf if |l| never crosses
// 1), `phase_crossover_upper` and `phase_crossover_lower` to the rad/s of
// those two phase crossovers (0 if none), `phase_crossover` to the rad/s of
// the limiting gain margin, the one nearest 0 dB (MATLAB's and Octave's
// `margin` convention), and `gain_crossover` to the rad/s of the limiting
// phase margin; other members of `m` are left alone.
template <class Margins, class Loop, class Root>
void classical_margins(const std::vector<double>& grid, const std::vector<std::complex<double>>& l,
                       Loop&& loop, Root&& root, Margins& m) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  m.gain_upper = inf;
  m.gain_lower = 0.0;
  m.phase_margin_deg = inf;
  m.phase_crossover = m.phase_crossover_upper = m.phase_crossover_lower = 0.0;
  m.gain_crossover = 0.0;
  for (std::size_t k = 0; k + 1 < grid.size(); ++k) {
    const std::complex<double> l0 = l[k], l1 = l[k + 1];
    if ((std::abs(l0) < 1.0) != (std::abs(l1) < 1.0)) {
      const double x =
          root([&](double y) { return std::abs(loop(y)) - 1.0; }, grid[k], grid[k + 1]);
      const double pm = 180.0 - std::abs(std::arg(loop(x))) * 180.0 / M_PI;
      if (pm < m.phase_margin_deg) {
        m.phase_margin_deg = pm;
        m.gain_crossover = std::pow(10.0, x);
      }
    }
    if ((l0.imag() < 0.0) != (l1.imag() < 0.0) && (l0.real() < 0.0 || l1.real() < 0.0)) {
      const double x = root([&](double y) { return loop(y).imag(); }, grid[k], grid[k + 1]);
      const std::complex<double> lx = loop(x);
      if (!(lx.real() < 0.0)) continue;  // crossed the positive real axis
      const double factor = 1.0 / std::abs(lx);
      if (factor > 1.0 && factor < m.gain_upper) {
        m.gain_upper = factor;
        m.phase_crossover_upper = std::pow(10.0, x);
      } else if (factor < 1.0 && factor > m.gain_lower) {
        m.gain_lower = factor;
        m.phase_crossover_lower = std::pow(10.0, x);
      }
    }
  }
  // The limiting one: smaller |log| of the factor (a missing side is
  // infinitely far: gain_upper +inf, gain_lower 0).
  const bool lower_limits =
      m.gain_lower > 0.0 && (!std::isfinite(m.gain_upper) || 1.0 / m.gain_lower < m.gain_upper);
  m.phase_crossover = lower_limits ? m.phase_crossover_lower : m.phase_crossover_upper;
}

}  // namespace optbench::control::kernels
