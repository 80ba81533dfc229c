#pragma once
// The masses a body file gives a 3D MJCF solver such as MuJoCo, computed from the tree: each
// geom is the solid the file describes (a capsule's volume is pi r^2 L + 4/3 pi r^3, a sphere's
// 4/3 pi r^3, a box's 8 hx hy hz), times its density, summed per body and scaled to
// <compiler settotalmass> when the file sets it, as MuJoCo's compiler does.
//
// This is not the mass erl2d simulates: sim's planar links are slabs of depth sim.planar_depth
// (sim/model.h). It is what lets an outside 3D solver check that erl2d reads the geometry of a
// file (sizes, end points, densities, which body a geom belongs to) as that solver does:
// `erl2d check` prints it, and tests/mujoco compares it with MuJoCo's body masses.
#include <string>
#include <vector>

#include "morph/morphology.h"

namespace erl2d::morph {

struct SolidBodyMass {
  std::string body;  // the body's name
  double mass = 0;   // kg, settotalmass applied
};

// Every body of the tree in document order (depth first, the root first).
std::vector<SolidBodyMass> solid_body_masses(const Morphology& m);

// Their sum (settotalmass itself when the file sets it, up to rounding).
double solid_mass(const Morphology& m);

}  // namespace erl2d::morph
