#pragma once
// nn's dispatched float kernels: one table per vector width, and the one in use (isa.h).
// Every entry of every table gives the same bits for the same arguments (kernel_bodies.h says
// why; tests/nn/test_simd_kernels.cpp checks it on random shapes).
#include <cstddef>

#include "nn/isa.h"

namespace erl2d::nn::simd {

// The Adam step's per-step scalars, each rounded once to float (adam.h).
struct AdamFloats {
  float b1, omb1, b2, omb2, neg_step, bc2_sqrt, eps;
};

// z(r, s) = sum over k of a[k*lda + r] * x[s*sx + k*kx], r < m, s < n, column-major z (ldz),
// summed in the order Eigen 3.4's GEMM (SSE2 build) uses for an m x n product of depth k, and
// written as Eigen writes into a zeroed destination (acc * 1 + 0). When dtanh is given the
// result is then multiplied by (1 - t * t), t = dtanh[s*lddtanh + r] (backward through tanh).
// Eigen takes that GEMM path when depth + m + n >= 20, m > 1, n > 1 and depth is not split
// into panels (depth <= 680 at nn's fixed cache sizes); callers check with eigen_gemm_path().
struct ProductArgs {
  const float* a;
  std::ptrdiff_t lda;
  int m, n, depth;
  const float* x;
  std::ptrdiff_t sx, kx;
  float* z;
  std::ptrdiff_t ldz;
  const float* dtanh = nullptr;
  std::ptrdiff_t lddtanh = 0;
};

inline bool eigen_gemm_path(int m, int n, int depth) {
  return depth + m + n >= 20 && m > 1 && n > 1 && depth >= 1 && depth <= 512;
}

struct KernelTable {
  Isa isa;
  // affine_kernel.h's affine_columns (float).
  void (*affine)(const float* W, int out, int in, const float* b, const float* X, std::ptrdiff_t ldx, float* Z,
                 std::ptrdiff_t ldz, int n);
  void (*product)(const ProductArgs& args);
  void (*tanh)(float* v, std::size_t n);  // batched_tanh.h's rational tanh, in place
  void (*adam)(float* p, const float* g, float* m, float* v, std::size_t n, const AdamFloats& k);
};

// The table of one path; nullptr when this build has no body for it.
const KernelTable* kernel_table(Isa isa);
// The table of active_isa().
const KernelTable& kernels();

}  // namespace erl2d::nn::simd
