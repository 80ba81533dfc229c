#include "env/walker_env.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/det_math.h"
#include "core/error.h"
#include "env/reward_registry.h"

namespace erl2d::env {
namespace {

constexpr int kTorsoObs = 6;  // height, sin angle, cos angle, vx, vz, omega
constexpr float kUprightTilt = 0.785398163f;  // pi / 4: the upright rule without a healthy angle range

// Clips to [-1, 1]; NaN becomes 0, so a broken policy cannot poison the physics.
float clip_action(float a) {
  if (a > 1.0f) return 1.0f;
  if (a < -1.0f) return -1.0f;
  return a == a ? a : 0.0f;
}

}  // namespace

WalkerEnv::WalkerEnv(const sim::Model& model, const EnvParams& params)
    : model_(model),
      params_(params),
      reward_(make_reward(params.reward)),
      act_dim_(static_cast<int>(model.motors.size())),
      obs_dim_(2 * static_cast<int>(model.joints.size()) + act_dim_ + (params.observe_torso ? kTorsoObs : 0)) {
  validate(params_);
  if (act_dim_ == 0) throw InputError("the morphology has no motors: the walker task needs at least one");
  obs_.assign(obs_dim_, 0.0f);
  prev_action_.assign(act_dim_, 0.0f);
}

std::span<const float> WalkerEnv::Reset(Stream& rng) {
  world_.reset();  // free the old Box2D world before building the new one
  world_ = std::make_unique<sim::World>(model_);
  const float n = params_.reset_noise;
  for (int l = 0; l < static_cast<int>(model_.links.size()); ++l)
    world_->set_link_angular_velocity(l, static_cast<float>(rng.uniform(-n, n)));
  std::fill(prev_action_.begin(), prev_action_.end(), 0.0f);
  steps_ = 0;
  start_angle_ = world_->link_state(0).angle;
  observe();
  return obs_;
}

StepResult WalkerEnv::Step(std::span<const float> action) {
  const float max_speed = model_.params.max_motor_speed;
  for (int m = 0; m < act_dim_; ++m) {
    const float a = clip_action(action[m]);
    prev_action_[m] = a;
    world_->set_motor_speed(m, a * max_speed);
  }
  world_->step();
  ++steps_;
  StepResult r;
  r.reward = reward_->reward(*world_, params_);
  r.truncated = steps_ >= params_.episode_steps;
  if (params_.has_health_rule()) {
    r.healthy = healthy();
    r.terminated = params_.terminate_when_unhealthy && !r.healthy;
  }
  // Only when set: the thesis' reward keeps its bits (x + 0 is not always x: -0 + 0 is +0).
  if (params_.healthy_reward != 0.0f && r.healthy) r.reward += params_.healthy_reward;
  observe();
  return r;
}

float WalkerEnv::torso_tilt() const { return world_->link_state(0).angle - start_angle_; }

bool WalkerEnv::upright() const {
  const float tilt = torso_tilt();
  if (!params_.healthy_angle_range.unbounded()) return params_.healthy_angle_range.contains(tilt);
  return tilt >= -kUprightTilt && tilt <= kUprightTilt;
}

bool WalkerEnv::healthy() const {
  const sim::LinkState torso = world_->link_state(0);
  if (!params_.healthy_z_range.contains(world_->root_height())) return false;
  const float tilt = torso_tilt();
  if (!params_.healthy_angle_range.contains(tilt)) return false;
  const ValueRange& s = params_.healthy_state_range;
  if (s.unbounded()) return true;
  // Gymnasium's state_vector() without the root's x and z: the tilt, the joint angles, then the
  // velocities (torso vx, vz, omega and the joint speeds).
  if (!s.contains(tilt) || !s.contains(torso.vx) || !s.contains(torso.vy) || !s.contains(torso.omega)) return false;
  for (int j = 0; j < static_cast<int>(model_.joints.size()); ++j)
    if (!s.contains(world_->joint_angle(j)) || !s.contains(world_->joint_speed(j))) return false;
  return true;
}

void WalkerEnv::observe() {
  const int nj = static_cast<int>(model_.joints.size());
  for (int j = 0; j < nj; ++j) {
    obs_[j] = world_->joint_angle(j);
    obs_[nj + j] = world_->joint_speed(j);
  }
  std::copy(prev_action_.begin(), prev_action_.end(), obs_.begin() + 2 * nj);
  if (params_.observe_torso) {
    const sim::LinkState torso = world_->link_state(0);
    float* o = obs_.data() + 2 * nj + act_dim_;
    o[0] = world_->root_height();  // torso.y on flat ground; above the ground under it otherwise
    det::sincos(torso.angle, &o[1], &o[2]);
    o[3] = torso.vx;
    o[4] = torso.vy;
    o[5] = torso.omega;
  }
}

SignalNames signal_names(const sim::Model& model, const EnvParams& params) {
  SignalNames n;
  for (const char* what : {"q ", "dq "})
    for (const sim::JointModel& j : model.joints) n.observation.push_back(what + j.name);
  std::vector<int> on_joint(model.joints.size(), 0);
  for (const sim::MotorModel& m : model.motors) {
    const int k = ++on_joint[static_cast<std::size_t>(m.joint)];
    n.action.push_back("on " + model.joints[static_cast<std::size_t>(m.joint)].name + (k > 1 ? fmt::format(" #{}", k) : ""));
  }
  for (const std::string& a : n.action) n.observation.push_back("last action " + a);
  if (params.observe_torso)
    for (const char* t : {"height", "sin", "cos", "vx", "vz", "omega"}) n.observation.push_back(std::string("torso ") + t);
  static_assert(kTorsoObs == 6);
  return n;
}

}  // namespace erl2d::env
