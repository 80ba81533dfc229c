#pragma once
// What the body pictures share: a point, a link-frame point placed in the world, and the colours
// of the links (cycled). Rendering only: std::cos/std::sin are fine here, nothing simulated reads them.
#include <cmath>

#include "sim/world.h"

namespace erl2d::viz {

struct Pt {
  float x, y;  // world position, m
};

// World position of a point given in a link frame, for a link at (x, y, angle).
inline Pt to_world(const sim::LinkState& s, float lx, float ly) {
  const float c = std::cos(s.angle), sn = std::sin(s.angle);
  return {s.x + c * lx - sn * ly, s.y + sn * lx + c * ly};
}

inline constexpr const char* kLinkColours[] = {"#c0504d", "#4f81bd", "#9bbb59", "#8064a2", "#f79646", "#4bacc6"};

}  // namespace erl2d::viz
