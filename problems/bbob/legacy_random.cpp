#include "legacy_random.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace optbench::bbob {

namespace {

// One step of the minimal standard generator, Schrage's method (no overflow
// in 32-bit arithmetic; done in 64-bit here).
std::int64_t park_miller_step(std::int64_t state) {
  const std::int64_t hi = state / 127773;
  state = 16807 * (state - hi * 127773) - 2836 * hi;
  if (state < 0) state += 2147483647;
  return state;
}

}  // namespace

std::vector<double> legacy_uniform(std::size_t n, std::int64_t seed) {
  if (seed < 0) seed = -seed;
  if (seed < 1) seed = 1;
  std::int64_t state = seed;
  std::int64_t table[32] = {};
  for (int i = 39; i >= 0; --i) {
    state = park_miller_step(state);
    if (i < 32) table[i] = state;
  }
  std::int64_t current = table[0];
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    state = park_miller_step(state);
    const std::int64_t slot = current / 67108865;  // 0..31
    current = table[slot];
    table[slot] = state;
    out[i] = static_cast<double>(current) / 2.147483647e9;
    if (out[i] == 0.0) out[i] = 1e-99;
  }
  return out;
}

std::vector<double> legacy_gauss(std::size_t n, std::int64_t seed) {
  const std::vector<double> u = legacy_uniform(2 * n, seed);
  std::vector<double> g(n);
  for (std::size_t i = 0; i < n; ++i) {
    g[i] = std::sqrt(-2.0 * std::log(u[i])) * std::cos(2.0 * std::numbers::pi * u[n + i]);
    if (g[i] == 0.0) g[i] = 1e-99;
  }
  return g;
}

std::vector<double> legacy_rotation(std::int64_t seed, std::size_t d) {
  const std::vector<double> g = legacy_gauss(d * d, seed);
  // b(row, col) = g[col * d + row]: the Gaussians fill the matrix by columns.
  std::vector<double> b(d * d);
  for (std::size_t row = 0; row < d; ++row)
    for (std::size_t col = 0; col < d; ++col) b[row * d + col] = g[col * d + row];
  for (std::size_t i = 0; i < d; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      double prod = 0.0;
      for (std::size_t k = 0; k < d; ++k) prod += b[k * d + i] * b[k * d + j];
      for (std::size_t k = 0; k < d; ++k) b[k * d + i] -= prod * b[k * d + j];
    }
    double prod = 0.0;
    for (std::size_t k = 0; k < d; ++k) prod += b[k * d + i] * b[k * d + i];
    const double norm = std::sqrt(prod);
    for (std::size_t k = 0; k < d; ++k) b[k * d + i] /= norm;
  }
  return b;
}

std::vector<double> legacy_xopt(std::int64_t seed, std::size_t d) {
  std::vector<double> x = legacy_uniform(d, seed);
  for (double& v : x) {
    v = 8.0 * std::floor(1e4 * v) / 1e4 - 4.0;
    if (v == 0.0) v = -1e-5;
  }
  return x;
}

double legacy_fopt(int function, long instance) {
  std::int64_t seed = function;
  if (function == 4) seed = 3;
  if (function == 18) seed = 17;
  seed += 10000 * static_cast<std::int64_t>(instance);
  const double g1 = legacy_gauss(1, seed)[0];
  const double g2 = legacy_gauss(1, seed + 1)[0];
  const double rounded = std::floor(100.0 * 100.0 * g1 / g2 + 0.5) / 100.0;
  return std::min(1000.0, std::max(-1000.0, rounded));
}

}  // namespace optbench::bbob
