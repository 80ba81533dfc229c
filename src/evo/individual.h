#pragma once
// One member of an evolving population: a body plus the bookkeeping AFPO needs.
//
// The controller is not here: evo knows bodies only (it links morph and core). The experiment
// keeps each individual's learner state beside it, keyed by `id`.
#include <cstdint>

#include "morph/morphology.h"

namespace erl2d::evo {

struct Individual {
  std::uint64_t id = 0;          // unique within a trial, assigned in creation order
  std::int64_t parent_id = -1;   // id of the parent, -1 for the initial population
  int age = 0;                   // generations survived (AFPO age), 0 for a new individual
  morph::Morphology morphology;  // the body
  double fitness = 0;            // set from outside after evaluation, m (final torso x); NaN = failed, sorts below everything
};

}  // namespace erl2d::evo
