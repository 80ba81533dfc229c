#include "morph/without_locations.h"

namespace erl2d::morph {

namespace {
void clear(Body& b) {
  b.line = 0;
  if (b.joint) b.joint->line = 0;
  for (Geom& g : b.geoms) g.line = 0;
  for (Body& c : b.children) clear(c);
}
}  // namespace

Morphology without_locations(Morphology m) {
  m.source.clear();
  clear(m.root);
  for (Motor& mo : m.motors) mo.line = 0;
  return m;
}

}  // namespace erl2d::morph
