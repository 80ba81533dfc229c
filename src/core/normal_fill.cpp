#include "core/normal_fill.h"

#include <cmath>

#include "core/det_math.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#include <sleef.h>
#endif

namespace erl2d {
namespace {

// Pair j of the uniforms, in the order the header states.
void uniform_pair(Stream& rng, double& u1, double& u2) {
  u1 = 1.0 - rng.uniform_double();  // (0, 1]: the log is finite
  u2 = rng.uniform_double();
}

void scalar_from(Stream& rng, std::span<float> out, std::size_t j) {
  for (; 2 * j < out.size(); ++j) {
    double u1, u2, s, c;
    uniform_pair(rng, u1, u2);
    const double r = std::sqrt(-2.0 * det::log(u1));
    det::sincos(2.0 * det::kPi * u2, &s, &c);
    out[2 * j] = static_cast<float>(r * c);
    if (2 * j + 1 < out.size()) out[2 * j + 1] = static_cast<float>(r * s);
  }
}

}  // namespace

void fill_normals_scalar(Stream& rng, std::span<float> out) { scalar_from(rng, out, 0); }

void fill_normals(Stream& rng, std::span<float> out) {
#if defined(__SSE2__)
  std::size_t j = 0;
  const __m128d minus_two = _mm_set1_pd(-2.0), two_pi = _mm_set1_pd(2.0 * det::kPi);
  for (; 2 * (j + 2) <= out.size(); j += 2) {  // pairs j and j + 1: four normals
    alignas(16) double u1[2], u2[2], r[2], s[2], c[2];
    uniform_pair(rng, u1[0], u2[0]);
    uniform_pair(rng, u1[1], u2[1]);
    const __m128d radius = _mm_sqrt_pd(_mm_mul_pd(minus_two, Sleef_cinz_logd2_u10sse2(_mm_load_pd(u1))));
    const Sleef___m128d_2 sc = Sleef_cinz_sincosd2_u10sse2(_mm_mul_pd(two_pi, _mm_load_pd(u2)));
    _mm_store_pd(r, radius);
    _mm_store_pd(s, sc.x);
    _mm_store_pd(c, sc.y);
    for (int k = 0; k < 2; ++k) {
      out[2 * (j + k)] = static_cast<float>(r[k] * c[k]);
      out[2 * (j + k) + 1] = static_cast<float>(r[k] * s[k]);
    }
  }
  scalar_from(rng, out, j);  // the last pair or two
#else
  scalar_from(rng, out, 0);
#endif
}

}  // namespace erl2d
