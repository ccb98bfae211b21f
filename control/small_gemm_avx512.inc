// The AVX-512 register kernel of small_gemm.hpp, written once and compiled
// twice: inline in builds that target AVX-512 (small_gemm.hpp, with
// OPTBENCH_KERNEL_TARGET empty), and in the run-time dispatched kernels of
// the other x86-64 builds (dispatch.cpp, with OPTBENCH_KERNEL_TARGET =
// __attribute__((target("avx512f"))) inside an anonymous namespace, so the
// AVX-512 copies have internal linkage and cannot replace an inline function
// of another translation unit). Included inside a namespace, after
// <immintrin.h>; intrinsics only, no Eigen.
//
// Each result element is one accumulator updated over p = 0 .. depth-1 in
// order by one fused multiply-add per term; A's columns are read in place
// (masked loads for a row count that is not a multiple of 8) and the whole
// panel stays in registers for up to 24 rows by 4 columns.

// One panel: V zmm rows (the last one masked by `tail`) by G columns.
template <int V, int G>
OPTBENCH_KERNEL_TARGET inline void panel_avx512(const double* a, long lda, const double* b,
                                                long ldb, int depth, double* c, long ldc,
                                                __mmask8 tail) {
  __m512d acc[G][V];
#pragma GCC unroll 4
  for (int g = 0; g < G; ++g)
#pragma GCC unroll 3
    for (int v = 0; v < V; ++v) acc[g][v] = _mm512_setzero_pd();
  for (int p = 0; p < depth; ++p) {
    const double* column = a + p * lda;
    __m512d av[V];
#pragma GCC unroll 3
    for (int v = 0; v < V - 1; ++v) av[v] = _mm512_loadu_pd(column + 8 * v);
    av[V - 1] = _mm512_maskz_loadu_pd(tail, column + 8 * (V - 1));
#pragma GCC unroll 4
    for (int g = 0; g < G; ++g) {
      const __m512d x = _mm512_set1_pd(b[g * ldb + p]);
#pragma GCC unroll 3
      for (int v = 0; v < V; ++v) acc[g][v] = _mm512_fmadd_pd(av[v], x, acc[g][v]);
    }
  }
#pragma GCC unroll 4
  for (int g = 0; g < G; ++g) {
#pragma GCC unroll 3
    for (int v = 0; v < V - 1; ++v) _mm512_storeu_pd(c + g * ldc + 8 * v, acc[g][v]);
    _mm512_mask_storeu_pd(c + g * ldc + 8 * (V - 1), tail, acc[g][V - 1]);
  }
}

template <int V>
OPTBENCH_KERNEL_TARGET inline void row_panel_avx512(const double* a, long lda, const double* b,
                                                    long ldb, int depth, double* c, long ldc,
                                                    int cols, __mmask8 tail) {
  int j = 0;
  for (; j + 4 <= cols; j += 4)
    panel_avx512<V, 4>(a, lda, b + j * ldb, ldb, depth, c + j * ldc, ldc, tail);
  switch (cols - j) {
    case 3: panel_avx512<V, 3>(a, lda, b + j * ldb, ldb, depth, c + j * ldc, ldc, tail); break;
    case 2: panel_avx512<V, 2>(a, lda, b + j * ldb, ldb, depth, c + j * ldc, ldc, tail); break;
    case 1: panel_avx512<V, 1>(a, lda, b + j * ldb, ldb, depth, c + j * ldc, ldc, tail); break;
    default: break;
  }
}

// C (rows x cols) = A (rows x depth) B (depth x cols), column-major with
// leading dimensions. C must not overlap A or B.
OPTBENCH_KERNEL_TARGET inline void small_gemm_avx512(int rows, int depth, int cols, const double* a,
                                                     long lda, const double* b, long ldb, double* c,
                                                     long ldc) {
  for (int i = 0; i < rows; i += 24) {
    const int here = rows - i < 24 ? rows - i : 24;
    const int vectors = (here + 7) / 8;
    const int last = here - 8 * (vectors - 1);
    const auto tail = static_cast<__mmask8>((1u << last) - 1u);
    switch (vectors) {
      case 3: row_panel_avx512<3>(a + i, lda, b, ldb, depth, c + i, ldc, cols, tail); break;
      case 2: row_panel_avx512<2>(a + i, lda, b, ldb, depth, c + i, ldc, cols, tail); break;
      default: row_panel_avx512<1>(a + i, lda, b, ldb, depth, c + i, ldc, cols, tail); break;
    }
  }
}
