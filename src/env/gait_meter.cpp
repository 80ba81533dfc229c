#include "env/gait_meter.h"

namespace erl2d::env {

void GaitMeter::start_episode(const WalkerEnv& env) { was_upright_ = env.upright(); }

void GaitMeter::step(const WalkerEnv& env, const StepResult& step) {
  ++steps_;
  height_sum_ += static_cast<double>(env.world().root_height());
  if (env.world().root_touches_ground()) ++contact_steps_;
  const bool upright = env.upright();
  if (upright) ++upright_steps_;
  if (was_upright_ && !upright) ++falls_;
  was_upright_ = upright;
  if (step.terminated) ++terminations_;
}

GaitMeasures GaitMeter::measures() const {
  GaitMeasures m;
  if (steps_ == 0) {
    m.torso_height = m.torso_contact = m.upright = std::numeric_limits<double>::quiet_NaN();
    return m;
  }
  m.torso_height = height_sum_ / steps_;
  m.torso_contact = static_cast<double>(contact_steps_) / steps_;
  m.upright = static_cast<double>(upright_steps_) / steps_;
  m.falls = falls_;
  m.terminations = terminations_;
  return m;
}

}  // namespace erl2d::env
