#include "evo/body_sites.h"

namespace erl2d::evo {

namespace {

void collect(const morph::Body& b, std::vector<std::size_t>& path, morph::Vec2 origin,
             std::vector<BodySite>& out) {
  out.push_back({path, &b, origin});
  for (std::size_t i = 0; i < b.children.size(); ++i) {
    const morph::Body& c = b.children[i];
    path.push_back(i);
    collect(c, path, {origin.x + c.pos.x, origin.z + c.pos.z}, out);
    path.pop_back();
  }
}

}  // namespace

std::vector<BodySite> body_sites(const morph::Morphology& m) {
  std::vector<BodySite> out;
  std::vector<std::size_t> path;
  // Root-relative: the root's own pos only places the whole body in the world.
  collect(m.root, path, {0, 0}, out);
  return out;
}

morph::Body& body_at(morph::Morphology& m, const std::vector<std::size_t>& path) {
  morph::Body* b = &m.root;
  for (std::size_t i : path) b = &b->children.at(i);
  return *b;
}

}  // namespace erl2d::evo
