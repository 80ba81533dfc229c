#pragma once
// Vector arithmetic on morph::Vec2 for the body editor's geometry (double, + - * only, so the
// same bits everywhere).
#include "morph/morphology.h"

namespace erl2d::evo::plane {

inline morph::Vec2 sub(morph::Vec2 p, morph::Vec2 q) { return {p.x - q.x, p.z - q.z}; }
inline morph::Vec2 add(morph::Vec2 p, morph::Vec2 q) { return {p.x + q.x, p.z + q.z}; }
inline morph::Vec2 scale(morph::Vec2 p, double s) { return {p.x * s, p.z * s}; }
inline double dot(morph::Vec2 p, morph::Vec2 q) { return p.x * q.x + p.z * q.z; }

}  // namespace erl2d::evo::plane
