#pragma once
// C = A B for the small dense products of the helicopter fitness (20 x 20 by
// 20 x 3 ... 20 x 150, and tall 3m x 20 or 4m x 20 stacks times 20 x 20),
// by a register kernel. Eigen sends every one of these through its blocked
// GEMM, which packs both operands into panels on every call; at these sizes
// the packing and the call overhead cost more than the multiply-adds (45 %
// of a stable fitness evaluation under perf, a third of it packing), and a
// chain of dependent 20 x 20 by 20 x 3 products is latency-bound in it.
// Column-major storage with leading dimensions, Eigen's default. Each result
// element is one accumulator updated over p = 0 .. depth-1 in order by one
// fused multiply-add per term (small_gemm_avx512.inc), so every kernel below
// gives the same bits.
//
// Builds that target AVX-512 (OPTBENCH_SIMD, cmake/simd.cmake) compile the
// AVX-512 kernel inline here (small_gemm_inline). Other x86-64 builds (the
// portable OPTBENCH_SIMD=NONE, and AVX2) call the kernel that dispatch.cpp
// picks once from the processor: AVX-512F, else AVX2 + FMA, else none, and
// then small_gemm returns false and the caller keeps Eigen's product.
//
// Only intrinsics, no Eigen: the header may be included next to Eigen code.
#include "dispatch.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace optbench::control::kernels {

#if defined(__AVX512F__)
inline constexpr bool small_gemm_inline = true;

namespace small_gemm_impl {
#define OPTBENCH_KERNEL_TARGET
#include "small_gemm_avx512.inc"
#undef OPTBENCH_KERNEL_TARGET
}  // namespace small_gemm_impl

// C (rows x cols) = A (rows x depth) B (depth x cols). C must not overlap A
// or B. Always true here.
inline bool small_gemm(int rows, int depth, int cols, const double* a, long lda, const double* b,
                       long ldb, double* c, long ldc) {
  small_gemm_impl::small_gemm_avx512(rows, depth, cols, a, lda, b, ldb, c, ldc);
  return true;
}
#else
inline constexpr bool small_gemm_inline = false;

// The same through the processor's kernel (dispatch.hpp); false, C
// untouched, where it has neither AVX-512F nor AVX2 + FMA.
inline bool small_gemm(int rows, int depth, int cols, const double* a, long lda, const double* b,
                       long ldb, double* c, long ldc) {
  return small_gemm_with(processor_kernels(), rows, depth, cols, a, lda, b, ldb, c, ldc);
}
#endif

}  // namespace optbench::control::kernels
