#pragma once
// C = A B for the small dense products of the helicopter fitness (20 x 20 by
// 20 x 3 ... 20 x 150, and tall 3m x 20 or 4m x 20 stacks times 20 x 20),
// written for AVX-512 registers. Eigen sends every one of these through its
// blocked GEMM, which packs both operands into panels on every call; at
// these sizes the packing and the call overhead cost more than the
// multiply-adds (45 % of a stable fitness evaluation under perf, a third of
// it packing), and a chain of dependent 20 x 20 by 20 x 3 products is
// latency-bound in it. Here A's columns are read in place (masked loads for
// a row count that is not a multiple of 8), each result element is one
// accumulator updated over p = 0 .. depth-1 in order by one fused multiply-add
// per term, and the whole product stays in registers for up to 24 rows by 4
// columns. Column-major storage with leading dimensions, Eigen's default.
//
// Only intrinsics, no Eigen: the header may be included next to Eigen code.
// Defined only when the build targets AVX-512 (OPTBENCH_SIMD, cmake/simd.cmake);
// other builds keep Eigen's product (OPTBENCH_HAS_SMALL_GEMM is 0 there).
#if defined(__AVX512F__)
#define OPTBENCH_HAS_SMALL_GEMM 1
#include <immintrin.h>

namespace optbench::control::detail {

namespace small_gemm_impl {

// One panel: V zmm rows (the last one masked by `tail`) by G columns.
template <int V, int G>
inline void panel(const double* a, long lda, const double* b, long ldb, int depth, double* c,
                  long ldc, __mmask8 tail) {
  __m512d acc[G][V];
  for (int g = 0; g < G; ++g)
    for (int v = 0; v < V; ++v) acc[g][v] = _mm512_setzero_pd();
  for (int p = 0; p < depth; ++p) {
    const double* column = a + p * lda;
    __m512d av[V];
    for (int v = 0; v < V - 1; ++v) av[v] = _mm512_loadu_pd(column + 8 * v);
    av[V - 1] = _mm512_maskz_loadu_pd(tail, column + 8 * (V - 1));
    for (int g = 0; g < G; ++g) {
      const __m512d x = _mm512_set1_pd(b[g * ldb + p]);
      for (int v = 0; v < V; ++v) acc[g][v] = _mm512_fmadd_pd(av[v], x, acc[g][v]);
    }
  }
  for (int g = 0; g < G; ++g) {
    for (int v = 0; v < V - 1; ++v) _mm512_storeu_pd(c + g * ldc + 8 * v, acc[g][v]);
    _mm512_mask_storeu_pd(c + g * ldc + 8 * (V - 1), tail, acc[g][V - 1]);
  }
}

template <int V>
inline void row_panel(const double* a, long lda, const double* b, long ldb, int depth, double* c,
                      long ldc, int cols, __mmask8 tail) {
  int j = 0;
  for (; j + 4 <= cols; j += 4) panel<V, 4>(a, lda, b + j * ldb, ldb, depth, c + j * ldc, ldc, tail);
  switch (cols - j) {
    case 3: panel<V, 3>(a, lda, b + j * ldb, ldb, depth, c + j * ldc, ldc, tail); break;
    case 2: panel<V, 2>(a, lda, b + j * ldb, ldb, depth, c + j * ldc, ldc, tail); break;
    case 1: panel<V, 1>(a, lda, b + j * ldb, ldb, depth, c + j * ldc, ldc, tail); break;
    default: break;
  }
}

}  // namespace small_gemm_impl

// C (rows x cols) = A (rows x depth) B (depth x cols). C must not overlap A or B.
inline void small_gemm(int rows, int depth, int cols, const double* a, long lda, const double* b,
                       long ldb, double* c, long ldc) {
  using namespace small_gemm_impl;
  for (int i = 0; i < rows; i += 24) {
    const int here = rows - i < 24 ? rows - i : 24;
    const int vectors = (here + 7) / 8;
    const int last = here - 8 * (vectors - 1);
    const auto tail = static_cast<__mmask8>((1u << last) - 1u);
    switch (vectors) {
      case 3: row_panel<3>(a + i, lda, b, ldb, depth, c + i, ldc, cols, tail); break;
      case 2: row_panel<2>(a + i, lda, b, ldb, depth, c + i, ldc, cols, tail); break;
      default: row_panel<1>(a + i, lda, b, ldb, depth, c + i, ldc, cols, tail); break;
    }
  }
}

}  // namespace optbench::control::detail

#else
#define OPTBENCH_HAS_SMALL_GEMM 0
#endif
