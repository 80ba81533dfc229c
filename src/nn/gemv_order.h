#pragma once
// The two matrix-vector products of Mlp<float>::backward that Eigen 3.4 computes as a GEMV (the
// shapes where simd::eigen_gemm_path is false), written out in the order the x86-64 (SSE2) build
// of Eigen sums them, so that every build gives those bits: aarch64 compiles Eigen scalar
// (cmake/Determinism.cmake), whose loops sum in another order, and its NEON code would fuse.
// Both are scalar loops over independent outputs, so the compiler may vectorise across outputs
// without changing a bit. tests/nn/test_gemv_order.cpp compares them with Eigen on many shapes.
#include <cstddef>

namespace erl2d::nn {

// g = d * a^T for one output row (an Mlp head of width 1: the critic's, a one-motor actor's):
// g[j] = sum over samples k of a[k*lda + j] * d[k], j < in, k < batch. Eigen's column-major GEMV
// (the product's transpose): the samples in blocks of `batch` (batch < 128) or of 16 (4 when in
// floats exceed 32000 bytes), each block summed from +0 in sample order, each block's sum added
// to the result, which starts at +0 (Eigen zeroes the destination).
// Eigen takes this path when in > 1 and batch + 1 + in >= 20 (see gemv_row_path).
void gemv_row_of_outer(const float* a, std::ptrdiff_t lda, int in, int batch, const float* d, float* g);

// z = W^T x for one sample (the input gradient of a 1-sample minibatch): z[i] = sum over j of
// W[i*ldw + j] * x[j], i < in, j < out, W^T's rows contiguous (W column-major out x in). Eigen's
// row-major GEMV: four lanes c[j % 4] over j < out & ~3, then (c0 + c2) + (c1 + c3) (SSE2's
// horizontal sum), then the last out % 4 terms in order, added to +0.
// Eigen takes this path when in > 1 and out + in + 1 >= 20 (see gemv_column_path).
void gemv_transposed(const float* w, std::ptrdiff_t ldw, int in, int out, const float* x, float* z);

// When Eigen's product d * a^T (out x in, depth batch) is gemv_row_of_outer's.
inline bool gemv_row_path(int out, int in, int batch) { return out == 1 && in > 1 && batch >= 1 && batch + 1 + in >= 20; }
// When Eigen's product W^T d (in x batch, depth out) is gemv_transposed's, per the one sample.
inline bool gemv_column_path(int in, int batch, int out) { return batch == 1 && in > 1 && out >= 1 && out + in + 1 >= 20; }

}  // namespace erl2d::nn
