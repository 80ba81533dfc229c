#pragma once
// Planar capsule geometry for the mutation editor: overlap tests and the lowest point of a body.
//
// Only +, -, *, / and std::sqrt (correctly rounded) are used, except det::sincos for boxes that
// are rotated: the same bits on every x86-64 machine.
#include "morph/morphology.h"

namespace erl2d::evo {

// A segment swept by a disc: every shape of a morphology is one for overlap tests.
struct Capsule {
  morph::Vec2 a;      // one end of the axis, m
  morph::Vec2 b;      // the other end (equal to a for a sphere), m
  double radius = 0;  // m
};

// A box geom's own x and z axes in its body's frame (a rotation by theta about +y maps local +z
// to (sin, cos) and local +x to (cos, -sin)); degrees: the morphology's angle unit.
void box_axes(const morph::Geom& g, bool degrees, morph::Vec2& ux, morph::Vec2& uz);

// Shortest distance between segments a0-a1 and b0-b1 (either may have zero length), m.
double segment_distance(morph::Vec2 a0, morph::Vec2 a1, morph::Vec2 b0, morph::Vec2 b1);

// Whether two capsules overlap: axis distance < r1 + r2 - 1e-9 (touching is not overlapping).
bool capsules_overlap(const Capsule& p, const Capsule& q);

// The capsule standing for geom g of a body whose origin is at `origin` (m): a capsule as it is,
// a sphere as a zero-length capsule, a box as a capsule along its longer half axis (end points
// at the centre +- that half extent) with the shorter half extent as radius. degrees: the
// morphology's angle unit (for a box's angle).
Capsule geom_capsule(const morph::Geom& g, morph::Vec2 origin, bool degrees);

// The lowest z of any geom of m at rest (joint angles 0), in world coordinates, m: capsule end
// points and sphere centres minus the radius, box corners; body positions accumulated from the
// root's pos.
double lowest_point(const morph::Morphology& m);

// Shifts the root body's z so that lowest_point(m) is `clearance` m above the ground (z = 0), to
// within rounding; nothing else changes.
void rest_on_ground(morph::Morphology& m, double clearance);

}  // namespace erl2d::evo
