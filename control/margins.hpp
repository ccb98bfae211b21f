#pragma once
// Stability margins of feedback loops, cheap enough for an optimisation loop.
//
// Frequency response. G(jw) = C (jw I - A)^-1 B is evaluated through one
// orthogonal Hessenberg reduction A = Q H Q' per system; each frequency then
// costs one O(n^2) elimination with the upper Hessenberg jw I - H instead of
// an O(n^3) dense factorisation (Laub 1981, "Efficient multivariable
// frequency response computations", IEEE TAC 26(2):407-408).
//
// Loop-at-a-time margins at the inputs of a closed loop. For the closed loop
// x' = A x (the loop closed at m inputs u = C x entering through B), breaking
// the loop at input i with the other m - 1 closed gives a scalar loop l_i
// (negative-feedback convention) whose sensitivity is the i-th diagonal entry
// of the input sensitivity S(s) = (I + L(s))^-1 = I + C (sI - A)^-1 B
// (matrix inversion lemma; Skogestad & Postlethwaite, Multivariable Feedback
// Control, 2nd ed. 2005, sec. 4.9 and 9.1): S_ii = 1 / (1 + l_i). So one
// Hessenberg reduction of the closed loop serves all m channels.
//
// Per channel:
//   - classical gain margins (factors; `gain_upper` the smallest > 1 at a
//     phase crossover, `gain_lower` the largest < 1, each with its -180 deg
//     crossing, and `phase_crossover` the crossing of the one nearest 0 dB,
//     as MATLAB's and Octave's `margin` report it) and the phase margin
//     (smallest |180 deg + arg l| at a gain crossover), on a log-frequency
//     grid with each crossing refined by the Illinois variant of regula falsi
//     on log10(w) (Dowell & Jarratt 1971, BIT 11:168-174);
//   - the balanced (skew sigma = 0) disk margin of Seiler, Packard &
//     Gahinet, "An introduction to disk margins", IEEE Control Systems
//     Magazine 40(5):78-95, 2020: the loop is stable for every gain/phase
//     factor f in D(alpha) = {(1 + d/2) / (1 - d/2) : |d| <= alpha} iff
//     alpha < alpha_max = 1 / ||S - 1/2||_inf = 1 / ||(S - T)/2||_inf
//     (T = 1 - S; python-control's disk_margins and MATLAB's diskmargin use
//     the same definition). The disk meets the real axis at the disk gain
//     margins gmin = (2 - a)/(2 + a), gmax = (2 + a)/(2 - a) (+inf when
//     a >= 2), and the disk phase margin is 2 atan(a/2) (90 deg at a >= 2).
//     The peak of |S - 1/2| is taken over the grid and the extra
//     frequencies given (e.g. the closed-loop modes' natural frequencies,
//     where sharp peaks live), each near-maximal grid peak refined by golden
//     section search on log10(w), and over w -> inf (|S(inf) - 1/2| = 1/2
//     for a strictly proper loop, so alpha_max <= 2). The disk margin needs a
//     stable nominal closed loop (the caller's check); it is exact for the
//     continuous-time SISO loop up to the grid's resolution of isolated peaks.
#include <complex>
#include <vector>

#include "control.hpp"

namespace optbench::control {

class FrequencyResponse {
 public:
  // G(s) = C (sI - A)^-1 B; A square n x n, B n x m, C p x n.
  FrequencyResponse(const Matrix& a, const Matrix& b, const Matrix& c);
  // The p x m response at s = j omega.
  [[nodiscard]] Eigen::MatrixXcd operator()(double omega) const;
  // One entry (i, j) at s = j omega (one right-hand side).
  [[nodiscard]] std::complex<double> entry(double omega, Eigen::Index i, Eigen::Index j) const;
  [[nodiscard]] Eigen::Index states() const { return h_.rows(); }

 private:
  Matrix h_;    // upper Hessenberg, A = Q H Q'
  Matrix qtb_;  // Q' B
  Matrix cq_;   // C Q
};

struct DiskMargin {
  double alpha = 0;             // alpha_max
  double gain_lower = 0;        // gmin (factor)
  double gain_upper = 0;        // gmax (factor; +inf when alpha >= 2)
  double phase_margin_deg = 0;  // 2 atan(alpha / 2)
  double frequency = 0;         // rad/s of the peak of |S - 1/2| (+inf: at w -> inf)
};
// The disk (sigma = 0) for a given alpha.
DiskMargin balanced_disk(double alpha);

struct LoopMargins {
  double gain_upper = 0, gain_lower = 0, phase_margin_deg = 0;
  // rad/s of the limiting gain margin (the one nearest 0 dB) and phase
  // margin, and of the upper and lower gain margins' phase crossovers (0 if
  // none).
  double phase_crossover = 0, gain_crossover = 0;
  double phase_crossover_upper = 0, phase_crossover_lower = 0;
  DiskMargin disk{};
  [[nodiscard]] double gain_upper_db() const;  // +inf if none
  [[nodiscard]] double gain_lower_db() const;  // -inf if none (as a negative number)
};

struct MarginGrid {
  double log10_lo = -4, log10_hi = 5;     // rad/s
  int points = 3000;                      // log-spaced, >= 2
  std::vector<double> extra_frequencies;  // rad/s, added to the grid (e.g. mode frequencies)
};

// Loop-at-a-time margins at each of the m inputs of the closed loop
// x' = A_closed x, loop signals u = C x entering through B (n x m, m x n),
// from S = I + C (sI - A_closed)^-1 B. Throws ConfigError on bad sizes.
std::vector<LoopMargins> loop_at_a_time_margins(const Matrix& a_closed, const Matrix& b,
                                                const Matrix& c, const MarginGrid& grid = {});

// Margins of one scalar open loop l(s) = c (sI - a)^-1 b (negative feedback).
LoopMargins siso_margins(const Matrix& a, const Matrix& b, const Matrix& c,
                         const MarginGrid& grid = {});

}  // namespace optbench::control
