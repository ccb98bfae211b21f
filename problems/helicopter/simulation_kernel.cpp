// Why this formulation (DEFINITION.md section 5; the fitness is the hot path): with the
// reference constant over the experiment, the exact ZOH recursion
// x[k+1] = Phi x[k] + Gamma r has the solution x[k] = x_ss + Phi^k (x[0] - x_ss)
// with x_ss = -A^-1 B r (the ZOH steady state equals the continuous one, since
// Gamma = A^-1 (Phi - I) B). Splitting k = b s + j (block s, offset j = 1..b):
//   p[k] - x_ss,p = (rows p of Phi^j) * (Phi^{b s} e0),   e0 = -x_ss,
// so the positions of all three experiments over all 2000 samples are ONE
// product of the stacked rows [C_p Phi^1; ...; C_p Phi^b] (3b x 20) with the
// block start states [Phi^{bs} e0]_s (20 x 3*2000/b). The effort is a
// quadratic form per block: sum_j |d + C_d Phi^j s|^2 =
//   b |d|^2 + 2 d' (sum_j C_d Phi^j) s + s' (sum_j Phi^j' C_d' C_d Phi^j) s.
#include "simulation_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <immintrin.h>
#include <Eigen/Dense>

#include "../../control/kernels.hpp"
#include "../../control/small_gemm.hpp"

namespace optbench::heli {

namespace {
using M20 = Eigen::Matrix<double, 20, 20>;
using M20x3 = Eigen::Matrix<double, 20, 3>;
using M7x20 = Eigen::Matrix<double, 7, 20>;
using M4x20 = Eigen::Matrix<double, 4, 20>;
constexpr int n = 20;
constexpr int b = step_block;
constexpr int position_row = 11;
constexpr int integrator_row = 17;
constexpr int max_blocks = 2000 / b;

static_assert(b >= 1 && b < 256, "TransitionPowers holds Phi^(2^0..2^7)");
static_assert(max_blocks <= (1 << 10), "BlockPowers holds Phi^(b 2^0..b 2^9)");

// sum over blocks s, experiments e and stacked rows r of
//   (b s + j_r) |offset_{e,r} - (M S)_{r, 3s+e}|,
// M = stacked rows (3b x 20, column-major), S = block start states (20 x 3
// blocks). The one large product of the fitness, fused with its reduction so
// the 3b x 3 x blocks positions are never stored.
template <class Body>
inline double itae_sum_body(const double* m, const double* starts, const double* offsets,
                            const double* samples_in_block, int blocks, Body&& column_sum) {
  double total = 0.0;
  for (int s = 0; s < blocks; ++s) {
    double plain = 0.0, weighted = 0.0;
    for (int e = 0; e < 3; ++e)
      column_sum(m, starts + (3 * s + e) * n, offsets + e * 3 * b, samples_in_block, plain,
                 weighted);
    total += static_cast<double>(s) * b * plain + weighted;
  }
  return total;
}

double itae_sum_generic(const double* m, const double* starts, const double* offsets,
                        const double* samples_in_block, int blocks) {
  return itae_sum_body(m, starts, offsets, samples_in_block, blocks,
                       [](const double* mm, const double* col, const double* off,
                          const double* sample, double& plain, double& weighted) {
                         double acc[3 * b] = {};
                         for (int q = 0; q < n; ++q)
                           for (int r = 0; r < 3 * b; ++r) acc[r] += mm[q * 3 * b + r] * col[q];
                         for (int r = 0; r < 3 * b; ++r) {
                           const double err = std::abs(off[r] - acc[r]);
                           plain += err;
                           weighted += sample[r] * err;
                         }
                       });
}

// The same with AVX2 + FMA, chosen at run time from the processor: the whole
// build has one instruction-set level (cmake/simd.cmake), which may be below
// the processor's (a portable OPTBENCH_SIMD=NONE build has neither). Only
// intrinsics here, no Eigen code, so the target attribute gives no inline
// template a second definition. 5 accumulators of 4 rows each over
// the 20 states, one broadcast of the start state per state.
__attribute__((target("avx2,fma"))) double itae_sum_avx2(const double* m, const double* starts,
                                                         const double* offsets,
                                                         const double* samples_in_block,
                                                         int blocks) {
  static_assert((3 * b) % 20 == 0, "row chunks of 20");
  const __m256d abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
  double total = 0.0;
  for (int s = 0; s < blocks; ++s) {
    __m256d plain = _mm256_setzero_pd(), weighted = _mm256_setzero_pd();
    for (int e = 0; e < 3; ++e) {
      const double* col = starts + (3 * s + e) * n;
      const double* off = offsets + e * 3 * b;
      for (int chunk = 0; chunk < 3 * b; chunk += 20) {
        __m256d a0 = _mm256_setzero_pd(), a1 = a0, a2 = a0, a3 = a0, a4 = a0;
        for (int q = 0; q < n; ++q) {
          const __m256d x = _mm256_broadcast_sd(col + q);
          const double* mq = m + q * 3 * b + chunk;
          a0 = _mm256_fmadd_pd(_mm256_loadu_pd(mq), x, a0);
          a1 = _mm256_fmadd_pd(_mm256_loadu_pd(mq + 4), x, a1);
          a2 = _mm256_fmadd_pd(_mm256_loadu_pd(mq + 8), x, a2);
          a3 = _mm256_fmadd_pd(_mm256_loadu_pd(mq + 12), x, a3);
          a4 = _mm256_fmadd_pd(_mm256_loadu_pd(mq + 16), x, a4);
        }
        const __m256d acc[5] = {a0, a1, a2, a3, a4};
        for (int v = 0; v < 5; ++v) {
          const int r = chunk + 4 * v;
          const __m256d err =
              _mm256_and_pd(_mm256_sub_pd(_mm256_loadu_pd(off + r), acc[v]), abs_mask);
          plain = _mm256_add_pd(plain, err);
          weighted = _mm256_fmadd_pd(_mm256_loadu_pd(samples_in_block + r), err, weighted);
        }
      }
    }
    alignas(32) double p4[4], w4[4];
    _mm256_store_pd(p4, plain);
    _mm256_store_pd(w4, weighted);
    total += static_cast<double>(s) * b * ((p4[0] + p4[1]) + (p4[2] + p4[3])) +
             ((w4[0] + w4[1]) + (w4[2] + w4[3]));
  }
  return total;
}

// The same with AVX-512: the 3b = 120 stacked rows of one start column fit
// in 15 zmm accumulators, so each start state is read once per column.
// GCC 12's own _mm512_reduce_add_pd (its `__Y = __Y` idiom in
// avx512fintrin.h) trips -Wmaybe-uninitialized, a false positive fixed in
// GCC 13; the top-level CMakeLists silences it for AVX-512 builds, and this
// function is the one use of it in the portable and AVX2 builds.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
__attribute__((target("avx512f"))) double itae_sum_avx512(const double* m, const double* starts,
                                                          const double* offsets,
                                                          const double* samples_in_block,
                                                          int blocks) {
  constexpr int vectors = 3 * b / 8;
  static_assert((3 * b) % 8 == 0 && vectors <= 24, "rows in whole zmm registers");
  double total = 0.0;
  for (int s = 0; s < blocks; ++s) {
    __m512d plain = _mm512_setzero_pd(), weighted = _mm512_setzero_pd();
    for (int e = 0; e < 3; ++e) {
      const double* col = starts + (3 * s + e) * n;
      const double* off = offsets + e * 3 * b;
      __m512d acc[vectors];
      for (int v = 0; v < vectors; ++v) acc[v] = _mm512_setzero_pd();
      for (int q = 0; q < n; ++q) {
        const __m512d x = _mm512_set1_pd(col[q]);
        const double* mq = m + q * 3 * b;
        for (int v = 0; v < vectors; ++v)
          acc[v] = _mm512_fmadd_pd(_mm512_loadu_pd(mq + 8 * v), x, acc[v]);
      }
      for (int v = 0; v < vectors; ++v) {
        const __m512d err = _mm512_abs_pd(_mm512_sub_pd(_mm512_loadu_pd(off + 8 * v), acc[v]));
        plain = _mm512_add_pd(plain, err);
        weighted = _mm512_fmadd_pd(_mm512_loadu_pd(samples_in_block + 8 * v), err, weighted);
      }
    }
    total +=
        static_cast<double>(s) * b * _mm512_reduce_add_pd(plain) + _mm512_reduce_add_pd(weighted);
  }
  return total;
}
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic pop
#endif

enum class ItaeKernel { generic, avx2, avx512 };
ItaeKernel best_itae_kernel() {
  if (__builtin_cpu_supports("avx512f")) return ItaeKernel::avx512;
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return ItaeKernel::avx2;
  return ItaeKernel::generic;
}
}  // namespace

namespace {

// dst = lhs * rhs for the products below: control::kernels::small_gemm (its
// header says why; inline where the build targets AVX-512, the processor's
// AVX-512 or AVX2 kernel in other builds), Eigen's product on processors
// without either. dst must not overlap lhs or rhs.
template <class Dst, class Lhs, class Rhs>
inline void multiply(Dst&& dst, const Lhs& lhs, const Rhs& rhs) {
  const bool done = control::kernels::small_gemm(
      static_cast<int>(lhs.rows()), static_cast<int>(lhs.cols()), static_cast<int>(rhs.cols()),
      lhs.data(), lhs.outerStride(), rhs.data(), rhs.outerStride(), dst.data(), dst.outerStride());
  if constexpr (!control::kernels::small_gemm_inline) {
    if (!done) dst.noalias() = lhs * rhs;
  }
}

// Phi = exp(A dt), its powers Phi^(2^i) up to 2^top <= b, and Phi^b.
struct TransitionPowers {
  M20 phi;
  M20 of_two[8];
  int top = 0;
  M20 block;
};

void transition_powers(const M20& a_closed, double dt, TransitionPowers& out) {
  out.phi = control::kernels::expm<20>(a_closed * dt);
  out.of_two[0] = out.phi;
  out.top = 0;
  while ((2 << out.top) <= b) {
    multiply(out.of_two[out.top + 1], out.of_two[out.top], out.of_two[out.top]);
    ++out.top;
  }
  out.block = out.of_two[out.top];
  for (int i = out.top - 1, rest = b - (1 << out.top); i >= 0; --i)
    if (rest & (1 << i)) {
      M20 product;
      multiply(product, out.block, out.of_two[i]);
      out.block = product;
    }
}

// Phi^(b 2^k), k < count, each the square of the one before.
struct BlockPowers {
  M20 power[10];
  int count = 0;
  void start(const M20& phi_block) {
    power[0] = phi_block;
    count = 1;
  }
  void square_last() {
    multiply(power[count], power[count - 1], power[count - 1]);
    ++count;
  }
};

// Stability certificate: rho(Phi) <= ||Phi^m||^(1/m) in any norm, so
// ||Phi^m||_1 < exp(-margin dt m) proves rho(Phi) < exp(-margin dt), i.e.
// every eigenvalue of A has real part below -margin (Phi = exp(A dt)).
// Tried at m = b, 2b, 4b, ..., 512b, a horizon of 512 b dt (204.8 s at the
// fitness's b = 40, dt = 0.01): nine squarings at most, much cheaper than
// the eigenvalues, and long enough for the large transients of most stable
// random designs to die out (at 64b, 70 % of them fell back to the
// eigenvalues); a factor 1/2 keeps rounding in the powers far from
// deciding. A loop with slow modes or a large transient is not certified,
// and the caller then decides from the rightmost eigenvalues. A power whose
// norm has grown past 1e4 stops the attempt early: such a loop is almost
// always unstable, and the eigenvalues decide either way. squares keeps
// the powers tried, Phi^(b 2^k) for k < count: the block starts use them,
// and the search for the rightmost eigenvalues goes on from the last.
bool certify_stable(const M20& phi_block, double margin, double dt, BlockPowers& squares) {
  squares.start(phi_block);
  for (int k = 0, m = b; k <= 9; ++k, m *= 2) {
    if (k > 0) squares.square_last();
    const double bound = 0.5 * std::exp(-margin * dt * m);
    const double norm = control::kernels::norm1(squares.power[k]);
    if (norm < bound) return true;
    if (!(norm <= 1e4)) return false;  // growing, or not finite
  }
  return false;
}

// Largest real part of the loop's eigenvalues: from the dominant eigenvalues
// of a power of Phi (control::kernels::rightmost_real_part, which continues
// squaring it), else -- no convergence within 16 more squares, a horizon of
// at least 65536 b dt -- from the Francis QR of all eigenvalues.
double loop_max_real(const M20& a_closed, const M20& phi_power) {
  constexpr int more_squarings = 16;
  if (const auto rightmost =
          control::kernels::rightmost_real_part<20>(a_closed, phi_power, more_squarings))
    return *rightmost;
  return control::kernels::max_real_eigenvalue<20>(a_closed);
}

// Steady states of the three unit steps (A x_ss = -B r, B r = -e_{17+i}),
// the ITAE offsets P_ref - x_ss,p (zero for an integrating loop) and the
// steady-state inputs d = C_d x_ss.
struct SteadyStates {
  M20x3 x_ss;
  Eigen::Matrix3d offset;
  Eigen::Matrix<double, 4, 3> input;
};

// The steady states from the loop's structure, checked: at rest after a
// unit step P_ref = e_i every plant state (velocities, attitudes, rates,
// flapping, yaw), the plant inputs and the inner integrators are zero and
// the position is e_i (DEFINITION.md section 5's loop: p' = [u v w],
// x_p' = p - P_ref, the flapping and rate rows force the attitudes to zero,
// the integrators x_i' = y - r the references). The outer integrators x_p then
// follow from three rows, w' and the phi and theta integrators, in which
// x_p enters through the conversion unit. The candidate is kept when it
// solves A x_ss = e_{17+i} to rounding (||A x_ss - e||_inf <= 64 eps
// ||A||_inf ||x_ss||_inf); any other loop (a model file that breaks the
// structure) gets the general solve. The candidate saves a 20 x 20
// elimination, a chain of 20 dependent steps.
bool structured_steady_states(const M20& a, M20x3& x_ss) {
  constexpr int rows[3] = {2, 14, 15};  // w', x_i,phi', x_i,theta'
  Eigen::Matrix3d m, rhs;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      m(r, c) = a(rows[r], integrator_row + c);
      rhs(r, c) = -a(rows[r], position_row + c);
    }
  const Eigen::PartialPivLU<Eigen::Matrix3d> lu(m);
  if (!(std::abs(lu.determinant()) > 0.0)) return false;
  x_ss.setZero();
  x_ss.middleRows<3>(position_row).setIdentity();
  x_ss.middleRows<3>(integrator_row) = lu.solve(rhs);
  M20x3 residual;
  residual.noalias() = a.lazyProduct(x_ss);
  for (int i = 0; i < 3; ++i) residual(integrator_row + i, i) -= 1.0;
  const double a_norm = a.cwiseAbs().rowwise().sum().maxCoeff();
  const double bound =
      64.0 * std::numeric_limits<double>::epsilon() * a_norm * x_ss.cwiseAbs().maxCoeff();
  return residual.cwiseAbs().maxCoeff() <= bound;
}

void steady_states(const M20& a_closed, const M4x20& c_input, SteadyStates& out) {
  if (!structured_steady_states(a_closed, out.x_ss)) {
    M20x3 unit = M20x3::Zero();
    for (int i = 0; i < 3; ++i) unit(integrator_row + i, i) = 1.0;
    out.x_ss = control::kernels::solve_general<20, 3>(a_closed, unit);
  }
  out.offset = Eigen::Matrix3d::Identity() - out.x_ss.middleRows<3>(position_row);
  out.input.noalias() = c_input * out.x_ss;
}

// Rows T_j = [C_p; C_d] Phi^j for j = 1..b, C_p picking the position
// states, built by doubling: [T_1..T_m] Phi^f = [T_{f+1}..T_{f+m}] once
// T_1..T_f are known (f a power of two, m <= f). Each doubling is one
// product of a tall stack with a power of Phi, not b small products.
using PositionRows = Eigen::Matrix<double, 3 * b, n>;
using InputRows = Eigen::Matrix<double, 4 * b, n>;

void stack_output_rows(const TransitionPowers& powers, const M4x20& c_input,
                       PositionRows& positions, InputRows& inputs) {
  positions.topRows<3>() = powers.phi.middleRows<3>(position_row);
  multiply(inputs.topRows<4>(), c_input, powers.phi);
  for (int filled = 1, i = 0; filled < b; filled *= 2, ++i) {
    const int m = std::min(filled, b - filled);
    multiply(positions.middleRows(3 * filled, 3 * m), positions.topRows(3 * m), powers.of_two[i]);
    multiply(inputs.middleRows(4 * filled, 4 * m), inputs.topRows(4 * m), powers.of_two[i]);
  }
}

// Block start states S_s = Phi^{b s} e0, e0 = -x_ss, one column per (block,
// experiment), by doubling: [S_m .. S_{2m-1}] = Phi^{b m} [S_0 .. S_{m-1}]
// for m = 1, 2, 4, ...: a few wide products with the squares Phi^(b 2^k)
// (the certificate's, completed here where it stopped early) instead of a
// chain of blocks - 1 dependent 20 x 20 by 20 x 3 products.
using BlockStarts = Eigen::Matrix<double, n, 3 * max_blocks>;

void block_starts(BlockPowers& squares, const M20& phi_block, const M20x3& x_ss, int blocks,
                  BlockStarts& starts) {
  if (squares.count == 0) squares.start(phi_block);
  starts.leftCols<3>() = -x_ss;
  for (int filled = 1, k = 0; filled < blocks; filled *= 2, ++k) {
    if (k == squares.count) squares.square_last();
    const int m = std::min(filled, blocks - filled);
    multiply(starts.middleCols(3 * filled, 3 * m), squares.power[k], starts.leftCols(3 * m));
  }
}

// Effort: per block, sum_j |d + C_d Phi^j s|^2 = b |d|^2 + 2 (sum_j C_d Phi^j)' d . s
// + s' G s with the Gram matrix G = sum_j (C_d Phi^j)' (C_d Phi^j).
double effort_sum(const InputRows& inputs, const Eigen::Matrix<double, 4, 3>& d,
                  const BlockStarts& starts, int blocks) {
  M20 input_gram;
  // The processor's symmetric dot-product kernel where it has AVX2 + FMA or
  // AVX-512 (half the multiply-adds of a general product; Eigen's product
  // was 7 % of a stable evaluation in SSE2 and 5 % in AVX-512 builds).
  if (!control::kernels::gram_with(control::kernels::processor_kernels(), 4 * b, n, inputs.data(),
                                   4 * b, input_gram.data(), n))
    input_gram.noalias() = inputs.transpose() * inputs;
  Eigen::Matrix<double, 4, n> input_sum = inputs.topRows<4>();
  for (int j = 1; j < b; ++j) input_sum += inputs.middleRows<4>(4 * j);
  M20x3 linear;  // column e: 2 (sum_j C_d Phi^j)' d_e
  linear.noalias() = 2.0 * input_sum.transpose() * d;
  BlockStarts gram_starts;
  multiply(gram_starts.leftCols(3 * blocks), input_gram, starts.leftCols(3 * blocks));
  double effort = 0.0;
  for (int s = 0; s < blocks; ++s)
    for (int e = 0; e < 3; ++e) {
      const int c = 3 * s + e;
      effort += b * d.col(e).squaredNorm() + linear.col(e).dot(starts.col(c)) +
                starts.col(c).dot(gram_starts.col(c));
    }
  return effort;
}

// sum over blocks, experiments and stacked rows of (b s + j) |P_ref - p|,
// by the fastest ITAE kernel this processor runs.
double itae_weighted_error(const PositionRows& positions, const Eigen::Matrix3d& offset,
                           const BlockStarts& starts, int blocks) {
  // Per-row offsets P_ref - x_ss,p and sample offsets j + 1 of the stacked rows.
  alignas(32) double row_offset[3][3 * b];
  alignas(32) double row_sample[3 * b];
  for (int j = 0; j < b; ++j)
    for (int i = 0; i < 3; ++i) {
      row_sample[3 * j + i] = j + 1;
      for (int e = 0; e < 3; ++e) row_offset[e][3 * j + i] = offset(i, e);
    }
  static const ItaeKernel kernel = best_itae_kernel();
  const auto itae_sum = kernel == ItaeKernel::avx512 ? itae_sum_avx512
                        : kernel == ItaeKernel::avx2 ? itae_sum_avx2
                                                     : itae_sum_generic;
  return itae_sum(positions.data(), starts.data(), &row_offset[0][0], row_sample, blocks);
}

}  // namespace

StepCosts step_costs(const M20& a_closed, const M4x20& c_input, double dt, int samples,
                     std::optional<double> stability_margin, bool report_max_real) {
  const int blocks = samples / b;
  if (samples % b != 0 || blocks > max_blocks || blocks < 1)
    throw std::invalid_argument(
        "step_costs: samples must be a multiple of step_block, at most 2000");
  TransitionPowers powers;
  transition_powers(a_closed, dt, powers);
  StepCosts out;
  BlockPowers squares;
  if (stability_margin) {
    out.certified = certify_stable(powers.block, *stability_margin, dt, squares);
    if (!out.certified || report_max_real)
      out.max_real = loop_max_real(a_closed, squares.power[squares.count - 1]);
    if (!out.certified && !(*out.max_real < -*stability_margin)) {
      out.computed = false;
      return out;
    }
  }
  SteadyStates steady;
  steady_states(a_closed, c_input, steady);
  PositionRows positions;
  InputRows inputs;
  stack_output_rows(powers, c_input, positions, inputs);
  BlockStarts starts;
  block_starts(squares, powers.block, steady.x_ss, blocks, starts);
  out.effort = effort_sum(inputs, steady.input, starts, blocks) * dt;
  out.itae = itae_weighted_error(positions, steady.offset, starts, blocks) * dt * dt;
  return out;
}

}  // namespace optbench::heli
