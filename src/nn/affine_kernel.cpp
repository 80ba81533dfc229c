#include "nn/affine_kernel.h"

#include <emmintrin.h>

namespace erl2d::nn {
namespace {

// S samples x P packets of 4 rows, register-blocked: W's packets are loaded once per k and
// reused for the S samples. Per coefficient the arithmetic is exactly affine_columns_scalar's
// (SSE2 mulps/addps round like scalar mulss/addss; no FMA at baseline x86-64).
template <int S, int P>
inline __attribute__((always_inline)) void packets(const float* W, int ld, int in, const float* X,
                                                   std::ptrdiff_t ldx, const float* b, float* Z,
                                                   std::ptrdiff_t ldz) {
  __m128 acc[S][P];
  for (int s = 0; s < S; ++s)
    for (int p = 0; p < P; ++p) acc[s][p] = _mm_setzero_ps();
  for (int k = 0; k < in; ++k) {
    __m128 w[P];
    for (int p = 0; p < P; ++p) w[p] = _mm_loadu_ps(W + static_cast<std::ptrdiff_t>(k) * ld + 4 * p);
    for (int s = 0; s < S; ++s) {
      const __m128 xk = _mm_set1_ps(X[s * ldx + k]);
      for (int p = 0; p < P; ++p) acc[s][p] = _mm_add_ps(acc[s][p], _mm_mul_ps(w[p], xk));
    }
  }
  for (int s = 0; s < S; ++s)
    for (int p = 0; p < P; ++p)
      _mm_storeu_ps(Z + s * ldz + 4 * p, _mm_add_ps(acc[s][p], _mm_loadu_ps(b + 4 * p)));
}

// The last out % 4 rows, one scalar accumulator per (row, sample).
template <int S>
inline __attribute__((always_inline)) void scalar_rows(const float* W, int ld, int in, const float* X,
                                                       std::ptrdiff_t ldx, const float* b, float* Z,
                                                       std::ptrdiff_t ldz, int rows) {
  for (int r = 0; r < rows; ++r) {
    float acc[S];
    for (int s = 0; s < S; ++s) acc[s] = 0.0f;
    for (int k = 0; k < in; ++k) {
      const float w = W[static_cast<std::ptrdiff_t>(k) * ld + r];
      for (int s = 0; s < S; ++s) acc[s] += w * X[s * ldx + k];
    }
    for (int s = 0; s < S; ++s) Z[s * ldz + r] = acc[s] + b[r];
  }
}

// All rows of S samples: blocks of P packets, then single packets, then scalar rows.
template <int S, int P>
void samples(const float* W, int out, int in, const float* b, const float* X, std::ptrdiff_t ldx,
             float* Z, std::ptrdiff_t ldz) {
  int i = 0;
  for (; i + 4 * P <= out; i += 4 * P) packets<S, P>(W + i, out, in, X, ldx, b + i, Z + i, ldz);
  for (; i + 4 <= out; i += 4) packets<S, 1>(W + i, out, in, X, ldx, b + i, Z + i, ldz);
  scalar_rows<S>(W + i, out, in, X, ldx, b + i, Z + i, ldz, out - i);
}

}  // namespace

void affine_columns(const float* W, int out, int in, const float* b, const float* X,
                    std::ptrdiff_t ldx, float* Z, std::ptrdiff_t ldz, int n) {
  // Blocking measured on the 2-core EPYC at obs 24, hidden 64: pairs of samples x 16 rows for
  // batches, one sample x 32 rows alone. Blocking changes speed only, never a bit.
  int j = 0;
  for (; j + 2 <= n; j += 2) samples<2, 4>(W, out, in, b, X + j * ldx, ldx, Z + j * ldz, ldz);
  for (; j < n; ++j) samples<1, 8>(W, out, in, b, X + j * ldx, ldx, Z + j * ldz, ldz);
}

void affine_columns(const double* W, int out, int in, const double* b, const double* X,
                    std::ptrdiff_t ldx, double* Z, std::ptrdiff_t ldz, int n) {
  affine_columns_scalar(W, out, in, b, X, ldx, Z, ldz, n);
}

}  // namespace erl2d::nn
