#include "nn/adam.h"

#include <cmath>  // std::sqrt only (correctly rounded)
#include <stdexcept>

#include <emmintrin.h>

namespace erl2d::nn {
namespace {

void require_same_size(std::size_t p, std::size_t g, std::size_t m, std::size_t v) {
  if (g != p || m != p || v != p) throw std::invalid_argument("nn::adam_update: tensor sizes differ");
}

// One coefficient, in torch's order (see adam.h). T is float or double; constants already in T.
template <class T>
inline void update_one(T& p, T g, T& m, T& v, T b1, T omb1, T b2, T omb2, T neg_step, T bc2_sqrt, T eps) {
  m = m * b1 + omb1 * g;
  v = v * b2 + (omb2 * g) * g;
  const T denom = std::sqrt(v) / bc2_sqrt + eps;
  p = p + neg_step * (m / denom);
}

}  // namespace

void adam_update(std::span<float> p, std::span<const float> g, std::span<float> m, std::span<float> v,
                 const AdamStepScalars& k) {
  require_same_size(p.size(), g.size(), m.size(), v.size());
  const float b1 = static_cast<float>(k.beta1), omb1 = static_cast<float>(k.one_minus_beta1);
  const float b2 = static_cast<float>(k.beta2), omb2 = static_cast<float>(k.one_minus_beta2);
  const float neg_step = static_cast<float>(k.neg_step_size), bc2 = static_cast<float>(k.bias_correction2_sqrt);
  const float eps = static_cast<float>(k.eps);
  // SSE2, four coefficients at a time: mulps/addps/divps/sqrtps are correctly rounded, so each
  // lane computes exactly update_one (which also handles the tail). Written out because
  // std::sqrt's errno handling keeps the compiler from vectorising the plain loop.
  const __m128 vb1 = _mm_set1_ps(b1), vomb1 = _mm_set1_ps(omb1), vb2 = _mm_set1_ps(b2), vomb2 = _mm_set1_ps(omb2);
  const __m128 vneg = _mm_set1_ps(neg_step), vbc2 = _mm_set1_ps(bc2), veps = _mm_set1_ps(eps);
  const std::size_t n = p.size();
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const __m128 gi = _mm_loadu_ps(g.data() + i);
    const __m128 mi = _mm_add_ps(_mm_mul_ps(_mm_loadu_ps(m.data() + i), vb1), _mm_mul_ps(vomb1, gi));
    const __m128 vi = _mm_add_ps(_mm_mul_ps(_mm_loadu_ps(v.data() + i), vb2), _mm_mul_ps(_mm_mul_ps(vomb2, gi), gi));
    const __m128 denom = _mm_add_ps(_mm_div_ps(_mm_sqrt_ps(vi), vbc2), veps);
    const __m128 pi = _mm_add_ps(_mm_loadu_ps(p.data() + i), _mm_mul_ps(vneg, _mm_div_ps(mi, denom)));
    _mm_storeu_ps(m.data() + i, mi);
    _mm_storeu_ps(v.data() + i, vi);
    _mm_storeu_ps(p.data() + i, pi);
  }
  for (; i < n; ++i) update_one(p[i], g[i], m[i], v[i], b1, omb1, b2, omb2, neg_step, bc2, eps);
}

void adam_update(std::span<double> p, std::span<const double> g, std::span<double> m, std::span<double> v,
                 const AdamStepScalars& k) {
  require_same_size(p.size(), g.size(), m.size(), v.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    update_one(p[i], g[i], m[i], v[i], k.beta1, k.one_minus_beta1, k.beta2, k.one_minus_beta2, k.neg_step_size,
               k.bias_correction2_sqrt, k.eps);
}

}  // namespace erl2d::nn
