// The run-time dispatched kernels of dispatch.hpp: AVX-512F and
// AVX2 + FMA versions compiled with target attributes, whatever the build's
// instruction-set level, in an anonymous namespace (internal linkage), and
// only intrinsics and scalar arithmetic inside them (the header says why).
#include "dispatch.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define OPTBENCH_DISPATCH_X86 1
#include <immintrin.h>
#else
#define OPTBENCH_DISPATCH_X86 0
#endif

namespace optbench::control::kernels {

#if OPTBENCH_DISPATCH_X86
namespace {

#define OPTBENCH_AVX512 __attribute__((target("avx512f")))
#define OPTBENCH_AVX2 __attribute__((target("avx2,fma")))

// The AVX-512 builds' inline kernel, the same source (small_gemm_avx512.inc).
namespace dispatched_avx512 {
#define OPTBENCH_KERNEL_TARGET OPTBENCH_AVX512
#include "small_gemm_avx512.inc"
#undef OPTBENCH_KERNEL_TARGET
}  // namespace dispatched_avx512

// The same kernel on ymm registers: up to 12 rows (3 ymm, the last one
// masked) by 4 columns in the 16 registers, each element's sum in the same
// order as the AVX-512 kernel's.
template <int V, int G>
OPTBENCH_AVX2 inline void panel_avx2(const double* a, long lda, const double* b, long ldb,
                                     int depth, double* c, long ldc, __m256i tail) {
  __m256d acc[G][V];
  for (int g = 0; g < G; ++g)
    for (int v = 0; v < V; ++v) acc[g][v] = _mm256_setzero_pd();
  for (int p = 0; p < depth; ++p) {
    const double* column = a + p * lda;
    __m256d av[V];
    for (int v = 0; v < V - 1; ++v) av[v] = _mm256_loadu_pd(column + 4 * v);
    av[V - 1] = _mm256_maskload_pd(column + 4 * (V - 1), tail);
    for (int g = 0; g < G; ++g) {
      const __m256d x = _mm256_broadcast_sd(b + g * ldb + p);
      for (int v = 0; v < V; ++v) acc[g][v] = _mm256_fmadd_pd(av[v], x, acc[g][v]);
    }
  }
  for (int g = 0; g < G; ++g) {
    for (int v = 0; v < V - 1; ++v) _mm256_storeu_pd(c + g * ldc + 4 * v, acc[g][v]);
    _mm256_maskstore_pd(c + g * ldc + 4 * (V - 1), tail, acc[g][V - 1]);
  }
}

template <int V>
OPTBENCH_AVX2 inline void row_panel_avx2(const double* a, long lda, const double* b, long ldb,
                                         int depth, double* c, long ldc, int cols, __m256i tail) {
  int j = 0;
  for (; j + 4 <= cols; j += 4)
    panel_avx2<V, 4>(a, lda, b + j * ldb, ldb, depth, c + j * ldc, ldc, tail);
  switch (cols - j) {
    case 3: panel_avx2<V, 3>(a, lda, b + j * ldb, ldb, depth, c + j * ldc, ldc, tail); break;
    case 2: panel_avx2<V, 2>(a, lda, b + j * ldb, ldb, depth, c + j * ldc, ldc, tail); break;
    case 1: panel_avx2<V, 1>(a, lda, b + j * ldb, ldb, depth, c + j * ldc, ldc, tail); break;
    default: break;
  }
}

OPTBENCH_AVX2 void small_gemm_avx2(int rows, int depth, int cols, const double* a, long lda,
                                   const double* b, long ldb, double* c, long ldc) {
  for (int i = 0; i < rows; i += 12) {
    const int here = rows - i < 12 ? rows - i : 12;
    const int vectors = (here + 3) / 4;
    const int last = here - 4 * (vectors - 1);
    const __m256i tail =
        _mm256_set_epi64x(last > 3 ? -1 : 0, last > 2 ? -1 : 0, last > 1 ? -1 : 0, -1);
    switch (vectors) {
      case 3: row_panel_avx2<3>(a + i, lda, b, ldb, depth, c + i, ldc, cols, tail); break;
      case 2: row_panel_avx2<2>(a + i, lda, b, ldb, depth, c + i, ldc, cols, tail); break;
      default: row_panel_avx2<1>(a + i, lda, b, ldb, depth, c + i, ldc, cols, tail); break;
    }
  }
}

OPTBENCH_AVX512 void small_gemm_avx512(int rows, int depth, int cols, const double* a, long lda,
                                       const double* b, long ldb, double* c, long ldc) {
  dispatched_avx512::small_gemm_avx512(rows, depth, cols, a, lda, b, ldb, c, ldc);
}

// G = A' A (n x n) for a column-major A of `depth` rows (leading dimension
// lda), as dot products of A's columns: the upper triangle computed, the
// lower one mirrored, so G is exactly symmetric. Each dot product runs in
// two accumulators of 8 (or 4) lanes over alternate register chunks of the
// rows, the last chunk masked, then adds the two and sums the lanes in a
// fixed order; four columns j at a time share each load of column i.
// Columns past n in a group repeat column i and are not stored.
OPTBENCH_AVX512 void gram_avx512(int depth, int n, const double* a, long lda, double* g, long ldg) {
  const int chunks = (depth + 7) / 8;
  const int last = depth - 8 * (chunks - 1);
  const auto tail = static_cast<__mmask8>((1u << last) - 1u);
  for (int i = 0; i < n; ++i) {
    const double* ci = a + i * lda;
    for (int j = i; j < n; j += 4) {
      const double* cj[4];
      for (int q = 0; q < 4; ++q) cj[q] = j + q < n ? a + (j + q) * lda : ci;
      __m512d even[4], odd[4];
      for (int q = 0; q < 4; ++q) even[q] = odd[q] = _mm512_setzero_pd();
      int c = 0;
      for (; c + 2 <= chunks - 1; c += 2) {
        const __m512d x0 = _mm512_loadu_pd(ci + 8 * c);
        const __m512d x1 = _mm512_loadu_pd(ci + 8 * c + 8);
        for (int q = 0; q < 4; ++q) {
          even[q] = _mm512_fmadd_pd(x0, _mm512_loadu_pd(cj[q] + 8 * c), even[q]);
          odd[q] = _mm512_fmadd_pd(x1, _mm512_loadu_pd(cj[q] + 8 * c + 8), odd[q]);
        }
      }
      for (; c < chunks; ++c) {
        const __mmask8 m = c == chunks - 1 ? tail : static_cast<__mmask8>(0xff);
        const __m512d x = _mm512_maskz_loadu_pd(m, ci + 8 * c);
        for (int q = 0; q < 4; ++q)
          even[q] = _mm512_fmadd_pd(x, _mm512_maskz_loadu_pd(m, cj[q] + 8 * c), even[q]);
      }
      for (int q = 0; q < 4 && j + q < n; ++q) {
        alignas(64) double lanes[8];
        _mm512_store_pd(lanes, _mm512_add_pd(even[q], odd[q]));
        const double dot = ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) +
                           ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]));
        g[(j + q) * ldg + i] = dot;
        g[i * ldg + j + q] = dot;
      }
    }
  }
}

// The same on ymm registers: two 4-lane halves of each 8-row chunk, so the
// lanes, their sums and the order of the additions are the AVX-512
// kernel's.
OPTBENCH_AVX2 void gram_avx2(int depth, int n, const double* a, long lda, double* g, long ldg) {
  const int chunks = (depth + 7) / 8;
  const int last = depth - 8 * (chunks - 1);
  const __m256i low =
      _mm256_set_epi64x(last > 3 ? -1 : 0, last > 2 ? -1 : 0, last > 1 ? -1 : 0, -1);
  const __m256i high =
      _mm256_set_epi64x(last > 7 ? -1 : 0, last > 6 ? -1 : 0, last > 5 ? -1 : 0, last > 4 ? -1 : 0);
  const __m256i all = _mm256_set1_epi64x(-1);
  for (int i = 0; i < n; ++i) {
    const double* ci = a + i * lda;
    for (int j = i; j < n; j += 4) {
      const double* cj[4];
      for (int q = 0; q < 4; ++q) cj[q] = j + q < n ? a + (j + q) * lda : ci;
      __m256d even_lo[4], even_hi[4], odd_lo[4], odd_hi[4];
      for (int q = 0; q < 4; ++q)
        even_lo[q] = even_hi[q] = odd_lo[q] = odd_hi[q] = _mm256_setzero_pd();
      int c = 0;
      for (; c + 2 <= chunks - 1; c += 2) {
        const double* x = ci + 8 * c;
        const __m256d x0 = _mm256_loadu_pd(x), x1 = _mm256_loadu_pd(x + 4);
        const __m256d x2 = _mm256_loadu_pd(x + 8), x3 = _mm256_loadu_pd(x + 12);
        for (int q = 0; q < 4; ++q) {
          const double* y = cj[q] + 8 * c;
          even_lo[q] = _mm256_fmadd_pd(x0, _mm256_loadu_pd(y), even_lo[q]);
          even_hi[q] = _mm256_fmadd_pd(x1, _mm256_loadu_pd(y + 4), even_hi[q]);
          odd_lo[q] = _mm256_fmadd_pd(x2, _mm256_loadu_pd(y + 8), odd_lo[q]);
          odd_hi[q] = _mm256_fmadd_pd(x3, _mm256_loadu_pd(y + 12), odd_hi[q]);
        }
      }
      for (; c < chunks; ++c) {
        const __m256i m0 = c == chunks - 1 ? low : all;
        const __m256i m1 = c == chunks - 1 ? high : all;
        const double* x = ci + 8 * c;
        const __m256d x0 = _mm256_maskload_pd(x, m0), x1 = _mm256_maskload_pd(x + 4, m1);
        for (int q = 0; q < 4; ++q) {
          const double* y = cj[q] + 8 * c;
          even_lo[q] = _mm256_fmadd_pd(x0, _mm256_maskload_pd(y, m0), even_lo[q]);
          even_hi[q] = _mm256_fmadd_pd(x1, _mm256_maskload_pd(y + 4, m1), even_hi[q]);
        }
      }
      for (int q = 0; q < 4 && j + q < n; ++q) {
        alignas(32) double lo[4], hi[4];
        _mm256_store_pd(lo, _mm256_add_pd(even_lo[q], odd_lo[q]));
        _mm256_store_pd(hi, _mm256_add_pd(even_hi[q], odd_hi[q]));
        const double dot =
            ((lo[0] + lo[1]) + (lo[2] + lo[3])) + ((hi[0] + hi[1]) + (hi[2] + hi[3]));
        g[(j + q) * ldg + i] = dot;
        g[i * ldg + j + q] = dot;
      }
    }
  }
}

// Gauss-Jordan (kernels.hpp's gauss_jordan_inverse_padded, Higham 2002,
// section 14.4) on R = 8 V rows. The scalar parts (pivot search, row swap)
// are plain code; the pivot row's divisions and the column updates use the
// vector unit. kMaxColumns bounds the stack buffers.
constexpr int kMaxColumns = 32;

// Elimination step k up to the pivot row, shared by both kernel sets and
// plain scalar code: partial pivoting over rows k..n-1 (the first of equal
// magnitudes, kernels.hpp's partial_pivot), the row swap, a(k, k) = 1 and
// row k gathered into `row`. Returns the pivot, or 0 for a zero or
// non-finite one.
inline double pivot_step(double* a, int rows, int n, int k, int* swapped_with, double* largest,
                         double* row) {
  double* column_k = a + static_cast<long>(k) * rows;
  int p = k;
  double big = __builtin_fabs(column_k[k]);
  for (int i = k + 1; i < n; ++i)
    if (__builtin_fabs(column_k[i]) > big) {
      big = __builtin_fabs(column_k[i]);
      p = i;
    }
  if (!(big > 0.0) || big > __DBL_MAX__) return 0.0;
  if (p != k)
    for (int j = 0; j < n; ++j) {
      double* cj = a + static_cast<long>(j) * rows;
      const double t = cj[k];
      cj[k] = cj[p];
      cj[p] = t;
    }
  swapped_with[k] = p;
  largest[k] = big;
  const double pivot = column_k[k];
  column_k[k] = 1.0;
  for (int j = 0; j < n; ++j) row[j] = a[static_cast<long>(j) * rows + k];
  return pivot;
}

// The column swaps that undo the row interchanges, last to first.
inline void unswap_columns(double* a, int rows, int n, const int* swapped_with) {
  for (int k = n - 1; k >= 0; --k)
    if (swapped_with[k] != k) {
      double* x = a + static_cast<long>(k) * rows;
      double* y = a + static_cast<long>(swapped_with[k]) * rows;
      for (int i = 0; i < rows; ++i) {
        const double t = x[i];
        x[i] = y[i];
        y[i] = t;
      }
    }
}

template <int V>
OPTBENCH_AVX512 Dispatched gauss_jordan_avx512(double* a, int n, double* largest) {
  constexpr int rows = 8 * V;
  int swapped_with[kMaxColumns];
  alignas(64) double row[kMaxColumns] = {};
  alignas(64) double pivot_row[kMaxColumns];
  for (int k = 0; k < n; ++k) {
    const double pivot = pivot_step(a, rows, n, k, swapped_with, largest, row);
    if (pivot == 0.0) return Dispatched::refused;
    double* column_k = a + static_cast<long>(k) * rows;
    const __m512d divisor = _mm512_set1_pd(pivot);
    for (int j = 0; j < n; j += 8)
      _mm512_store_pd(pivot_row + j, _mm512_div_pd(_mm512_load_pd(row + j), divisor));
    // The multiplier column: column k with a zero in row k; column k itself
    // becomes 0 - pivot_row[k] * multipliers.
    column_k[k] = 0.0;
    __m512d multipliers[V];
    for (int v = 0; v < V; ++v) {
      multipliers[v] = _mm512_loadu_pd(column_k + 8 * v);
      _mm512_storeu_pd(column_k + 8 * v, _mm512_setzero_pd());
    }
    for (int j = 0; j < n; ++j) {
      double* cj = a + static_cast<long>(j) * rows;
      const __m512d s = _mm512_set1_pd(pivot_row[j]);
      for (int v = 0; v < V; ++v)
        _mm512_storeu_pd(cj + 8 * v,
                         _mm512_fnmadd_pd(multipliers[v], s, _mm512_loadu_pd(cj + 8 * v)));
    }
    for (int j = 0; j < n; ++j) a[static_cast<long>(j) * rows + k] = pivot_row[j];
  }
  unswap_columns(a, rows, n, swapped_with);
  return Dispatched::done;
}

template <int V>
OPTBENCH_AVX2 Dispatched gauss_jordan_avx2(double* a, int n, double* largest) {
  constexpr int rows = 8 * V;
  int swapped_with[kMaxColumns];
  alignas(64) double row[kMaxColumns] = {};
  alignas(64) double pivot_row[kMaxColumns];
  for (int k = 0; k < n; ++k) {
    const double pivot = pivot_step(a, rows, n, k, swapped_with, largest, row);
    if (pivot == 0.0) return Dispatched::refused;
    double* column_k = a + static_cast<long>(k) * rows;
    const __m256d divisor = _mm256_set1_pd(pivot);
    for (int j = 0; j < n; j += 4)
      _mm256_store_pd(pivot_row + j, _mm256_div_pd(_mm256_load_pd(row + j), divisor));
    column_k[k] = 0.0;
    __m256d multipliers[2 * V];
    for (int v = 0; v < 2 * V; ++v) {
      multipliers[v] = _mm256_loadu_pd(column_k + 4 * v);
      _mm256_storeu_pd(column_k + 4 * v, _mm256_setzero_pd());
    }
    for (int j = 0; j < n; ++j) {
      double* cj = a + static_cast<long>(j) * rows;
      const __m256d s = _mm256_broadcast_sd(pivot_row + j);
      for (int v = 0; v < 2 * V; ++v)
        _mm256_storeu_pd(cj + 4 * v,
                         _mm256_fnmadd_pd(multipliers[v], s, _mm256_loadu_pd(cj + 4 * v)));
    }
    for (int j = 0; j < n; ++j) a[static_cast<long>(j) * rows + k] = pivot_row[j];
  }
  unswap_columns(a, rows, n, swapped_with);
  return Dispatched::done;
}

KernelSet widest_set() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return KernelSet::avx512;
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return KernelSet::avx2_fma;
  return KernelSet::portable;
}

}  // namespace

bool processor_runs(KernelSet set) {
  switch (set) {
    case KernelSet::avx512: return __builtin_cpu_supports("avx512f");
    case KernelSet::avx2_fma:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case KernelSet::portable: return true;
  }
  return false;
}

KernelSet processor_kernels() {
  static const KernelSet chosen = widest_set();
  return chosen;
}

bool small_gemm_with(KernelSet set, int rows, int depth, int cols, const double* a, long lda,
                     const double* b, long ldb, double* c, long ldc) {
  if (set == KernelSet::portable || (set != processor_kernels() && !processor_runs(set)))
    return false;
  if (set == KernelSet::avx512)
    small_gemm_avx512(rows, depth, cols, a, lda, b, ldb, c, ldc);
  else
    small_gemm_avx2(rows, depth, cols, a, lda, b, ldb, c, ldc);
  return true;
}

bool gram_with(KernelSet set, int depth, int n, const double* a, long lda, double* g, long ldg) {
  if (set == KernelSet::portable || (set != processor_kernels() && !processor_runs(set)) ||
      depth < 1)
    return false;
  if (set == KernelSet::avx512)
    gram_avx512(depth, n, a, lda, g, ldg);
  else
    gram_avx2(depth, n, a, lda, g, ldg);
  return true;
}

Dispatched gauss_jordan_padded_with(KernelSet set, double* a, int rows, int n, double* largest) {
  if (set == KernelSet::portable || (set != processor_kernels() && !processor_runs(set)) ||
      rows % 8 != 0 || n > rows || n > kMaxColumns || n < 1)
    return Dispatched::unavailable;
  const bool wide = set == KernelSet::avx512;
  switch (rows / 8) {
    case 1:
      return wide ? gauss_jordan_avx512<1>(a, n, largest) : gauss_jordan_avx2<1>(a, n, largest);
    case 2:
      return wide ? gauss_jordan_avx512<2>(a, n, largest) : gauss_jordan_avx2<2>(a, n, largest);
    case 3:
      return wide ? gauss_jordan_avx512<3>(a, n, largest) : gauss_jordan_avx2<3>(a, n, largest);
    case 4:
      return wide ? gauss_jordan_avx512<4>(a, n, largest) : gauss_jordan_avx2<4>(a, n, largest);
    default: return Dispatched::unavailable;
  }
}

#else  // not x86-64: the callers' Eigen code everywhere

bool processor_runs(KernelSet set) { return set == KernelSet::portable; }
KernelSet processor_kernels() { return KernelSet::portable; }
bool small_gemm_with(KernelSet, int, int, int, const double*, long, const double*, long, double*,
                     long) {
  return false;
}
bool gram_with(KernelSet, int, int, const double*, long, double*, long) { return false; }
Dispatched gauss_jordan_padded_with(KernelSet, double*, int, int, double*) {
  return Dispatched::unavailable;
}

#endif

const char* kernel_set_name(KernelSet set) {
  switch (set) {
    case KernelSet::avx512: return "avx512f";
    case KernelSet::avx2_fma: return "avx2+fma";
    case KernelSet::portable: return "portable";
  }
  return "portable";
}

}  // namespace optbench::control::kernels
