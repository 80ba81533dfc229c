#include "nn/affine_kernel.h"

#include "nn/simd/kernel_table.h"

namespace erl2d::nn {

// The float kernel is dispatched (src/nn/simd/kernel_bodies.h: register-blocked samples x rows,
// a lane per output row, at the width of active_isa()). Blocking and width change speed only,
// never a bit: every coefficient is the sum written in affine_kernel.h.
void affine_columns(const float* W, int out, int in, const float* b, const float* X,
                    std::ptrdiff_t ldx, float* Z, std::ptrdiff_t ldz, int n) {
  simd::kernels().affine(W, out, in, b, X, ldx, Z, ldz, n);
}

void affine_columns(const double* W, int out, int in, const double* b, const double* X,
                    std::ptrdiff_t ldx, double* Z, std::ptrdiff_t ldz, int n) {
  affine_columns_scalar(W, out, in, b, X, ldx, Z, ldz, n);
}

}  // namespace erl2d::nn
