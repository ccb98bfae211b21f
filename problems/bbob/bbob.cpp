#include "bbob.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "legacy_random.hpp"

namespace optbench::bbob {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// T_osz, the oscillation of RR-6829 (COCO transform_vars_oscillate.c); also
// applied to a scalar objective value by f6 and f21/f22. COCO computes
// (exp(t + 0.49 (sin c1 t + sin c2 t)))^0.1 with t = log|x| / 0.1, which is
// x exp(0.049 (sin c1 t + sin c2 t)): one pow() less, same value to a few ulp.
inline double t_osz(double x) {
  if (x > 0.0) {
    const double t = std::log(x) / 0.1;
    return x * std::exp(0.049 * (std::sin(t) + std::sin(0.79 * t)));
  }
  if (x < 0.0) {
    const double t = std::log(-x) / 0.1;
    return x * std::exp(0.049 * (std::sin(0.55 * t) + std::sin(0.31 * t)));
  }
  return 0.0;
}

// T_asy^beta, coordinate i: coefficient[i] = beta i / (D - 1).
inline double t_asy(double x, double coefficient) {
  return x > 0.0 ? std::pow(x, 1.0 + coefficient * std::sqrt(x)) : x;
}

// f_pen of RR-6829: sum of squared excess outside [-5, 5].
inline double boundary_penalty(const double* x, int d) {
  double penalty = 0.0;
  for (int i = 0; i < d; ++i) {
    const double excess = std::fabs(x[i]) - 5.0;
    if (excess > 0.0) penalty += excess * excess;
  }
  return penalty;
}

// y = A x, A row-major d x d (each row a contiguous dot product).
inline void mat_vec(const double* a, const double* x, double* y, int d) {
  for (int i = 0; i < d; ++i) {
    const double* row = a + static_cast<std::ptrdiff_t>(i) * d;
    double sum = 0.0;
    for (int j = 0; j < d; ++j) sum += row[j] * x[j];
    y[i] = sum;
  }
}

inline double rastrigin_core(const double* z, int d) {
  double cosines = 0.0, squares = 0.0;
  for (int i = 0; i < d; ++i) {
    cosines += std::cos(kTwoPi * z[i]);
    squares += z[i] * z[i];
  }
  return 10.0 * (static_cast<double>(d) - cosines) + squares;
}

inline double rosenbrock_core(const double* z, int d) {
  double s1 = 0.0, s2 = 0.0;
  for (int i = 0; i + 1 < d; ++i) {
    const double a = z[i] * z[i] - z[i + 1];
    s1 += a * a;
    const double b = z[i] - 1.0;
    s2 += b * b;
  }
  return 100.0 * s1 + s2;
}

// Two work vectors of length d: on the stack up to 64 coordinates, so that
// the standard dimensions evaluate without touching the heap.
class Work {
 public:
  explicit Work(int d) {
    if (d <= kInline) {
      a = inline_a_;
      b = inline_b_;
    } else {
      heap_ = std::make_unique<double[]>(2 * static_cast<std::size_t>(d));
      a = heap_.get();
      b = a + d;
    }
  }
  double* a;
  double* b;

 private:
  static constexpr int kInline = 64;
  double inline_a_[kInline];
  double inline_b_[kInline];
  std::unique_ptr<double[]> heap_;
};

// t_i = i / (D - 1), written as COCO writes it.
inline double ratio(std::size_t i, std::size_t d) {
  return static_cast<double>(i) / (static_cast<double>(d) - 1.0);
}

// R diag(lambda) Q, summed over k in COCO's order.
std::vector<double> r_lambda_q(const std::vector<double>& r, const std::vector<double>& lambda,
                               const std::vector<double>& q, std::size_t d) {
  std::vector<double> m(d * d, 0.0);
  for (std::size_t i = 0; i < d; ++i)
    for (std::size_t j = 0; j < d; ++j) {
      double sum = 0.0;
      for (std::size_t k = 0; k < d; ++k) sum += r[i * d + k] * lambda[k] * q[k * d + j];
      m[i * d + j] = sum;
    }
  return m;
}

std::vector<double> powers(double base, std::size_t d) {
  std::vector<double> out(d);
  for (std::size_t i = 0; i < d; ++i) out[i] = std::pow(base, ratio(i, d));
  return out;
}

std::vector<double> asymmetry(double beta, std::size_t d) {
  std::vector<double> out(d);
  for (std::size_t i = 0; i < d; ++i)
    out[i] = (beta * static_cast<double>(i)) / (static_cast<double>(d) - 1.0);
  return out;
}

// Indices sorted by their random value (COCO sorts {value, index} pairs).
std::vector<std::size_t> argsort(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  return order;
}

}  // namespace

BbobProblem::BbobProblem(int function, long instance, long dimension)
    : function_(function), instance_(instance), d_(0), fopt_(0.0) {
  if (function < 1 || function > 24)
    throw ConfigError("bbob.function = " + std::to_string(function) + " is out of range [1, 24]");
  if (instance < 1 || instance > kMaxInstance)
    throw ConfigError("bbob.instance = " + std::to_string(instance) + " is out of range [1, " +
                      std::to_string(kMaxInstance) + "]");
  if (dimension < 2 || dimension > kMaxDimension)
    throw ConfigError("bbob.dimension = " + std::to_string(dimension) + " is out of range [2, " +
                      std::to_string(kMaxDimension) + "]");
  d_ = static_cast<int>(dimension);
  bounds_ = {Vector::Constant(d_, -5.0), Vector::Constant(d_, 5.0)};
  setup();
}

std::string BbobProblem::name() const {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "bbob_f%03d_i%02ld_d%02d", function_, instance_, d_);
  return buffer;
}

void BbobProblem::setup() {
  const std::size_t d = static_cast<std::size_t>(d_);
  const int f = function_;
  const std::int64_t inst = instance_;
  std::int64_t seed = f + 10000 * inst;
  if (f == 4) seed = 3 + 10000 * inst;
  if (f == 18) seed = 17 + 10000 * inst;
  fopt_ = legacy_fopt(f, instance_);

  std::vector<double> xopt = legacy_xopt(seed, d);
  auto rotation_r = [&] { return legacy_rotation(seed + 1000000, d); };
  auto rotation_q = [&] { return legacy_rotation(seed, d); };
  auto set_reported = [&](const std::vector<double>& v) {
    xopt_ = Eigen::Map<const Vector>(v.data(), d_);
  };

  switch (f) {
    case 1: break;
    case 2:
    case 10:
      w_ = powers(1e6, d);
      if (f == 10) r_ = rotation_r();
      break;
    case 3:
      for (std::size_t i = 0; i < d; ++i)
        w_.push_back(std::pow(10.0, 0.5 * static_cast<double>(i) / (static_cast<double>(d) - 1.0)));
      w2_ = asymmetry(0.2, d);
      break;
    case 4:
      for (std::size_t i = 0; i < d; i += 2) xopt[i] = std::fabs(xopt[i]);
      w_ = powers(std::sqrt(10.0), d);
      break;
    case 5: {
      const std::vector<double> slope = powers(std::sqrt(100.0), d);
      std::vector<double> corner(d);
      for (std::size_t i = 0; i < d; ++i) {
        w_.push_back(xopt[i] > 0.0 ? slope[i] : -slope[i]);
        corner[i] = xopt[i] < 0.0 ? -5.0 : 5.0;
      }
      sign_ = corner;
      set_reported(corner);
      break;
    }
    case 6:
    case 13:
      r_ = r_lambda_q(rotation_r(), powers(std::sqrt(10.0), d), rotation_q(), d);
      sign_ = xopt;
      break;
    case 7: {
      const std::vector<double> q = rotation_q();
      m_.resize(d * d);
      for (std::size_t i = 0; i < d; ++i) {
        const double c =
            std::sqrt(std::pow(100.0 / 10.0, static_cast<double>(i) / static_cast<double>(d - 1)));
        for (std::size_t j = 0; j < d; ++j) m_[i * d + j] = c * q[i * d + j];
      }
      r_ = rotation_r();
      w_ = powers(100.0, d);
      break;
    }
    case 8:
      for (double& v : xopt) v *= 0.75;
      c1_ = std::max(1.0, std::sqrt(static_cast<double>(d)) / 8.0);
      break;
    case 9:
    case 19: {
      const std::vector<double> q = rotation_q();
      c1_ = std::max(1.0, std::sqrt(static_cast<double>(d)) / 8.0);
      r_.resize(d * d);
      for (std::size_t i = 0; i < d * d; ++i) r_[i] = c1_ * q[i];
      std::vector<double> best(d);
      for (std::size_t j = 0; j < d; ++j) {
        double column_sum = 0.0;
        for (std::size_t i = 0; i < d; ++i) column_sum += q[i * d + j];
        best[j] = column_sum / (2.0 * c1_);
      }
      set_reported(best);
      break;
    }
    case 11: r_ = rotation_r(); break;
    case 12:
      xopt = legacy_xopt(seed + 1000000, d);
      r_ = rotation_r();
      w2_ = asymmetry(0.5, d);
      break;
    case 14:
      r_ = rotation_r();
      for (std::size_t i = 0; i < d; ++i)
        w_.push_back(2.0 + (4.0 * static_cast<double>(i)) / (static_cast<double>(d) - 1.0));
      break;
    case 15:
      r_ = rotation_r();
      m_ = r_lambda_q(r_, powers(std::sqrt(10.0), d), rotation_q(), d);
      w2_ = asymmetry(0.2, d);
      break;
    case 16: {
      r_ = rotation_r();
      m_ = r_lambda_q(r_, powers(1.0 / std::sqrt(100.0), d), rotation_q(), d);
      // a_k = 0.5^k, b_k = 3^k, k = 0..11; f0 = sum a_k cos(pi b_k).
      c1_ = 0.0;
      for (int k = 0; k < 12; ++k) {
        w_.push_back(std::pow(0.5, static_cast<double>(k)));
        w2_.push_back(std::pow(3.0, static_cast<double>(k)));
        c1_ += w_.back() * std::cos(kTwoPi * w2_.back() * 0.5);
      }
      c2_ = 10.0 / static_cast<double>(d);
      break;
    }
    case 17:
    case 18: {
      r_ = rotation_r();
      const std::vector<double> q = rotation_q();
      const double condition = f == 17 ? 10.0 : 1000.0;
      m_.resize(d * d);
      for (std::size_t i = 0; i < d; ++i) {
        const double scale = std::pow(std::sqrt(condition), ratio(i, d));
        for (std::size_t j = 0; j < d; ++j) m_[i * d + j] = q[i * d + j] * scale;
      }
      w2_ = asymmetry(0.5, d);
      break;
    }
    case 20: {
      const std::vector<double> u = legacy_uniform(d, seed);
      std::vector<double> best(d);
      for (std::size_t i = 0; i < d; ++i) {
        const double s = u[i] - 0.5 < 0.0 ? -1.0 : 1.0;
        sign_.push_back(s);
        shift_.push_back(2.0 * std::fabs(s * 0.5 * 4.2096874637));  // 2 |x_opt| of the formula
        best[i] = s * 0.5 * 4.2096874633;
      }
      w_ = powers(std::sqrt(10.0), d);
      set_reported(best);
      break;
    }
    case 21:
    case 22: {
      const std::size_t peaks = f == 21 ? 101 : 21;
      const double b = f == 21 ? 10.0 : 9.8, c = f == 21 ? 5.0 : 4.9;
      const double max_condition = 1000.0;
      const double global_condition = f == 21 ? std::sqrt(1000.0) : 1000.0;
      r_ = rotation_q();
      const std::vector<std::size_t> order = argsort(legacy_uniform(peaks - 1, seed));
      std::vector<double> condition(peaks);
      condition[0] = global_condition;
      peak_height_.assign(peaks, 10.0);
      for (std::size_t i = 1; i < peaks; ++i) {
        condition[i] = std::pow(max_condition,
                                static_cast<double>(order[i - 1]) / static_cast<double>(peaks - 2));
        peak_height_[i] =
            static_cast<double>(i - 1) / static_cast<double>(peaks - 2) * (9.1 - 1.1) + 1.1;
      }
      peak_scale_.resize(peaks * d);
      for (std::size_t p = 0; p < peaks; ++p) {
        const std::vector<std::size_t> perm =
            argsort(legacy_uniform(d, seed + 1000 * static_cast<std::int64_t>(p)));
        for (std::size_t j = 0; j < d; ++j)
          peak_scale_[p * d + j] = std::pow(
              condition[p], static_cast<double>(perm[j]) / static_cast<double>(d - 1) - 0.5);
      }
      const std::vector<double> u = legacy_uniform(d * peaks, seed);
      std::vector<double> best(d);
      peak_centre_.assign(peaks * d, 0.0);
      for (std::size_t i = 0; i < d; ++i) {
        best[i] = 0.8 * (b * u[i] - c);
        for (std::size_t p = 0; p < peaks; ++p) {
          double sum = 0.0;
          for (std::size_t k = 0; k < d; ++k) sum += r_[i * d + k] * (b * u[p * d + k] - c);
          if (p == 0) sum *= 0.8;
          peak_centre_[p * d + i] = sum;
        }
      }
      set_reported(best);
      c1_ = -0.5 / static_cast<double>(d);
      for (double h : peak_height_) peak_log_height_.push_back(std::log(h));
      break;
    }
    case 23:
      m_ = r_lambda_q(rotation_r(), powers(std::sqrt(100.0), d), rotation_q(), d);
      c1_ = 10.0 / std::pow(static_cast<double>(d), 1.2);
      c2_ = 10.0 / static_cast<double>(d) / static_cast<double>(d);
      break;
    case 24: {
      const std::vector<double> g = legacy_gauss(d, seed);
      std::vector<double> best(d);
      std::vector<double> lambda(d);
      for (std::size_t i = 0; i < d; ++i) {
        best[i] = g[i] < 0.0 ? -0.5 * 2.5 : 0.5 * 2.5;
        sign_.push_back(g[i] < 0.0 ? -1.0 : 1.0);
        lambda[i] = std::pow(std::sqrt(100.0), static_cast<double>(i) / static_cast<double>(d - 1));
      }
      // z = R Lambda^100 Q (x_hat - mu0): one combined matrix.
      m_ = r_lambda_q(rotation_r(), lambda, rotation_q(), d);
      c1_ = 1.0 - 0.5 / (std::sqrt(static_cast<double>(d + 20)) - 4.1);  // s
      c2_ = -std::sqrt((2.5 * 2.5 - 1.0) / c1_);                         // mu1
      set_reported(best);
      break;
    }
    default: break;
  }
  if (shift_.empty() && f != 5 && f != 9 && f != 19 && f != 21 && f != 22 && f != 24) shift_ = xopt;
  if (xopt_.size() == 0) set_reported(xopt);
}

double BbobProblem::evaluate(const VectorRef& x) const {
  if (x.size() != d_)
    throw ConfigError("bbob: point has " + std::to_string(x.size()) + " coordinates, expected " +
                      std::to_string(d_));
  // Eigen::Ref<const VectorXd> has unit inner stride: data() is contiguous.
  return value(x.data());
}

// GCC 12 reports work.a[0] / work.b[0] as "may be used uninitialized" in
// the cases below where mat_vec or a loop over i < d has just written them
// (d >= 2, checked by the constructor): a false positive of its -Wmaybe-uninitialized
// analysis through the Work indirection, seen in builds below AVX-512 (the
// AVX-512 build turns the warning off for its own GCC 12 false positives,
// CMakeLists.txt). Silenced for this function only.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
double BbobProblem::value(const double* x) const {
  const int d = d_;
  const double* shift = shift_.data();
  Work work(d);
  double* a = work.a;
  double* b = work.b;
  switch (function_) {
    case 1: {  // sphere
      double sum = 0.0;
      for (int i = 0; i < d; ++i) {
        const double z = x[i] - shift[i];
        sum += z * z;
      }
      return sum + fopt_;
    }
    case 2: {  // separable ellipsoid
      double sum = 0.0;
      for (int i = 0; i < d; ++i) {
        const double z = t_osz(x[i] - shift[i]);
        sum += w_[static_cast<std::size_t>(i)] * z * z;
      }
      return sum + fopt_;
    }
    case 3: {  // Rastrigin
      for (int i = 0; i < d; ++i) {
        const auto k = static_cast<std::size_t>(i);
        a[i] = w_[k] * t_asy(t_osz(x[i] - shift[i]), w2_[k]);
      }
      return rastrigin_core(a, d) + fopt_;
    }
    case 4: {  // Bueche-Rastrigin
      for (int i = 0; i < d; ++i) {
        const double z = t_osz(x[i] - shift[i]);
        double factor = w_[static_cast<std::size_t>(i)];
        if (z > 0.0 && i % 2 == 0) factor *= 10.0;
        a[i] = factor * z;
      }
      return rastrigin_core(a, d) + fopt_ + 100.0 * boundary_penalty(x, d);
    }
    case 5: {  // linear slope
      double sum = 0.0;
      for (int i = 0; i < d; ++i) {
        // Outside the box, beyond the optimum corner, z_i is the corner itself.
        const auto k = static_cast<std::size_t>(i);
        const double s = w_[k];
        const double z = sign_[k] * x[i] < 25.0 ? x[i] : sign_[k];
        sum += 5.0 * std::fabs(s) - s * z;
      }
      return sum + fopt_;
    }
    case 6: {  // attractive sector
      for (int i = 0; i < d; ++i) a[i] = x[i] - shift[i];
      mat_vec(r_.data(), a, b, d);
      double sum = 0.0;
      for (int i = 0; i < d; ++i)
        sum += sign_[static_cast<std::size_t>(i)] * b[i] > 0.0 ? 1e4 * b[i] * b[i] : b[i] * b[i];
      return std::pow(t_osz(sum), 0.9) + fopt_;
    }
    case 7: {  // step ellipsoid
      const double penalty = boundary_penalty(x, d);
      for (int i = 0; i < d; ++i) a[i] = x[i] - shift[i];
      mat_vec(m_.data(), a, b, d);
      const double z1 = b[0];
      for (int i = 0; i < d; ++i)
        b[i] =
            std::fabs(b[i]) > 0.5 ? std::floor(b[i] + 0.5) : std::floor(10.0 * b[i] + 0.5) / 10.0;
      mat_vec(r_.data(), b, a, d);
      double sum = 0.0;
      for (int i = 0; i < d; ++i) sum += w_[static_cast<std::size_t>(i)] * a[i] * a[i];
      const double floor_value = std::fabs(z1) * 1.0e-4;
      return 0.1 * (floor_value >= sum ? floor_value : sum) + penalty + fopt_;
    }
    case 8: {  // Rosenbrock
      for (int i = 0; i < d; ++i) a[i] = c1_ * (x[i] - shift[i]) + 1.0;
      return rosenbrock_core(a, d) + fopt_;
    }
    case 9: {  // rotated Rosenbrock
      mat_vec(r_.data(), x, a, d);
      for (int i = 0; i < d; ++i) a[i] += 0.5;
      return rosenbrock_core(a, d) + fopt_;
    }
    case 10: {  // ellipsoid
      for (int i = 0; i < d; ++i) a[i] = x[i] - shift[i];
      mat_vec(r_.data(), a, b, d);
      double sum = 0.0;
      for (int i = 0; i < d; ++i) {
        const double z = t_osz(b[i]);
        sum += w_[static_cast<std::size_t>(i)] * z * z;
      }
      return sum + fopt_;
    }
    case 11: {  // discus
      for (int i = 0; i < d; ++i) a[i] = x[i] - shift[i];
      mat_vec(r_.data(), a, b, d);
      const double z0 = t_osz(b[0]);
      double sum = 1.0e6 * z0 * z0;
      for (int i = 1; i < d; ++i) {
        const double z = t_osz(b[i]);
        sum += z * z;
      }
      return sum + fopt_;
    }
    case 12: {  // bent cigar
      for (int i = 0; i < d; ++i) a[i] = x[i] - shift[i];
      mat_vec(r_.data(), a, b, d);
      for (int i = 0; i < d; ++i) b[i] = t_asy(b[i], w2_[static_cast<std::size_t>(i)]);
      mat_vec(r_.data(), b, a, d);
      double sum = a[0] * a[0];
      for (int i = 1; i < d; ++i) sum += 1.0e6 * a[i] * a[i];
      return sum + fopt_;
    }
    case 13: {  // sharp ridge
      for (int i = 0; i < d; ++i) a[i] = x[i] - shift[i];
      mat_vec(r_.data(), a, b, d);
      double sum = 0.0;
      for (int i = 1; i < d; ++i) sum += b[i] * b[i];
      return 100.0 * std::sqrt(sum) + b[0] * b[0] + fopt_;
    }
    case 14: {  // different powers
      for (int i = 0; i < d; ++i) a[i] = x[i] - shift[i];
      mat_vec(r_.data(), a, b, d);
      double sum = 0.0;
      for (int i = 0; i < d; ++i) sum += std::pow(std::fabs(b[i]), w_[static_cast<std::size_t>(i)]);
      return std::sqrt(sum) + fopt_;
    }
    case 15: {  // rotated Rastrigin
      for (int i = 0; i < d; ++i) a[i] = x[i] - shift[i];
      mat_vec(r_.data(), a, b, d);
      for (int i = 0; i < d; ++i) b[i] = t_asy(t_osz(b[i]), w2_[static_cast<std::size_t>(i)]);
      mat_vec(m_.data(), b, a, d);
      return rastrigin_core(a, d) + fopt_;
    }
    case 16: {  // Weierstrass
      const double penalty = boundary_penalty(x, d);
      for (int i = 0; i < d; ++i) a[i] = x[i] - shift[i];
      mat_vec(r_.data(), a, b, d);
      for (int i = 0; i < d; ++i) b[i] = t_osz(b[i]);
      mat_vec(m_.data(), b, a, d);
      double sum = 0.0;
      for (int i = 0; i < d; ++i)
        for (std::size_t k = 0; k < 12; ++k)
          sum += std::cos(kTwoPi * (a[i] + 0.5) * w2_[k]) * w_[k];
      const double base = sum / static_cast<double>(d) - c1_;
      return 10.0 * std::pow(base, 3.0) + fopt_ + c2_ * penalty;
    }
    case 17:
    case 18: {  // Schaffers F7, condition 10 / 1000
      const double penalty = boundary_penalty(x, d);
      for (int i = 0; i < d; ++i) a[i] = x[i] - shift[i];
      mat_vec(r_.data(), a, b, d);
      for (int i = 0; i < d; ++i) b[i] = t_asy(b[i], w2_[static_cast<std::size_t>(i)]);
      mat_vec(m_.data(), b, a, d);
      double sum = 0.0;
      for (int i = 0; i + 1 < d; ++i) {
        const double s = a[i] * a[i] + a[i + 1] * a[i + 1];
        const double wave = std::sin(50.0 * std::pow(s, 0.1));
        sum += std::pow(s, 0.25) * (1.0 + wave * wave);
      }
      const double mean = sum / (static_cast<double>(d) - 1.0);
      return mean * mean + fopt_ + 10.0 * penalty;
    }
    case 19: {  // composite Griewank-Rosenbrock F8F2
      mat_vec(r_.data(), x, a, d);
      double sum = 0.0;
      for (int i = 0; i < d; ++i) a[i] += 0.5;
      for (int i = 0; i + 1 < d; ++i) {
        const double c1 = a[i] * a[i] - a[i + 1];
        const double c2 = 1.0 - a[i];
        const double s = 100.0 * c1 * c1 + c2 * c2;
        sum += s / 4000.0 - std::cos(s);
      }
      return 10.0 + 10.0 * sum / static_cast<double>(d - 1) + fopt_;
    }
    case 20: {  // Schwefel x sin(sqrt|x|)
      for (int i = 0; i < d; ++i) a[i] = 2.0 * (sign_[static_cast<std::size_t>(i)] * x[i]);
      b[0] = a[0];
      for (int i = 1; i < d; ++i) b[i] = a[i] + 0.25 * (a[i - 1] - shift[i - 1]);
      double penalty = 0.0, sum = 0.0;
      for (int i = 0; i < d; ++i) {
        const double z = 100.0 * (w_[static_cast<std::size_t>(i)] * (b[i] - shift[i]) + shift[i]);
        const double excess = std::fabs(z) - 500.0;
        if (excess > 0.0) penalty += excess * excess;
        sum += z * std::sin(std::sqrt(std::fabs(z)));
      }
      return 0.01 * (penalty + 418.9828872724339 - sum / static_cast<double>(d)) + fopt_;
    }
    case 21:
    case 22: {  // Gallagher's Gaussian peaks, 101 / 21
      const double penalty = boundary_penalty(x, d);
      mat_vec(r_.data(), x, a, d);
      const std::size_t peaks = peak_height_.size();
      const auto du = static_cast<std::size_t>(d);
      // max_p h_p exp(-distance_p / (2D)): a peak whose log value
      // log h_p - distance_p / (2D) is below the best one found so far (by
      // more than 1e-9, far above rounding) cannot win, so its exp() is
      // skipped; the others are computed as in the full loop.
      double best = 0.0, log_best = -std::numeric_limits<double>::infinity();
      for (std::size_t p = 0; p < peaks; ++p) {
        const double* scale = peak_scale_.data() + p * du;
        const double* centre = peak_centre_.data() + p * du;
        double distance = 0.0;
        for (int j = 0; j < d; ++j) {
          const double delta = a[j] - centre[j];
          distance += scale[j] * delta * delta;
        }
        const double log_height = peak_log_height_[p] + c1_ * distance;
        if (log_height < log_best - 1e-9) continue;
        const double height = peak_height_[p] * std::exp(c1_ * distance);
        if (height > best) {
          best = height;
          log_best = log_height;
        }
      }
      const double g = t_osz(10.0 - best);
      return g * g + penalty + fopt_;
    }
    case 23: {  // Katsuura
      const double penalty = boundary_penalty(x, d);
      for (int i = 0; i < d; ++i) a[i] = x[i] - shift[i];
      mat_vec(m_.data(), a, b, d);
      double product = 1.0;
      for (int i = 0; i < d; ++i) {
        double sum = 0.0;
        for (int j = 1; j < 33; ++j) {
          const double scale = std::ldexp(1.0, j);  // 2^j, exact
          const double t = scale * b[i];
          sum += std::fabs(t - std::floor(t + 0.5)) / scale;
        }
        product *= 1.0 + (static_cast<double>(i) + 1.0) * sum;
      }
      return c2_ * (-1.0 + std::pow(product, c1_)) + fopt_ + penalty;
    }
    case 24: {  // Lunacek bi-Rastrigin
      const double penalty = boundary_penalty(x, d);
      const double mu0 = 2.5, s = c1_, mu1 = c2_;
      double sum0 = 0.0, sum1 = 0.0;
      for (int i = 0; i < d; ++i) {
        double xh = 2.0 * x[i];
        if (sign_[static_cast<std::size_t>(i)] < 0.0) xh *= -1.0;
        a[i] = xh - mu0;
        sum0 += a[i] * a[i];
        sum1 += (xh - mu1) * (xh - mu1);
      }
      mat_vec(m_.data(), a, b, d);
      double cosines = 0.0;
      for (int i = 0; i < d; ++i) cosines += std::cos(kTwoPi * b[i]);
      const double second = 1.0 * static_cast<double>(d) + s * sum1;
      return (sum0 <= second ? sum0 : second) + 10.0 * (static_cast<double>(d) - cosines) +
             1e4 * penalty + fopt_;
    }
    default: return 0.0;
  }
}
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic pop
#endif

RegistryEntry<Problem> bbob_registry_entry() {
  return parsed_entry<Problem>(
      "bbob",
      "COCO's 24 noiseless BBOB functions, instances as in COCO's bbob suite (Hansen et al. "
      "2009, INRIA RR-6829)",
      {ParameterSpec::integer("function", 1, 1, 24, "BBOB function number f1..f24"),
       ParameterSpec::integer("instance", 1, 1, kMaxInstance,
                              "instance (seeds x_opt, f_opt and rotations as COCO does)"),
       ParameterSpec::integer("dimension", 10, 2, kMaxDimension,
                              "number of variables D (COCO's standard: 2, 3, 5, 10, 20, 40)")},
      [](const Parameters& p) -> std::unique_ptr<Problem> {
        return std::make_unique<BbobProblem>(static_cast<int>(p.integer("function")),
                                             p.integer("instance"), p.integer("dimension"));
      });
}

}  // namespace optbench::bbob
