#include "golden/det_math_golden.h"

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "core/det_math.h"
#include "golden/build_stamp.h"

namespace erl2d::golden {
namespace {

// n points lo, lo + step, ... computed in double with one multiply and one add each, then
// rounded to T: the same inputs on every machine.
template <class T>
std::vector<T> grid(double lo, double step, int n) {
  std::vector<T> v;
  for (int i = 0; i < n; ++i) v.push_back(static_cast<T>(lo + step * i));
  return v;
}

template <class T>
std::vector<T> with(std::vector<T> v, std::initializer_list<double> extra) {
  for (double x : extra) v.push_back(static_cast<T>(x));
  return v;
}

template <class T>
Section function_table(const char* name, Kind kind) {
  Section s{name, {{"function", Kind::kText, true}, {"x", kind, true}, {"y", kind, true}, {"value", kind}}, {}, {}};
  auto cell = [kind](T v) { return kind == Kind::kF32 ? f32_cell(static_cast<float>(v)) : f64_cell(static_cast<double>(v)); };
  auto unary = [&](const char* f, const std::vector<T>& xs, const std::function<T(T)>& fn) {
    for (T x : xs) s.add({text_cell(f), cell(x), cell(T(0)), cell(fn(x))});
  };
  // Trigonometry: a dense period either side of 0, then arguments that need range reduction.
  const std::vector<T> trig = with(grid<T>(-12.0, 0.7501, 33), {0.0, -0.0, 1e-8, 100.1, 1000.3, 12345.678, -3e4, 1e6});
  unary("sin", trig, [](T x) { return det::sin(x); });
  unary("cos", trig, [](T x) { return det::cos(x); });
  unary("sincos.sin", trig, [](T x) { T s, c; det::sincos(x, &s, &c); return s; });
  unary("sincos.cos", trig, [](T x) { T s, c; det::sincos(x, &s, &c); return c; });
  // exp: both tails, including overflow to inf and results in the subnormal range.
  unary("exp", with(grid<T>(-30.0, 1.8751, 33), {0.0, 88.5, 89.0, -103.0, 700.0, -740.0}), [](T x) { return det::exp(x); });
  // log: 1.3 * 2^-39 .. 1.3 * 2^39 in steps of 2^3 (ldexp is exact), and zero (-inf).
  std::vector<T> logs;
  for (int k = -13; k <= 13; ++k) logs.push_back(static_cast<T>(std::ldexp(1.3, 3 * k)));
  unary("log", with(logs, {1.0, 0.1, 0.3, 1e-30, 0.0}), [](T x) { return det::log(x); });
  unary("tanh", with(grid<T>(-8.0, 0.5001, 33), {0.0, -0.0, 1e-6, 20.0, -20.0}), [](T x) { return det::tanh(x); });
  // atan2 on every quadrant and axis, signed zeros included.
  const double ys[] = {-3.0, -1.0, -0.5, -0.0, 0.0, 0.5, 1.0, 3.0};
  for (double y : ys)
    for (double x : ys) s.add({text_cell("atan2"), cell(static_cast<T>(x)), cell(static_cast<T>(y)),
                               cell(det::atan2(static_cast<T>(y), static_cast<T>(x)))});
  return s;
}

}  // namespace

GoldenFile make_det_math_golden() {
  GoldenFile g;
  g.name = "det_math";
  g.set_meta("what", "det:: sin cos sincos exp log tanh atan2 (src/core/det_math.h) on a fixed grid; atan2 takes (y, x)");
  g.set_meta("command", "erl2d golden golden --write (tools/update-golden)");
  stamp_build(g);
  g.sections.push_back(function_table<float>("float", Kind::kF32));
  g.sections.push_back(function_table<double>("double", Kind::kF64));
  return g;
}

}  // namespace erl2d::golden
