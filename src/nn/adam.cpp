#include "nn/adam.h"

#include <cmath>  // std::sqrt only (correctly rounded)
#include <stdexcept>

#include "nn/simd/kernel_table.h"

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
  // Dispatched (src/nn/simd/kernel_bodies.h): mulps/addps/divps/sqrtps are correctly rounded at
  // every width, so each lane computes exactly update_one. Written out because std::sqrt's errno
  // handling keeps the compiler from vectorising the plain loop.
  simd::kernels().adam(p.data(), g.data(), m.data(), v.data(), p.size(),
                       simd::AdamFloats{b1, omb1, b2, omb2, neg_step, bc2, eps});
}

void adam_update(std::span<double> p, std::span<const double> g, std::span<double> m, std::span<double> v,
                 const AdamStepScalars& k) {
  require_same_size(p.size(), g.size(), m.size(), v.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    update_one(p[i], g[i], m[i], v[i], k.beta1, k.one_minus_beta1, k.beta2, k.one_minus_beta2, k.neg_step_size,
               k.bias_correction2_sqrt, k.eps);
}

}  // namespace erl2d::nn
