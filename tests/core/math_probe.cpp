// A child process for the "other machine" test: prints hashes of glibc's double exp, log, sin
// and of erl2d's deterministic functions over dense grids. The test runs it natively and under
// GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-AVX,-FMA4 and compares the lines.
#include <cmath>
#include <cstdio>

#include "core/det_math.h"
#include "core/hash.h"

namespace {

// Dense grid: n points over [lo, hi]; volatile keeps the compiler from folding libm calls.
template <class F>
std::uint64_t grid_hash(double lo, double hi, int n, F f) {
  erl2d::Hasher h;
  for (int i = 0; i < n; ++i) {
    volatile double x = lo + (hi - lo) * i / n;
    h.f64(f(x));
  }
  return h.value();
}

template <class F>
std::uint64_t grid_hash_f(float lo, float hi, int n, F f) {
  erl2d::Hasher h;
  for (int i = 0; i < n; ++i) {
    volatile float x = lo + (hi - lo) * static_cast<float>(i) / static_cast<float>(n);
    h.f32(f(x));
  }
  return h.value();
}

}  // namespace

int main() {
  const int n = 1 << 20;
  std::printf("glibc_exp %s\n", erl2d::hex64(grid_hash(-20.0, 20.0, n, [](double x) { return std::exp(x); })).c_str());
  std::printf("glibc_log %s\n", erl2d::hex64(grid_hash(1e-3, 1e3, n, [](double x) { return std::log(x); })).c_str());
  std::printf("glibc_sin %s\n", erl2d::hex64(grid_hash(-100.0, 100.0, n, [](double x) { return std::sin(x); })).c_str());
  using namespace erl2d;
  std::uint64_t d = 0;
  d ^= grid_hash(-20.0, 20.0, n, [](double x) { return det::exp(x); });
  d ^= grid_hash(1e-3, 1e3, n, [](double x) { return det::log(x); }) * 3;
  d ^= grid_hash(-100.0, 100.0, n, [](double x) { return det::sin(x); }) * 5;
  d ^= grid_hash(-100.0, 100.0, n, [](double x) { return det::cos(x); }) * 7;
  d ^= grid_hash(-10.0, 10.0, n, [](double x) { return det::tanh(x); }) * 11;
  d ^= grid_hash(-10.0, 10.0, n, [](double x) { return det::atan2(x, 1.5 - x); }) * 13;
  d ^= grid_hash_f(-100.f, 100.f, n, [](float x) { return det::sin(x); }) * 17;
  d ^= grid_hash_f(-100.f, 100.f, n, [](float x) { return det::cos(x); }) * 19;
  d ^= grid_hash_f(-80.f, 80.f, n, [](float x) { return det::exp(x); }) * 23;
  d ^= grid_hash_f(1e-3f, 1e3f, n, [](float x) { return det::log(x); }) * 29;
  d ^= grid_hash_f(-10.f, 10.f, n, [](float x) { return det::tanh(x); }) * 31;
  d ^= grid_hash_f(-10.f, 10.f, n, [](float x) { return det::atan2(x, 1.5f - x); }) * 37;
  std::printf("erl2d_det %s\n", erl2d::hex64(d).c_str());
  return 0;
}
