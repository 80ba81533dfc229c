#include "nn/grad_clip.h"

namespace erl2d::nn {
namespace {

template <class T>
void add_squares_impl(std::span<const T> t, std::array<double, 4>& acc) {
  double a[4] = {acc[0], acc[1], acc[2], acc[3]};  // locals: no aliasing with t
  const std::size_t n = t.size();
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4)
    for (std::size_t lane = 0; lane < 4; ++lane) {
      const double x = static_cast<double>(t[i + lane]);
      a[lane] += x * x;
    }
  for (std::size_t lane = 0; i < n; ++i, ++lane) {
    const double x = static_cast<double>(t[i]);
    a[lane] += x * x;
  }
  for (std::size_t lane = 0; lane < 4; ++lane) acc[lane] = a[lane];
}

}  // namespace

void add_squares(std::span<const float> t, std::array<double, 4>& acc) { add_squares_impl(t, acc); }
void add_squares(std::span<const double> t, std::array<double, 4>& acc) { add_squares_impl(t, acc); }

void scale(std::span<float> t, double c) {
  const float cf = static_cast<float>(c);
  for (float& x : t) x *= cf;
}
void scale(std::span<double> t, double c) {
  for (double& x : t) x *= c;
}

}  // namespace erl2d::nn
