#include "sim/world.h"

#include <box2d/box2d.h>

#include <mutex>

#include "core/libm_interpose.h"
#include "sim/terrain.h"

namespace erl2d::sim {
namespace {

constexpr int16 kRobotGroup = -1;  // negative group: fixtures of the robot never collide with each other

}  // namespace

void initialize_box2d_globals() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Two overlapping circles make b2Contact::Create run, which registers the contact types.
    b2World w(b2Vec2(0.0f, -10.0f));
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    b2CircleShape c;
    c.m_radius = 1.0f;
    w.CreateBody(&bd)->CreateFixture(&c, 1.0f);
    w.CreateBody(&bd)->CreateFixture(&c, 1.0f);
    w.Step(1.0f / 60.0f, 1, 1);
  });
}

World::World(const Model& model) : model_(model), inv_dt_(1.0f / model.params.dt) {
  det::ensure_libm_interposed();
  const SimParams& p = model.params;
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, p.gravity));
  world_->SetAllowSleeping(false);  // a sleeping body would freeze a slow gait
  world_->SetContinuousPhysics(true);

  build_terrain(*world_, p, model.ground);  // first body created, as it always was: creation order is part of the bits

  for (const LinkModel& lm : model.links) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(lm.origin.x, lm.origin.y);
    b2Body* body = world_->CreateBody(&bd);
    for (const ShapeModel& s : lm.shapes) {
      b2FixtureDef fd;
      fd.density = 0.0f;  // mass comes from the model (SetMassData below)
      fd.friction = s.friction;
      fd.filter.groupIndex = kRobotGroup;
      b2CircleShape circle;
      b2PolygonShape box;
      if (s.kind == ShapeKind::kCircle) {
        circle.m_p.Set(s.center.x, s.center.y);
        circle.m_radius = s.radius;
        fd.shape = &circle;
      } else {
        box.SetAsBox(s.half_w, s.half_h, b2Vec2(s.center.x, s.center.y), s.angle);
        fd.shape = &box;
      }
      body->CreateFixture(&fd);
    }
    b2MassData md;
    md.mass = lm.mass;
    md.center.Set(lm.com.x, lm.com.y);
    md.I = lm.inertia;
    body->SetMassData(&md);
    links_.push_back(body);
  }

  for (const JointModel& jm : model.joints) {
    b2RevoluteJointDef jd;
    jd.Initialize(links_[jm.parent_link], links_[jm.child_link], b2Vec2(jm.anchor.x, jm.anchor.y));
    jd.enableLimit = jm.limited;
    jd.lowerAngle = jm.lower;
    jd.upperAngle = jm.upper;
    jd.collideConnected = false;
    joints_.push_back(static_cast<b2RevoluteJoint*>(world_->CreateJoint(&jd)));
  }
  for (const MotorModel& mm : model.motors) {
    b2RevoluteJoint* j = joints_[mm.joint];
    j->EnableMotor(true);
    j->SetMaxMotorTorque(mm.max_torque);
    j->SetMotorSpeed(0.0f);
  }
}

World::~World() = default;

void World::set_link_angular_velocity(int link, float omega) { links_[link]->SetAngularVelocity(omega); }

void World::set_motor_speed(int m, float speed) {
  const MotorModel& mm = model_.motors[m];
  joints_[mm.joint]->SetMotorSpeed(model_.joints[mm.joint].sign * speed);
}

void World::step() {
  const SimParams& p = model_.params;
  world_->Step(p.dt, p.velocity_iterations, p.position_iterations);
}

float World::joint_angle(int j) const { return model_.joints[j].sign * joints_[j]->GetJointAngle(); }

float World::joint_speed(int j) const { return model_.joints[j].sign * joints_[j]->GetJointSpeed(); }

float World::motor_torque(int m) const {
  const MotorModel& mm = model_.motors[m];
  return model_.joints[mm.joint].sign * joints_[mm.joint]->GetMotorTorque(inv_dt_);
}

LinkState World::link_state(int link) const {
  const b2Body* b = links_[link];
  const b2Vec2& p = b->GetPosition();
  const b2Vec2& v = b->GetLinearVelocity();
  return {p.x, p.y, b->GetAngle(), v.x, v.y, b->GetAngularVelocity()};
}

float World::root_x() const { return links_[0]->GetPosition().x; }

float World::root_height() const {
  const b2Vec2& p = links_[0]->GetPosition();
  if (model_.ground.terrain == Terrain::kFlat) return p.y;  // the thesis' p_z, bit for bit
  return p.y - model_.ground.height_at(p.x);
}

float World::root_vx() const { return links_[0]->GetLinearVelocity().x; }

int World::ground_contacts() const {
  int n = 0;
  for (const b2Contact* c = world_->GetContactList(); c; c = c->GetNext())
    if (c->IsTouching()) n += c->GetManifold()->pointCount;
  return n;
}

bool World::root_touches_ground() const {
  // Links never collide with each other (kRobotGroup), so every contact of the torso is with the ground.
  for (const b2ContactEdge* e = links_[0]->GetContactList(); e; e = e->next)
    if (e->contact->IsTouching()) return true;
  return false;
}

}  // namespace erl2d::sim
