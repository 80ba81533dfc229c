#pragma once
// The in-memory morphology tree: what a planar-MJCF file says, after defaults are applied.
//
// Everything lies in MuJoCo's x-z plane (x forward, z up); the y axis points into the picture.
// Values are kept exactly as the file states them (lengths in metres, angles in the file's
// unit) so that writing a tree back gives the same numbers; sim compiles the tree into a
// Box2D model. A tree is produced by read_morphology() and checked by validate().
#include <concepts>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/config_field.h"

namespace erl2d::morph {

// A point or direction in the x-z plane (metres).
struct Vec2 {
  double x = 0;  // along +x (forward), m
  double z = 0;  // along +z (up), m
  bool operator==(const Vec2&) const = default;
};

enum class GeomType { kCapsule, kSphere, kBox };

// One collision/mass shape, in its body's frame.
struct Geom {
  std::string name;                 // optional; unique among geoms when given
  GeomType type = GeomType::kCapsule;
  Vec2 from, to;                    // capsule axis end points (capsule only), m
  Vec2 pos;                         // centre (sphere, box), m
  double angle = 0;                 // box rotation about +y, in the file's angle unit
  double radius = 0.05;             // capsule or sphere radius, m; typical 0.03-0.3
  double half_x = 0, half_z = 0;    // box half extents along its own x and z, m
  double half_y = 0;                // box half extent along y (depth, out of the plane), m; only mass depends on it
  double density = 1000;            // kg/m^3 (MuJoCo's unit; sim maps it to 2D, see sim/model.h)
  double friction = 1.0;            // Coulomb friction against the ground; typical 0.5-2
  int line = 0;                     // source line, 0 when not read from a file
  bool operator==(const Geom&) const = default;
};

// A hinge about the y axis between a body and its parent.
struct Joint {
  std::string name;                 // required, unique among joints
  int axis_sign = 1;                // +1 for axis "0 1 0", -1 for "0 -1 0"
  Vec2 pos;                         // anchor in the body's frame, m
  bool limited = true;              // whether range applies
  double range_lo = -30, range_hi = 30;  // joint limits in the file's angle unit (lo <= hi)
  int line = 0;
  bool operator==(const Joint&) const = default;
};

// A torque motor on one hinge; erl2d drives it as a velocity servo with bounded torque.
struct Motor {
  std::string name;                 // optional
  std::string joint;                // name of the hinge it drives (must exist)
  double gear = 150;                // torque per unit control, N m; typical 50-300
  double ctrl_max = 1;              // symmetric <motor ctrlrange="-c c">: max torque = gear * c
  int line = 0;
  bool operator==(const Motor&) const = default;
};

// One body segment: its shapes, at most one hinge to its parent, and its children.
// A body with no hinge is welded to its parent.
struct Body {
  std::string name;                 // required, unique among bodies
  Vec2 pos;                         // origin relative to the parent body's origin, m
  std::vector<Geom> geoms;          // at least one
  std::optional<Joint> joint;       // hinge to the parent; none = fixed to the parent
  std::vector<Body> children;
  int line = 0;
  bool operator==(const Body&) const = default;
};

// The planar root joints that make the root body free in the plane (as Gymnasium's Hopper).
struct RootJoints {
  std::string slide_x = "rootx";    // slide along x
  std::string slide_z = "rootz";    // slide along z
  std::string hinge_y = "rooty";    // rotation about y
  bool operator==(const RootJoints&) const = default;
};

struct Morphology {
  std::string model = "robot";      // <mujoco model="...">
  std::string description;          // the comment before <mujoco>, kept when writing back
  bool degrees = true;              // <compiler angle="degree|radian">; MuJoCo's default is degree
  double total_mass = 0;            // <compiler settotalmass>, kg; 0 = masses from densities
  RootJoints root_joints;
  Body root;                        // the torso; its pos is its initial position in the world
  std::vector<Motor> motors;        // actuator order = action order
  std::string source;               // file it was read from (for messages), empty if built in code
  bool operator==(const Morphology&) const = default;
};

// Limits applied while reading and validating; a file past a limit is refused with a message
// that names the limit and its config key.
struct MorphLimits {
  int max_segments = 64;            // bodies in the tree (config key morph.max_segments)
  std::size_t max_file_bytes = 4u << 20;  // largest morphology file read, bytes
};

// The keys of config section [morph], in file order (core/config_field.h).
template <class P, class V>
  requires std::same_as<std::remove_const_t<P>, MorphLimits>
void visit_fields(P& p, V&& v) {
  v(FieldInfo{"max_segments", "segments"}, p.max_segments);
  v(FieldInfo{"max_file_bytes", "bytes"}, p.max_file_bytes);
}

// Counts every body in the tree (the root included).
int count_segments(const Body& root);

// Angle in radians of a value stated in the morphology's angle unit.
double to_radians(const Morphology& m, double value);

}  // namespace erl2d::morph
