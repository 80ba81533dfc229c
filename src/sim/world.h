#pragma once
// The mutable physics state of one episode (MuJoCo's mjData role): a Box2D world built from a
// Model at its rest pose. Reads the model, never changes it. Built anew for every episode, so
// no solver state carries over between episodes (and snapshots need none).
#include <memory>
#include <span>
#include <vector>

#include "sim/model.h"

class b2World;
class b2Body;
class b2RevoluteJoint;

namespace erl2d::sim {

// Kinematic state of one link, Box2D frame.
struct LinkState {
  float x = 0, y = 0;    // link origin position, m
  float angle = 0;       // rad, counter-clockwise
  float vx = 0, vy = 0;  // velocity of the centre of mass, m/s
  float omega = 0;       // angular velocity, rad/s
};

// Box2D 2.4 fills its contact-function table lazily on the first contact, a global write that
// two threads could race on; call this once before worker threads step worlds (idempotent).
void initialize_box2d_globals();

class World {
 public:
  explicit World(const Model& model);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Sets one link's angular velocity (used for initial-state noise at reset).
  void set_link_angular_velocity(int link, float omega);
  // Target speed of motor m in the joint's q convention, rad/s; clamped by nothing here.
  void set_motor_speed(int m, float speed);
  // One physics step of model.params.dt.
  void step();

  float joint_angle(int j) const;     // q, rad
  float joint_speed(int j) const;     // dq/dt, rad/s
  float motor_torque(int m) const;    // torque applied in the last step, N m (q convention)
  LinkState link_state(int link) const;
  float root_x() const;               // torso link origin x, m (the fitness)
  float root_height() const;          // torso link origin height above the ground under it, m (on
                                      // flat ground its y; else y - model.ground.height_at(x))
  float root_vx() const;              // torso centre-of-mass x velocity, m/s
  int ground_contacts() const;        // touching robot-ground contact points now
  bool root_touches_ground() const;   // whether the torso link touches the ground now (a gait measure)

  const Model& model() const { return model_; }
  b2World& box2d() { return *world_; }  // for benchmarks and tests that step it raw

 private:
  const Model& model_;
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> links_;
  std::vector<b2RevoluteJoint*> joints_;
  float inv_dt_;
};

}  // namespace erl2d::sim
