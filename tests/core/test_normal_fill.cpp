// fill_normals (core/normal_fill.h): the SSE2 path gives the scalar loop's bits for every length
// (SLEEF's cinz vector functions against the scalar ones det:: wraps), the draw order is the
// documented one, and the values are standard normal.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <vector>

#include "core/det_math.h"
#include "core/normal_fill.h"

using namespace erl2d;

TEST_CASE("fill_normals: the vector path's bits equal the scalar loop's, in the documented order", "[core][rng]") {
  for (const std::size_t n : {0, 1, 2, 3, 4, 5, 7, 8, 9, 31, 6280, 100001}) {
    INFO(n);
    Stream a(3, Purpose::kTest, {n}), b(3, Purpose::kTest, {n}), c(3, Purpose::kTest, {n});
    std::vector<float> fast(n), slow(n);
    fill_normals(a, fast);
    fill_normals_scalar(b, slow);
    CHECK((n == 0 || std::memcmp(fast.data(), slow.data(), n * sizeof(float)) == 0));
    CHECK(a.state() == b.state());
    // The header's formula, by hand, for the first pair.
    if (n >= 2) {
      const double u1 = 1.0 - c.uniform_double(), u2 = c.uniform_double();
      double s, co;
      det::sincos(2.0 * det::kPi * u2, &s, &co);
      const double r = std::sqrt(-2.0 * det::log(u1));
      CHECK(fast[0] == static_cast<float>(r * co));
      CHECK(fast[1] == static_cast<float>(r * s));
    }
  }
  Stream rng(5, Purpose::kTest);
  std::vector<float> x(200000);
  fill_normals(rng, x);
  double mean = 0, var = 0;
  for (const float v : x) mean += v;
  mean /= static_cast<double>(x.size());
  for (const float v : x) var += (v - mean) * (v - mean);
  var /= static_cast<double>(x.size() - 1);
  CHECK(std::fabs(mean) < 0.01);
  CHECK(std::fabs(var - 1) < 0.02);
}
