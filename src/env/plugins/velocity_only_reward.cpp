// Example reward plug-in, registered as "velocity-only" (env/plugins/plugins.def):
//   r_t = velocity_weight * v_x - torque_cost * |u_t|^2
// The thesis' reward without its height term. That term pays about 0.5 per step for standing
// still, so without it the return measures walking alone (and a body that falls loses nothing).
#include <memory>

#include "env/reward.h"

namespace erl2d::env {
namespace {

class VelocityOnly final : public Reward {
 public:
  std::string_view name() const override { return "velocity-only"; }

  float reward(const sim::World& world, const EnvParams& p) const override {
    float torque2 = 0.0f;
    for (int m = 0; m < static_cast<int>(world.model().motors.size()); ++m) {
      const float u = world.motor_torque(m);
      torque2 += u * u;
    }
    return p.velocity_weight * world.root_vx() - p.torque_cost * torque2;
  }
};

}  // namespace

std::unique_ptr<Reward> make_velocity_only_reward() { return std::make_unique<VelocityOnly>(); }

}  // namespace erl2d::env
