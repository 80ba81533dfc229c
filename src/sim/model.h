#pragma once
// The compiled, immutable physics model of one morphology (MuJoCo's mjModel role).
//
// Bodies joined without a hinge are merged into one rigid link, so a link is what Box2D
// simulates as one b2Body. Coordinates are Box2D's: x forward, y up (MJCF's z); angles are
// counter-clockwise in radians. A hinge's joint angle q follows the file's axis: for axis
// "0 -1 0" q is the counter-clockwise angle of the child relative to the parent, for "0 1 0"
// its negative (MuJoCo's right-hand rule about +y turns +z toward +x).
//
// Mass: a planar body is a slab of thickness planar_depth, so mass = density * area * depth
// with MJCF's density in kg/m^3 (1000 = water). Capsule areas include both round ends; link
// mass, centre and inertia are computed here exactly (not by Box2D's fixture densities),
// then scaled to <compiler settotalmass> when the file sets it.
#include <string>
#include <vector>

#include "morph/morphology.h"
#include "sim/sim_params.h"
#include "sim/terrain.h"

namespace erl2d::sim {

struct Vec2f {
  float x = 0;  // m
  float y = 0;  // m
};

enum class ShapeKind { kCircle, kBox };

// One Box2D fixture in its link's frame. A capsule becomes a box and two circles.
struct ShapeModel {
  ShapeKind kind = ShapeKind::kCircle;
  Vec2f center;        // in the link frame, m
  float radius = 0;    // circle radius, m
  float half_w = 0;    // box half width along its own x, m
  float half_h = 0;    // box half height along its own y, m
  float angle = 0;     // box rotation, rad (counter-clockwise)
  float friction = 1;  // Coulomb coefficient
};

struct LinkModel {
  std::string name;            // name of the first body of the link
  int parent = -1;             // parent link index, -1 for the root
  Vec2f origin;                // world position of the link frame at rest, m
  std::vector<ShapeModel> shapes;
  float mass = 0;              // kg
  Vec2f com;                   // centre of mass in the link frame, m
  float inertia = 0;           // rotational inertia about the link origin, kg m^2
};

struct JointModel {
  std::string name;
  int parent_link = 0;         // link index of the parent side
  int child_link = 0;          // link index of the child side (the link this hinge starts)
  Vec2f anchor;                // world anchor at rest, m
  float sign = 1;              // q = sign * (Box2D child angle - parent angle)
  bool limited = true;
  float lower = 0, upper = 0;  // Box2D angle limits, rad (already converted by sign)
};

struct MotorModel {
  std::string name;
  int joint = 0;               // index into Model::joints
  float max_torque = 0;        // bound of the motor torque, N m (gear * ctrl_max)
};

struct Model {
  SimParams params;
  std::vector<LinkModel> links;    // links[0] is the root (torso) link
  std::vector<JointModel> joints;  // hinges in depth-first file order
  std::vector<MotorModel> motors;  // in actuator order = action order
  float total_mass = 0;            // kg
  float stand_height = 0;          // torso origin height above the body's lowest point at its start pose (joint
                                   // angles 0), m: where the torso stands when that pose rests on level ground
                                   // (Hopper 1.21, AntWalker 0.75); read by the standing-height reward
  Ground ground;                   // the terrain its worlds stand on (sim/terrain.h)
};

// Compiles a validated morphology; throws InputError for geometry Box2D cannot represent.
// `terrain_seed` keys the rough terrain's stream: a trial passes its trial seed (so every
// individual of a trial walks on the same ground); the other terrains ignore it.
Model compile(const morph::Morphology& m, const SimParams& params, std::uint64_t terrain_seed = 0);

}  // namespace erl2d::sim
