#pragma once
// The shipped bodies the tests load, and a body looked up by its name in a tree.
#include <string>

#include "morph/mjcf_reader.h"
#include "morph/morphology.h"

namespace erl2d::test {

// morphologies/antwalker.xml: the thesis' baseline body.
inline const std::string kAntWalker = ERL2D_SOURCE_DIR "/morphologies/antwalker.xml";

// morphologies/FILE (one of the shipped bodies), read with the default limits.
inline morph::Morphology shipped_body(const std::string& file) {
  return morph::read_morphology(std::string(ERL2D_SOURCE_DIR) + "/morphologies/" + file);
}

// The body named `name` in the tree under `b` (nullptr when there is none).
inline const morph::Body* find_body(const morph::Body& b, const std::string& name) {
  if (b.name == name) return &b;
  for (const morph::Body& c : b.children)
    if (const morph::Body* f = find_body(c, name)) return f;
  return nullptr;
}

}  // namespace erl2d::test
