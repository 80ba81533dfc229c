#include "rl/ppo_params.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace erl2d::rl {
void validate(const PpoParams& p) {
  require_config(!p.hidden.empty() && p.hidden.size() <= 8, "ppo.hidden", "must list 1 to 8 layer widths; default [64, 64]");
  for (int h : p.hidden) require_config(h >= 1 && h <= 4096, "ppo.hidden", "each width must be in [1, 4096]");
  require_config(p.gamma > 0 && p.gamma <= 1, "ppo.gamma", "must be in (0, 1]; default 0.99");
  require_config(p.gae_lambda >= 0 && p.gae_lambda <= 1, "ppo.gae_lambda", "must be in [0, 1]; default 0.95");
  require_config(p.epochs >= 1 && p.epochs <= 1000, "ppo.epochs", "must be in [1, 1000]; default 10");
  require_config(p.minibatch >= 2 && p.minibatch <= 1000000, "ppo.minibatch", "must be >= 2; default 64");
  require_config(std::isfinite(p.clip) && p.clip > 0 && p.clip < 1, "ppo.clip", "must be in (0, 1); default 0.2");
  require_config(std::isfinite(p.value_coef) && p.value_coef >= 0, "ppo.value_coef", "must be >= 0; default 0.5");
  require_config(std::isfinite(p.entropy_coef), "ppo.entropy_coef", "must be finite; default 0");
  require_config(std::isfinite(p.max_grad_norm) && p.max_grad_norm > 0, "ppo.max_grad_norm", "must be > 0; default 0.5");
  require_config(std::isfinite(p.learning_rate) && p.learning_rate > 0 && p.learning_rate < 1, "ppo.learning_rate",
          "must be in (0, 1); default 3e-4");
  require_config(std::isfinite(p.adam_eps) && p.adam_eps > 0, "ppo.adam_eps", "must be > 0; default 1e-5");
  require_config(std::isfinite(p.obs_clip) && p.obs_clip > 0, "ppo.obs_clip", "must be > 0; default 10");
  require_config(std::isfinite(p.reward_clip) && p.reward_clip > 0, "ppo.reward_clip", "must be > 0; default 10");
  require_config(std::isfinite(p.init_log_std) && std::fabs(p.init_log_std) <= 5, "ppo.init_log_std",
          "must be in [-5, 5]; default 0");
}

}  // namespace erl2d::rl
