#pragma once
// Lamarckian inheritance (experiment.inheritance = "lamarckian", docs/evolution.md
// "Inheritance"): a mutant starts from its parent's trained controller instead of a fresh one
// (the thesis' Darwinian rule). A hinge or motor is the same one in parent and child when the
// body editor's name is the same (add, remove, reshape and grow-limb name every new segment
// anew, so a copied limb's joints start fresh); env::signal_names lists the observation and
// action entries by those names, and rl::inherit_learner moves the weights by them.
#include <cstdint>

#include "exp/config.h"
#include "morph/morphology.h"
#include "rl/learner_inheritance.h"
#include "rl/learner_state.h"

namespace erl2d::exp {

// Where each entry of the child's observation and action vectors comes from in the parent's.
struct SignalSources {
  rl::EntrySource observation;
  rl::EntrySource action;
  int kept_motors = 0;  // motors the child keeps from its parent
};
SignalSources signal_sources(const morph::Morphology& parent, const morph::Morphology& child, const Config& config);

// The controller `controller` of child `child_id` (trial seed `seed`) starts with: the parent's
// trained learner moved onto the child's body, over the fresh learner the child would get
// without inheritance (its own streams: exp/learner_registry.h's make_learner).
rl::LearnerState inherited_learner(const Config& config, const morph::Morphology& parent,
                                   const morph::Morphology& child, const rl::LearnerState& parent_learner,
                                   std::uint64_t seed, std::uint64_t child_id, int controller);
// The same from the signal sources of parent and child (signal_sources), which a child's K
// controllers share: the bodies are compiled once per child, not once per controller.
rl::LearnerState inherited_learner(const Config& config, const SignalSources& sources,
                                   const rl::LearnerState& parent_learner, std::uint64_t seed, std::uint64_t child_id,
                                   int controller);

}  // namespace erl2d::exp
