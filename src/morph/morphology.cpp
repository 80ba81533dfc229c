#include "morph/morphology.h"

namespace erl2d::morph {

int count_segments(const Body& root) {
  int n = 1;
  for (const Body& c : root.children) n += count_segments(c);
  return n;
}

double to_radians(const Morphology& m, double value) {
  return m.degrees ? value * (3.141592653589793238462643383279502884 / 180.0) : value;
}

}  // namespace erl2d::morph
