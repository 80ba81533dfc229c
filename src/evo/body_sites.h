#pragma once
// The bodies of a morphology tree as a flat list in tree order (pre-order, children in file
// order), each with the path that finds it again in a copy of the tree and its origin.
#include <cstddef>
#include <vector>

#include "morph/morphology.h"

namespace erl2d::evo {

struct BodySite {
  std::vector<std::size_t> path;  // child indices from the root (empty = the root)
  const morph::Body* body;        // the body in the tree it was taken from (valid while that tree is unchanged)
  morph::Vec2 origin;             // body origin relative to the root body's origin, m (body frames are not rotated)
};

// Every body of m, root first, in pre-order.
std::vector<BodySite> body_sites(const morph::Morphology& m);

// The body at path in m (path from a BodySite of a tree equal to m).
morph::Body& body_at(morph::Morphology& m, const std::vector<std::size_t>& path);

}  // namespace erl2d::evo
