#include "env/reward_registry.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.h"
#include "env/forward_velocity_reward.h"
#include "env/standing_height_reward.h"

namespace erl2d::env {

// The plug-ins' factories, declared from their registration lines.
#define ERL2D_REWARD(name, factory) std::unique_ptr<Reward> factory();
#include "env/plugins/plugins.def"
#undef ERL2D_REWARD

namespace {

struct RewardEntry {
  const char* name;                    // value of env.reward
  std::unique_ptr<Reward> (*make)();   // factory, defined in the reward's own file
};

// Built-ins first, then the plug-ins in plugins.def order. Never rename one: configs name them.
constexpr RewardEntry kRewards[] = {
    {"forward-velocity", make_forward_velocity_reward},
    {"standing-height", make_standing_height_reward},
#define ERL2D_REWARD(name, factory) {name, factory},
#include "env/plugins/plugins.def"
#undef ERL2D_REWARD
};

}  // namespace

std::unique_ptr<Reward> make_reward(const std::string& name) {
  for (const RewardEntry& e : kRewards)
    if (name == e.name) return e.make();
  require_config(false, "env.reward",
                 fmt::format("unknown reward '{}'; known rewards: {}", name, fmt::join(reward_names(), ", ")));
  return nullptr;  // not reached: require_config(false, ...) throws
}

std::vector<std::string> reward_names() {
  std::vector<std::string> out;
  for (const RewardEntry& e : kRewards) out.emplace_back(e.name);
  return out;
}

}  // namespace erl2d::env
