#pragma once
// The mutation interface: a child body made from a parent body.
//
// Operators are looked up by name (evo/registry.h, config key experiment.mutation); see
// docs/evolution.md for the built-in one and how to add one.
#include <string>
#include <string_view>

#include "core/rng.h"
#include "morph/morphology.h"

namespace erl2d::evo {

struct MutationResult {
  morph::Morphology child;  // the new body; passes morph::validate
  std::string description;  // what changed, e.g. "add front_upper_shin_ext1 to front_upper_shin"
                            // or "remove back_lower_thigh (2 bodies, 2 motors)"
};

class Mutation {
 public:
  virtual ~Mutation() = default;
  // The name it is registered under (the value of experiment.mutation).
  virtual std::string_view name() const = 0;
  // A child of parent (which must pass morph::validate under limits). Deterministic: the same
  // parent and the same stream state give the same child bytes (morph::write_morphology).
  virtual MutationResult mutate(const morph::Morphology& parent, Stream& rng,
                                const morph::MorphLimits& limits) const = 0;
};

}  // namespace erl2d::evo
