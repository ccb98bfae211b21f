#include "robustness.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include <tbb/parallel_for.h>
#include <Eigen/Dense>

#include "../../control/crossings.hpp"
#include "../../core/errors.hpp"
#include "../../core/rng.hpp"

namespace optbench::heli {

StateSpace lqg_input_loop(const Design& design) {
  if (design.lqg.L.rows() != inner_states)
    throw ConfigError("lqg_input_loop: the design has no Kalman gain (rho must be > 0)");
  return lqg_loop(design, design.lqg);
}

namespace {

std::complex<double> scalar_response(const StateSpace& s, double omega) {
  return control::frequency_response(s, omega)(0, 0);
}

// Bisection on log omega (at the geometric midpoint) for a root of f between
// a and b (f(a), f(b) of opposite sign).
template <class F>
double refine_root(F&& f, double a, double b) {
  return control::kernels::bisect_sign_change(f, a, b,
                                              [](double u, double v) { return std::sqrt(u * v); });
}

double to_db(double factor) { return 20.0 * std::log10(factor); }

}  // namespace

LoopMargins scalar_loop_margins(const StateSpace& scalar_loop, double lo, double hi, int points) {
  if (scalar_loop.B.cols() != 1 || scalar_loop.C.rows() != 1)
    throw ConfigError("scalar_loop_margins: loop must be single-input single-output");
  const control::Vector omegas = control::logspace(lo, hi, points);
  std::vector<std::complex<double>> l(points);
  for (int i = 0; i < points; ++i) l[i] = scalar_response(scalar_loop, omegas(i));

  LoopMargins m;
  m.gain_upper = std::numeric_limits<double>::infinity();
  m.gain_lower = 0.0;
  m.phase_margin_deg = std::numeric_limits<double>::infinity();
  const auto imag_part = [&](double w) { return scalar_response(scalar_loop, w).imag(); };
  const auto magnitude_minus_one = [&](double w) {
    return std::abs(scalar_response(scalar_loop, w)) - 1.0;
  };
  for (int i = 0; i + 1 < points; ++i) {
    // Phase crossover: l(jw) on the negative real axis.
    if ((l[i].imag() < 0) != (l[i + 1].imag() < 0) && (l[i].real() < 0 || l[i + 1].real() < 0)) {
      const double w = refine_root(imag_part, omegas(i), omegas(i + 1));
      const std::complex<double> at = scalar_response(scalar_loop, w);
      if (at.real() < 0) {
        const double factor = -1.0 / at.real();
        if (factor > 1.0 && factor < m.gain_upper) {
          m.gain_upper = factor;
          m.phase_crossover = w;
        }
        if (factor < 1.0) m.gain_lower = std::max(m.gain_lower, factor);
      }
    }
    // Gain crossover: |l(jw)| = 1.
    if ((std::abs(l[i]) < 1.0) != (std::abs(l[i + 1]) < 1.0)) {
      const double w = refine_root(magnitude_minus_one, omegas(i), omegas(i + 1));
      const double phase_deg = std::arg(scalar_response(scalar_loop, w)) * 180.0 / M_PI;
      const double margin = std::abs(180.0 + phase_deg) < std::abs(phase_deg - 180.0)
                                ? 180.0 + phase_deg
                                : phase_deg - 180.0;
      if (std::abs(margin) < std::abs(m.phase_margin_deg)) {
        m.phase_margin_deg = std::abs(margin);
        m.gain_crossover = w;
      }
    }
  }
  m.gain_upper_db = to_db(m.gain_upper);
  m.gain_lower_db =
      m.gain_lower > 0 ? to_db(m.gain_lower) : -std::numeric_limits<double>::infinity();
  return m;
}

StateSpace loop_at_a_time(const StateSpace& loop, int channel) {
  const Eigen::Index m = loop.B.cols();
  if (loop.C.rows() != m) throw ConfigError("loop_at_a_time: loop must be square");
  if (channel < 0 || channel >= m)
    throw ConfigError("loop_at_a_time: channel " + std::to_string(channel) + " out of range");
  // u_k = -y_k for k != channel; u_channel is the broken loop's input.
  Matrix closing = Matrix::Identity(m, m);
  closing(channel, channel) = 0.0;
  StateSpace s;
  s.A = loop.A - loop.B * closing * loop.C;
  s.B = loop.B.col(channel);
  s.C = loop.C.row(channel);
  s.D = Matrix::Zero(1, 1);
  return s;
}

std::vector<LoopMargins> loop_at_a_time_margins(const StateSpace& loop) {
  std::vector<LoopMargins> out;
  for (int j = 0; j < loop.B.cols(); ++j)
    out.push_back(scalar_loop_margins(loop_at_a_time(loop, j)));
  return out;
}

namespace {

std::vector<double> draw_factors(int samples, double spread, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> factors(static_cast<std::size_t>(samples) * parameter_names.size());
  for (double& f : factors) f = 1.0 + spread * (2.0 * rng.uniform() - 1.0);
  return factors;
}

void check_monte_carlo_inputs(int samples, double spread) {
  if (samples < 1)
    throw ConfigError("samples = " + std::to_string(samples) + " must be at least 1");
  if (!(spread >= 0.0) || !(spread < 1.0))
    throw ConfigError("spread = " + std::to_string(spread) + " must be in [0, 1)");
}

Model apply_factors(const Model& nominal, const double* factors) {
  Model m = nominal;
  for (std::size_t p = 0; p < parameter_names.size(); ++p) m.values[p] *= factors[p];
  return m;
}

}  // namespace

Model perturbed_model(const Model& nominal, double spread, std::uint64_t seed, int index) {
  check_monte_carlo_inputs(index + 1, spread);
  const std::vector<double> f = draw_factors(index + 1, spread, seed);
  return apply_factors(nominal,
                       f.data() + static_cast<std::size_t>(index) * parameter_names.size());
}

MonteCarloResult monte_carlo(const Model& nominal, const Design& design, int samples, double spread,
                             std::uint64_t seed) {
  check_monte_carlo_inputs(samples, spread);
  const bool with_observer = design.lqg.L.rows() == inner_states;
  MonteCarloResult result;
  result.spread = spread;
  result.seed = seed;
  result.samples.resize(samples);
  const std::vector<double> factors = draw_factors(samples, spread, seed);

  const auto analyse = [&](const Model& plant) {
    MonteCarloSample s;
    const Matrix a = plant.a_matrix();
    const Matrix b = plant.b_matrix();
    const flight::ClosedLoop sf =
        flight::hover_closed_loop(a, b, design, flight::InnerFeedback::state);
    s.max_real_state = control::max_real_eigenvalue(sf.system.A);
    s.stable_state = s.max_real_state < -1e-6;
    s.cost_state = flight::step_cost(sf);
    if (with_observer) {
      const flight::ClosedLoop ob =
          flight::hover_closed_loop(a, b, design, flight::InnerFeedback::observer);
      s.max_real_observer = control::max_real_eigenvalue(ob.system.A);
      s.stable_observer = s.max_real_observer < -1e-6;
      s.cost_observer = flight::step_cost(ob);
    }
    return s;
  };
  const MonteCarloSample nominal_sample = analyse(nominal);
  result.nominal_cost_state = nominal_sample.cost_state;
  result.nominal_cost_observer = nominal_sample.cost_observer;

  tbb::parallel_for(0, samples, [&](int i) {
    result.samples[static_cast<std::size_t>(i)] = analyse(apply_factors(
        nominal, factors.data() + static_cast<std::size_t>(i) * parameter_names.size()));
  });
  int stable_state = 0, stable_observer = 0;
  for (const auto& s : result.samples) {
    stable_state += s.stable_state ? 1 : 0;
    stable_observer += s.stable_observer ? 1 : 0;
  }
  result.fraction_stable_state = static_cast<double>(stable_state) / samples;
  result.fraction_stable_observer =
      with_observer ? static_cast<double>(stable_observer) / samples : 0.0;
  return result;
}

}  // namespace optbench::heli
