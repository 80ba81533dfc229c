#include "evo/body_names.h"

namespace erl2d::evo {
namespace {

void collect_names(const morph::Body& b, UsedNames& used) {
  used.bodies.insert(b.name);
  if (b.joint) used.joints.insert(b.joint->name);
  for (const morph::Geom& g : b.geoms)
    if (!g.name.empty()) used.geoms.insert(g.name);
  for (const morph::Body& c : b.children) collect_names(c, used);
}

}  // namespace

UsedNames used_names(const morph::Morphology& m) {
  UsedNames used;
  used.joints = {m.root_joints.slide_x, m.root_joints.slide_z, m.root_joints.hinge_y};
  collect_names(m.root, used);
  for (const morph::Motor& mo : m.motors)
    if (!mo.name.empty()) used.motors.insert(mo.name);
  return used;
}

bool segment_name_free(const std::string& name, const UsedNames& used) {
  return !used.bodies.contains(name) && !used.joints.contains(name + "_joint") &&
         !used.geoms.contains(name + "_geom") && !used.motors.contains(name);
}

void use_segment_name(const std::string& name, UsedNames& used) {
  used.bodies.insert(name);
  used.joints.insert(name + "_joint");
  used.geoms.insert(name + "_geom");
  used.motors.insert(name);
}

}  // namespace erl2d::evo
