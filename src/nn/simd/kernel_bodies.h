#pragma once
// The float kernel bodies, written once over a vector type V (vec.h) and compiled three times:
// kernels_sse2.cpp (V = V4), kernels_avx2.cpp (V8), kernels_avx512.cpp (V16). Include only from
// those files; everything here has internal linkage, so no inline function compiled for a wide
// ISA can be picked by the linker for baseline code.
//
// The rule that makes the three give the same bits: a lane is one output coefficient (a row of
// an output, or one element), never a part of a sum. Each coefficient's sequence of IEEE
// operations is written once below and is the same whether its lane sits in a 16-, 8- or 4-wide
// register or in the scalar tail; widths change only how many coefficients run at once. Tails
// use V4 and then scalar code with the same operations. No FMA (there is no multiply-add in V).
#include "nn/simd/kernel_table.h"
#include "nn/simd/tanh_coefficients.h"
#include "nn/simd/vec.h"

namespace erl2d::nn::simd {
namespace {

using Index = std::ptrdiff_t;

// ---------------------------------------------------------------------------------------------
// Column products. For samples s and rows r of a column-major output Z:
//   acc = +0; acc = acc + A[k*lda + r] * X[s*sx + k*kx] for k = 0, 1, ..., depth-1; Z = epi(acc)
// A's rows are contiguous (lanes), X is read one broadcast scalar at a time.

// Finishers: what becomes of a row block's sums.
struct EpiBias {  // affine forward: z = acc + b[r]
  const float* b;
  template <class W>
  typename W::R vec(typename W::R acc, Index r, Index /*s*/) const { return W::add(acc, W::load(b + r)); }
  float one(float acc, Index r, Index /*s*/) const { return acc + b[r]; }
};
struct EpiZero {  // Eigen's GEMM on a zeroed destination: z = acc * 1 + 0 (= acc + 0)
  template <class W>
  typename W::R vec(typename W::R acc, Index, Index) const { return W::add(acc, W::zero()); }
  float one(float acc, Index, Index) const { return acc + 0.0f; }
};
struct EpiDtanh {  // the same, then through tanh: z = (acc + 0) * (1 - t * t), t the stored tanh output
  const float* t;
  Index ldt;
  template <class W>
  typename W::R vec(typename W::R acc, Index r, Index s) const {
    const typename W::R tv = W::load(t + s * ldt + r);
    return W::mul(W::add(acc, W::zero()), W::sub(W::set1(1.0f), W::mul(tv, tv)));
  }
  float one(float acc, Index r, Index s) const {
    const float tv = t[s * ldt + r];
    return (acc + 0.0f) * (1.0f - tv * tv);
  }
};

// S samples x P vectors of rows, register-blocked: A's vectors are loaded once per k for S samples.
template <class W, int S, int P, class Epi>
inline __attribute__((always_inline)) void block(const float* A, Index lda, int depth, const float* X, Index sx,
                                                 Index kx, float* Z, Index ldz, Index r0, Index s0, const Epi& epi) {
  typename W::R acc[S][P];
  for (int s = 0; s < S; ++s)
    for (int p = 0; p < P; ++p) acc[s][p] = W::zero();
  for (int k = 0; k < depth; ++k) {
    typename W::R a[P];
    for (int p = 0; p < P; ++p) a[p] = W::load(A + k * lda + r0 + p * W::N);
    for (int s = 0; s < S; ++s) {
      const typename W::R x = W::set1(X[(s0 + s) * sx + k * kx]);
      for (int p = 0; p < P; ++p) acc[s][p] = W::add(acc[s][p], W::mul(a[p], x));
    }
  }
  for (int s = 0; s < S; ++s)
    for (int p = 0; p < P; ++p)
      W::store(Z + (s0 + s) * ldz + r0 + p * W::N, epi.template vec<W>(acc[s][p], r0 + p * W::N, s0 + s));
}

// One row, S samples, scalar.
template <int S, class Epi>
inline __attribute__((always_inline)) void row_scalar(const float* A, Index lda, int depth, const float* X, Index sx,
                                                      Index kx, float* Z, Index ldz, Index r, Index s0,
                                                      const Epi& epi) {
  float acc[S];
  for (int s = 0; s < S; ++s) acc[s] = 0.0f;
  for (int k = 0; k < depth; ++k) {
    const float a = A[k * lda + r];
    for (int s = 0; s < S; ++s) acc[s] = acc[s] + a * X[(s0 + s) * sx + k * kx];
  }
  for (int s = 0; s < S; ++s) Z[(s0 + s) * ldz + r] = epi.one(acc[s], r, s0 + s);
}

// Rows [r_begin, r_end) of samples [s0, s0 + S): blocks of P vectors, single vectors, V8 (in the
// AVX-512 file), V4, scalar.
template <class W, int S, int P, class Epi>
void rows_of(const float* A, Index lda, int depth, const float* X, Index sx, Index kx, float* Z, Index ldz,
             Index r_begin, Index r_end, Index s0, const Epi& epi) {
  Index r = r_begin;
  for (; r + P * W::N <= r_end; r += P * W::N) block<W, S, P>(A, lda, depth, X, sx, kx, Z, ldz, r, s0, epi);
  if constexpr (P > 1)
    for (; r + W::N <= r_end; r += W::N) block<W, S, 1>(A, lda, depth, X, sx, kx, Z, ldz, r, s0, epi);
#if defined(__AVX512F__)
  if constexpr (W::N > 8)  // 8 rows (a head of 8 actions) in a ymm rather than two xmm
    for (; r + 8 <= r_end; r += 8) block<V8, S, 1>(A, lda, depth, X, sx, kx, Z, ldz, r, s0, epi);
#endif
  if constexpr (W::N > 4)
    for (; r + 4 <= r_end; r += 4) block<V4, S, 1>(A, lda, depth, X, sx, kx, Z, ldz, r, s0, epi);
  for (; r < r_end; ++r) row_scalar<S>(A, lda, depth, X, sx, kx, Z, ldz, r, s0, epi);
}

// Blocking per width (speed only; every choice gives the same bits). Batches: S samples x P
// vectors; a lone sample: P1 vectors.
template <class W>
struct Blocking;
template <>
struct Blocking<V4> {
  static constexpr int S = 2, P = 4, P1 = 8;
};
#if defined(__AVX2__)
template <>
struct Blocking<V8> {
  static constexpr int S = 2, P = 4, P1 = 8;
};
#endif
#if defined(__AVX512F__)
template <>
struct Blocking<V16> {
  static constexpr int S = 4, P = 4, P1 = 4;
};
#endif

// A lone sample (a rollout step) is a chain of dependent adds per output vector; 64 rows are 4
// zmm but 8 ymm chains, which measured faster. The AVX-512 file runs it at 8 lanes.
template <class W>
struct LoneWidth {
  using type = W;
};
#if defined(__AVX512F__)
template <>
struct LoneWidth<V16> {
  using type = V8;
};
#endif

template <class W, class Epi>
void columns(const float* A, Index lda, Index rows_begin, Index rows_end, int depth, const float* X, Index sx,
             Index kx, float* Z, Index ldz, Index s_begin, Index s_end, const Epi& epi) {
  using B = Blocking<W>;
  Index s = s_begin;
  for (; s + B::S <= s_end; s += B::S) rows_of<W, B::S, B::P>(A, lda, depth, X, sx, kx, Z, ldz, rows_begin, rows_end, s, epi);
  using L = typename LoneWidth<W>::type;
  for (; s < s_end; ++s)
    rows_of<L, 1, Blocking<L>::P1>(A, lda, depth, X, sx, kx, Z, ldz, rows_begin, rows_end, s, epi);
}

template <class W>
void affine(const float* Wt, int out, int in, const float* b, const float* X, Index ldx, float* Z, Index ldz, int n) {
  columns<W>(Wt, out, 0, out, in, X, ldx, 1, Z, ldz, 0, n, EpiBias{b});
}

// ---------------------------------------------------------------------------------------------
// Eigen 3.4's GEMM order (float, SSE2 build, no FMA: mr = 8, nr = 4, pk = 8), reproduced per
// coefficient so that nn's backward keeps the bits it had when Eigen computed it. For an
// m x n product of depth K, row i and column j (kernel_table.h states when Eigen takes this path):
//   rows i < 8*floor(m/8) (gebp 2pX4/2pX1):       sequential over k
//   next 4*floor((m%8)/4) rows (lhs_process_one_packet), columns j < 4*floor(n/4):
//       even k < K&~7 into C, odd k < K&~7 into D, then C + D, then k >= K&~7 sequentially
//   remaining m%4 rows (swapped traits), columns j < 4*floor(n/4):
//       k < K&~3 into C[k%4], then (C0 + C1) + (C2 + C3), then k >= K&~3 sequentially
//   every other (row, column): sequential over k
// and the destination, zeroed first, receives acc * 1 + 0.

template <class Epi>
inline __attribute__((always_inline)) void one_packet_block4(const float* A, Index lda, int depth, const float* X,
                                                              Index sx, Index kx, float* Z, Index ldz, Index r,
                                                              Index s, const Epi& epi) {
  const int peeled = depth & ~7;
  V4::R c = V4::zero(), d = V4::zero();
  int k = 0;
  for (; k < peeled; k += 2) {
    c = V4::add(c, V4::mul(V4::load(A + k * lda + r), V4::set1(X[s * sx + k * kx])));
    d = V4::add(d, V4::mul(V4::load(A + (k + 1) * lda + r), V4::set1(X[s * sx + (k + 1) * kx])));
  }
  c = V4::add(c, d);
  for (; k < depth; ++k) c = V4::add(c, V4::mul(V4::load(A + k * lda + r), V4::set1(X[s * sx + k * kx])));
  V4::store(Z + s * ldz + r, epi.template vec<V4>(c, r, s));
}

template <class Epi>
inline __attribute__((always_inline)) void swapped_row(const float* A, Index lda, int depth, const float* X, Index sx,
                                                        Index kx, float* Z, Index ldz, Index r, Index s,
                                                        const Epi& epi) {
  const int end4 = depth & ~3;
  float c[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  int k = 0;
  for (; k < end4; k += 4)
    for (int q = 0; q < 4; ++q) c[q] = c[q] + A[(k + q) * lda + r] * X[s * sx + (k + q) * kx];
  float acc = (c[0] + c[1]) + (c[2] + c[3]);
  for (; k < depth; ++k) acc = acc + A[k * lda + r] * X[s * sx + k * kx];
  Z[s * ldz + r] = epi.one(acc, r, s);
}

template <class W, class Epi>
void eigen_order_product(const ProductArgs& g, const Epi& epi) {
  const Index m = g.m, n = g.n;
  const Index mc2 = m / 8 * 8, mc1 = mc2 + (m - mc2) / 4 * 4, n4 = n / 4 * 4;
  // Sequential rows, every column.
  columns<W>(g.a, g.lda, 0, mc2, g.depth, g.x, g.sx, g.kx, g.z, g.ldz, 0, n, epi);
  // The one-packet rows (0 or 4 of them).
  if (mc1 > mc2) {
    for (Index s = 0; s < n4; ++s) one_packet_block4(g.a, g.lda, g.depth, g.x, g.sx, g.kx, g.z, g.ldz, mc2, s, epi);
    columns<V4>(g.a, g.lda, mc2, mc1, g.depth, g.x, g.sx, g.kx, g.z, g.ldz, n4, n, epi);
  }
  // The last m % 4 rows.
  if (m > mc1) {
    for (Index s = 0; s < n4; ++s)
      for (Index r = mc1; r < m; ++r) swapped_row(g.a, g.lda, g.depth, g.x, g.sx, g.kx, g.z, g.ldz, r, s, epi);
    for (Index s = n4; s < n; ++s)
      for (Index r = mc1; r < m; ++r) row_scalar<1>(g.a, g.lda, g.depth, g.x, g.sx, g.kx, g.z, g.ldz, r, s, epi);
  }
}

template <class W>
void product(const ProductArgs& g) {
  if (g.dtanh != nullptr) eigen_order_product<W>(g, EpiDtanh{g.dtanh, g.lddtanh});
  else eigen_order_product<W>(g, EpiZero{});
}

// ---------------------------------------------------------------------------------------------
// tanh (batched_tanh.h): x P(x^2) / Q(x^2) on x clamped to +-kClamp, and a itself for |a| < kTiny.
using namespace tanh_coef;

template <class W>
inline __attribute__((always_inline)) typename W::R tanh_lanes(typename W::R a) {
  using R = typename W::R;
  auto madd = [](R u, R v, float c) { return W::add(W::mul(u, v), W::set1(c)); };
  R x = W::min(W::set1(kClamp), a);  // NaN a comes through (min/max return the second operand)
  x = W::max(W::set1(-kClamp), x);
  const R x2 = W::mul(x, x);
  R p = madd(x2, W::set1(kA13), kA11);
  p = madd(x2, p, kA9);
  p = madd(x2, p, kA7);
  p = madd(x2, p, kA5);
  p = madd(x2, p, kA3);
  p = madd(x2, p, kA1);
  p = W::mul(x, p);
  R q = madd(x2, W::set1(kB6), kB4);
  q = madd(x2, q, kB2);
  q = madd(x2, q, kB0);
  return W::select_lt(W::abs(a), W::set1(kTiny), a, W::div(p, q));
}

template <class W>
void tanh_inplace(float* v, std::size_t n) {
  std::size_t i = 0;
  for (; i + W::N <= n; i += W::N) W::store(v + i, tanh_lanes<W>(W::load(v + i)));
  if constexpr (W::N > 4)
    for (; i + 4 <= n; i += 4) V4::store(v + i, tanh_lanes<V4>(V4::load(v + i)));
  if (i < n) {  // the last 1-3 values through a padded V4 (lanes are independent)
    float pad[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    for (std::size_t j = i; j < n; ++j) pad[j - i] = v[j];
    V4::store(pad, tanh_lanes<V4>(V4::load(pad)));
    for (std::size_t j = i; j < n; ++j) v[j] = pad[j - i];
  }
}

// ---------------------------------------------------------------------------------------------
// Adam (adam.h), per coefficient in torch's order:
//   m = m*b1 + omb1*g; v = v*b2 + (omb2*g)*g; p = p + neg_step * (m / (sqrt(v)/bc2 + eps))
template <class W>
inline __attribute__((always_inline)) void adam_lanes(float* p, const float* g, float* m, float* v,
                                                      const AdamFloats& k) {
  using R = typename W::R;
  const R gi = W::load(g);
  const R mi = W::add(W::mul(W::load(m), W::set1(k.b1)), W::mul(W::set1(k.omb1), gi));
  const R vi = W::add(W::mul(W::load(v), W::set1(k.b2)), W::mul(W::mul(W::set1(k.omb2), gi), gi));
  const R denom = W::add(W::div(W::sqrt(vi), W::set1(k.bc2_sqrt)), W::set1(k.eps));
  const R pi = W::add(W::load(p), W::mul(W::set1(k.neg_step), W::div(mi, denom)));
  W::store(m, mi);
  W::store(v, vi);
  W::store(p, pi);
}

template <class W>
void adam(float* p, const float* g, float* m, float* v, std::size_t n, const AdamFloats& k) {
  std::size_t i = 0;
  for (; i + W::N <= n; i += W::N) adam_lanes<W>(p + i, g + i, m + i, v + i, k);
  if constexpr (W::N > 4)
    for (; i + 4 <= n; i += 4) adam_lanes<V4>(p + i, g + i, m + i, v + i, k);
  if (i < n) {  // padded V4 for the last 1-3 coefficients (sqrt(0) = 0, no fault; lanes independent)
    float pp[4] = {0, 0, 0, 0}, pg[4] = {0, 0, 0, 0}, pm[4] = {0, 0, 0, 0}, pv[4] = {0, 0, 0, 0};
    for (std::size_t j = i; j < n; ++j) pp[j - i] = p[j], pg[j - i] = g[j], pm[j - i] = m[j], pv[j - i] = v[j];
    adam_lanes<V4>(pp, pg, pm, pv, k);
    for (std::size_t j = i; j < n; ++j) p[j] = pp[j - i], m[j] = pm[j - i], v[j] = pv[j - i];
  }
}

template <class W>
constexpr KernelTable make_table(Isa isa) {
  return KernelTable{isa, &affine<W>, &product<W>, &tanh_inplace<W>, &adam<W>};
}

}  // namespace
}  // namespace erl2d::nn::simd
