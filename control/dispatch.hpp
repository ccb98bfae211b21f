#pragma once
// Hand-written SIMD kernels chosen at run time from the processor, for the
// builds whose instruction set is below it. The whole build has one
// instruction-set level (OPTBENCH_SIMD, cmake/simd.cmake); the portable
// OPTBENCH_SIMD=NONE build targets baseline x86-64 (SSE2) so that its
// binary runs on any x86-64 processor, which leaves Eigen's SSE2 code on the
// hot path even where the processor has AVX-512. The kernels below are
// compiled for AVX-512F and for AVX2 + FMA with target attributes
// (dispatch.cpp) and picked once per process; processors with neither keep
// the callers' Eigen code.
//
// Only intrinsics inside the target-attributed functions, no Eigen and no
// other inline function of a shared header: an inline function compiled
// with other instruction-set flags in one translation unit could be the copy
// the linker keeps for all of them.
namespace optbench::control::kernels {

// A kernel set, in increasing order of width.
enum class KernelSet { portable, avx2_fma, avx512 };

// True when this processor runs `set` (portable: always).
bool processor_runs(KernelSet set);

// The widest set this processor runs: AVX-512F, else AVX2 + FMA, else
// portable. Decided on the first call (thread-safe), constant afterwards.
KernelSet processor_kernels();

// "portable", "avx2+fma" or "avx512f".
const char* kernel_set_name(KernelSet set);

// C (rows x cols) = A (rows x depth) B (depth x cols), column-major with
// leading dimensions, C not overlapping A or B, by the register kernel of
// small_gemm.hpp for `set`: every element one accumulator over p = 0 ..
// depth-1 in order, one fused multiply-add per term, so both sets give the
// bits of the AVX-512 builds' inline kernel. Returns false, C untouched, for
// the portable set or a set this processor does not run.
bool small_gemm_with(KernelSet set, int rows, int depth, int cols, const double* a, long lda,
                     const double* b, long ldb, double* c, long ldc);

// G = A' A (n x n, leading dimension ldg) for the column-major A (depth x
// n, leading dimension lda): each entry a dot product of two columns in a
// fixed order (two 8-lane accumulators over alternate 8-row chunks, then a
// pairwise sum of the lanes; the AVX2 set gives the same bits), computed
// once for the upper triangle and mirrored, so G is exactly symmetric.
// Returns false, G untouched, for the portable set or a set this processor
// does not run. The AVX-512 builds call it too (it has no inline
// counterpart), so every build with AVX2 + FMA or AVX-512F gets the same G.
bool gram_with(KernelSet set, int depth, int n, const double* a, long lda, double* g, long ldg);

enum class Dispatched { unavailable, refused, done };

// In-place Gauss-Jordan inverse with partial pivoting of the top-left n x n
// block of the column-major `a` with `rows` rows (a multiple of 8, at least
// n; rows n.. hold zeros): kernels.hpp's gauss_jordan_inverse_padded, the
// same operations in the same order, each column update a - s c in one
// rounding (the fused negative multiply-add that GCC makes of Eigen's
// expression in AVX-512 builds). largest[k] receives |pivot k| (n entries)
// for log|det|. refused: a zero or non-finite pivot (a then unspecified);
// unavailable (a untouched): the portable set, a set the processor does not
// run, or rows not a multiple of 8.
Dispatched gauss_jordan_padded_with(KernelSet set, double* a, int rows, int n, double* largest);

}  // namespace optbench::control::kernels
