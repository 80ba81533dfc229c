#pragma once
// The ground line of the pictures: the model's terrain profile (sim/terrain.h) over a range of x.
#include <vector>

#include "sim/terrain.h"

namespace erl2d::viz {

struct GroundPoint {
  float x = 0, y = 0;  // m
};

// The profile over [x0, x1]: its height at x0, every vertex strictly inside, its height at x1.
std::vector<GroundPoint> ground_profile(const sim::Ground& g, float x0, float x1);

// The lowest and highest ground over [x0, x1], m (0 and 0 on flat ground).
float ground_low(const sim::Ground& g, float x0, float x1);
float ground_high(const sim::Ground& g, float x0, float x1);

}  // namespace erl2d::viz
