#include <catch2/catch.hpp>

#include "support/ulp.h"

#include <bit>
#include <cmath>
#include <cstdint>

#include "core/det_math.h"

namespace {

using erl2d::test::ulp_distance;


template <class T, class Det, class Ref>
std::int64_t max_ulp(T lo, T hi, int n, Det det, Ref ref) {
  std::int64_t worst = 0;
  for (int i = 0; i <= n; ++i) {
    const T x = lo + (hi - lo) * static_cast<T>(i) / static_cast<T>(n);
    worst = std::max(worst, ulp_distance(det(x), ref(x)));
  }
  return worst;
}

}  // namespace

using namespace erl2d;

// SLEEF's u10 functions promise 1.0 ulp from the true value; glibc's are within about 1 ulp
// too, so the two may differ by up to 2 ulp.
TEST_CASE("deterministic float functions agree with glibc within 2 ulp", "[core][det_math]") {
  const int n = 200000;
  CHECK(max_ulp(-50.0f, 50.0f, n, [](float x) { return det::sin(x); }, [](float x) { return std::sin(x); }) <= 2);
  CHECK(max_ulp(-50.0f, 50.0f, n, [](float x) { return det::cos(x); }, [](float x) { return std::cos(x); }) <= 2);
  CHECK(max_ulp(-80.0f, 80.0f, n, [](float x) { return det::exp(x); }, [](float x) { return std::exp(x); }) <= 2);
  CHECK(max_ulp(1e-6f, 1e6f, n, [](float x) { return det::log(x); }, [](float x) { return std::log(x); }) <= 2);
  CHECK(max_ulp(-9.0f, 9.0f, n, [](float x) { return det::tanh(x); }, [](float x) { return std::tanh(x); }) <= 2);
  CHECK(max_ulp(-9.0f, 9.0f, n, [](float x) { return det::atan2(x, 2.0f - x); },
                [](float x) { return std::atan2(x, 2.0f - x); }) <= 2);
  float s, c;
  det::sincos(0.75f, &s, &c);
  CHECK(s == det::sin(0.75f));
  CHECK(c == det::cos(0.75f));
}

TEST_CASE("deterministic double functions agree with glibc within 2 ulp", "[core][det_math]") {
  const int n = 200000;
  CHECK(max_ulp(-50.0, 50.0, n, [](double x) { return det::sin(x); }, [](double x) { return std::sin(x); }) <= 2);
  CHECK(max_ulp(-50.0, 50.0, n, [](double x) { return det::cos(x); }, [](double x) { return std::cos(x); }) <= 2);
  CHECK(max_ulp(-700.0, 700.0, n, [](double x) { return det::exp(x); }, [](double x) { return std::exp(x); }) <= 2);
  CHECK(max_ulp(1e-9, 1e9, n, [](double x) { return det::log(x); }, [](double x) { return std::log(x); }) <= 2);
  CHECK(max_ulp(-19.0, 19.0, n, [](double x) { return det::tanh(x); }, [](double x) { return std::tanh(x); }) <= 2);
  CHECK(max_ulp(-9.0, 9.0, n, [](double x) { return det::atan2(x, 2.0 - x); },
                [](double x) { return std::atan2(x, 2.0 - x); }) <= 2);
  double s, c;
  det::sincos(0.75, &s, &c);
  CHECK(s == det::sin(0.75));
  CHECK(c == det::cos(0.75));
}

TEST_CASE("deterministic functions handle special values", "[core][det_math]") {
  CHECK(det::exp(0.0f) == 1.0f);
  CHECK(det::log(1.0) == 0.0);
  CHECK(std::isinf(det::exp(1000.0)));
  CHECK(det::exp(-1000.0f) == 0.0f);
  CHECK(std::isnan(det::log(-1.0f)));
  CHECK(det::tanh(30.0f) == 1.0f);
  CHECK(det::atan2(0.0, -1.0) == Approx(det::kPi));
}
