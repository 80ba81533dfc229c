#include "env/walker_env.h"

#include <algorithm>

#include "core/det_math.h"
#include "core/error.h"
#include "env/reward_registry.h"

namespace erl2d::env {
namespace {

constexpr int kTorsoObs = 6;  // height, sin angle, cos angle, vx, vz, omega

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
  observe();
  return r;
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

}  // namespace erl2d::env
