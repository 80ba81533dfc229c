#pragma once
// Rewards by name. A built-in reward has one line in reward_registry.cpp; a plug-in is one file
// in env/plugins/ and one line in env/plugins/plugins.def (docs/course/extending.md).
#include <memory>
#include <string>
#include <vector>

#include "env/reward.h"

namespace erl2d::env {

// The reward registered as name; an unknown name throws erl2d::InputError naming the config
// key env.reward and listing the known names.
std::unique_ptr<Reward> make_reward(const std::string& name);

// The registered names, in registration order.
std::vector<std::string> reward_names();

}  // namespace erl2d::env
