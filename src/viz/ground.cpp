#include "viz/ground.h"

#include <algorithm>

namespace erl2d::viz {

std::vector<GroundPoint> ground_profile(const sim::Ground& g, float x0, float x1) {
  std::vector<GroundPoint> out{{x0, g.height_at(x0)}};
  for (std::size_t i = 0; i < g.x.size(); ++i)
    if (g.x[i] > x0 && g.x[i] < x1) out.push_back({g.x[i], g.y[i]});
  out.push_back({x1, g.height_at(x1)});
  return out;
}

float ground_low(const sim::Ground& g, float x0, float x1) {
  float lo = 0;  // the start's level is always in the picture
  for (const GroundPoint& p : ground_profile(g, x0, x1)) lo = std::min(lo, p.y);
  return lo;
}

float ground_high(const sim::Ground& g, float x0, float x1) {
  float hi = 0;
  for (const GroundPoint& p : ground_profile(g, x0, x1)) hi = std::max(hi, p.y);
  return hi;
}

}  // namespace erl2d::viz
