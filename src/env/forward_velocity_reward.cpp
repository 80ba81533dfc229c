#include "env/forward_velocity_reward.h"

#include "env/squared_torque.h"

namespace erl2d::env {
namespace {

class ForwardVelocity final : public Reward {
 public:
  std::string_view name() const override { return "forward-velocity"; }

  // The arithmetic (order, float) is the one WalkerEnv::Step had before rewards were plug-ins:
  // changing it moves every result.
  float reward(const sim::World& world, const EnvParams& p) const override {
    const float torque2 = squared_torque(world);
    return p.velocity_weight * world.root_vx() - p.torque_cost * torque2 + p.height_weight * world.root_height();
  }
};

}  // namespace

std::unique_ptr<Reward> make_forward_velocity_reward() { return std::make_unique<ForwardVelocity>(); }

}  // namespace erl2d::env
