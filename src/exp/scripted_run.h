#pragma once
// One episode of the walker task under scripted actions (no learning): `erl2d simulate`,
// the determinism tests and the benchmarks use it.
#include <cstdint>
#include <functional>
#include <string>

#include "env/walker_env.h"

namespace erl2d::exp {

enum class ScriptedActions {
  kZero,    // all motors hold still (target speed 0)
  kRandom,  // each action U(-1, 1), fresh every step, from stream (seed, kSimActions)
  kSine,    // a travelling-wave gait, a_m(t) = sin(2 pi f t + phase_m)
};

// Parses "zero", "random", "sine"; throws InputError otherwise.
ScriptedActions parse_scripted_actions(const std::string& name);

struct ScriptedResult {
  float final_x = 0;          // torso x after the last step, m (the fitness)
  double total_return = 0;    // sum of rewards (summed in double, in step order)
  int steps = 0;              // steps done: the steps asked for, or fewer when the health rule ended the episode
  std::uint64_t hash = 0;     // Hasher over every link's state and the reward, every step
  bool terminated = false;    // the health rule ended the episode (env.terminate_when_unhealthy) after `steps`
};

// Called after each step with the steps done so far (1-based), the environment and the return
// so far: the physics golden samples the trajectory through it without changing a bit of it.
using ScriptedStepObserver = std::function<void(int step, const env::WalkerEnv& env, double return_so_far)>;

// Runs `steps` steps from a reset with stream (seed, kEnvReset, {0}).
ScriptedResult run_scripted(env::WalkerEnv& env, ScriptedActions actions, std::uint64_t seed, int steps,
                            const ScriptedStepObserver& observe = {});

}  // namespace erl2d::exp
