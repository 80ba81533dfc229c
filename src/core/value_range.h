#pragma once
// A closed interval of a config key, written [lo, hi] in TOML (either end may be -inf or inf):
// Gymnasium's healthy_z_range and its kin. The default, [-inf, inf], holds every number.
#include <limits>

namespace erl2d {

struct ValueRange {
  float lo = -std::numeric_limits<float>::infinity();  // smallest value inside
  float hi = std::numeric_limits<float>::infinity();   // largest value inside

  // NaN is outside every range (a state that is not a number is never healthy).
  bool contains(float v) const { return v >= lo && v <= hi; }
  // True for the default: no bound at all.
  bool unbounded() const {
    return lo == -std::numeric_limits<float>::infinity() && hi == std::numeric_limits<float>::infinity();
  }
};

}  // namespace erl2d
