#pragma once
// The forward product of one dense layer, z = W x + b, for one or many samples.
//
// Each output coefficient is summed in one fixed order that depends on nothing but the input
// width: acc = +0; acc += W(i,k) * x[k] for k = 0, 1, ..., in-1; z[i] = acc + b[i]. So a
// sample's output is bit-identical whether it is evaluated alone (a rollout step) or inside a
// minibatch of any size at any position (an update), on every CPU. Eigen's GEMV and GEMM do not
// promise that (they differ in the last bit for 1-row and odd-row weights), hence this kernel.
#include <cstddef>

namespace erl2d::nn {

// For each of the n samples j: Z[j*ldz + i] = sum_k W[k*out + i] * X[j*ldx + k] + b[i], with
// W column-major out x in (leading dimension out), one sample per column of X and Z.
void affine_columns(const float* W, int out, int in, const float* b, const float* X,
                    std::ptrdiff_t ldx, float* Z, std::ptrdiff_t ldz, int n);
void affine_columns(const double* W, int out, int in, const double* b, const double* X,
                    std::ptrdiff_t ldx, double* Z, std::ptrdiff_t ldz, int n);

// The same arithmetic written as plain loops: the double kernel, and the reference that the
// float SSE2 kernel must match bit for bit (tests/nn/test_affine_kernel.cpp).
template <class T>
void affine_columns_scalar(const T* W, int out, int in, const T* b, const T* X, std::ptrdiff_t ldx,
                           T* Z, std::ptrdiff_t ldz, int n) {
  for (int j = 0; j < n; ++j) {
    const T* x = X + j * ldx;
    T* z = Z + j * ldz;
    for (int i = 0; i < out; ++i) {
      T acc = T(0);
      for (int k = 0; k < in; ++k) acc += W[static_cast<std::ptrdiff_t>(k) * out + i] * x[k];
      z[i] = acc + b[i];
    }
  }
}

}  // namespace erl2d::nn
