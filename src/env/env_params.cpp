#include "env/env_params.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "env/reward_registry.h"

namespace erl2d::env {
void validate(const EnvParams& p) {
  require_config(p.episode_steps >= 1 && p.episode_steps <= 1000000, "env.episode_steps", "must be in [1, 1000000]; thesis 3000");
  require_config(std::isfinite(p.torque_cost) && p.torque_cost >= 0, "env.torque_cost", "must be finite and >= 0; thesis 1e-6");
  require_config(std::isfinite(p.velocity_weight), "env.velocity_weight", "must be finite; thesis 1");
  require_config(std::isfinite(p.height_weight), "env.height_weight", "must be finite; thesis 1");
  require_config(std::isfinite(p.reset_noise) && p.reset_noise >= 0 && p.reset_noise <= 10, "env.reset_noise",
          "must be in [0, 10] rad/s; default 0.1");
  require_config(std::isfinite(p.healthy_reward), "env.healthy_reward", "must be finite; default 0, Gymnasium 1");
  require_config(!p.terminate_when_unhealthy || p.has_health_rule(), "env.terminate_when_unhealthy",
                 "is true but no healthy range is bounded (env.healthy_z_range, healthy_angle_range or "
                 "healthy_state_range), so nothing could end an episode");
  make_reward(p.reward);  // an unknown name is refused here, naming env.reward
}

}  // namespace erl2d::env
