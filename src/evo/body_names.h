#pragma once
// The names a morphology already uses, one ordered set per kind (morph::validate wants each
// kind unique on its own), for operators that name new segments.
#include <set>
#include <string>

#include "morph/morphology.h"

namespace erl2d::evo {

struct UsedNames {
  std::set<std::string> bodies;  // every body name
  std::set<std::string> joints;  // hinge names and the three root joint names
  std::set<std::string> geoms;   // named geoms
  std::set<std::string> motors;  // named motors
};

UsedNames used_names(const morph::Morphology& m);

// Whether a new segment can be called `name`: the body, its hinge "<name>_joint", its geom
// "<name>_geom" and its motor "<name>" are all unused.
bool segment_name_free(const std::string& name, const UsedNames& used);

// Marks those four names used.
void use_segment_name(const std::string& name, UsedNames& used);

}  // namespace erl2d::evo
