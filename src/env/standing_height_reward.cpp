#include "env/standing_height_reward.h"

#include <algorithm>

#include "env/squared_torque.h"

namespace erl2d::env {
namespace {

class StandingHeight final : public Reward {
 public:
  std::string_view name() const override { return "standing-height"; }

  // forward-velocity's arithmetic (order, float), with p_z divided by h_stand.
  float reward(const sim::World& world, const EnvParams& p) const override {
    const float torque2 = squared_torque(world);
    const float h_stand = std::max(world.model().stand_height, kMinStandHeight);
    return p.velocity_weight * world.root_vx() - p.torque_cost * torque2 +
           p.height_weight * (world.root_height() / h_stand);
  }
};

}  // namespace

std::unique_ptr<Reward> make_standing_height_reward() { return std::make_unique<StandingHeight>(); }

}  // namespace erl2d::env
