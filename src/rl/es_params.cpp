#include "rl/es_params.h"

#include <cmath>

#include "core/error.h"

namespace erl2d::rl {

void validate(const EsParams& p) {
  require_config(!p.hidden.empty() && p.hidden.size() <= 8, "es.hidden", "must list 1 to 8 layer widths; default [64, 64]");
  for (int h : p.hidden) require_config(h >= 1 && h <= 4096, "es.hidden", "each width must be in [1, 4096]");
  require_config(p.pairs >= 1 && p.pairs <= 10000, "es.pairs", "must be in [1, 10000]; default 2");
  require_config(std::isfinite(p.sigma) && p.sigma > 0 && p.sigma <= 10, "es.sigma", "must be in (0, 10]; default 0.02");
  require_config(std::isfinite(p.learning_rate) && p.learning_rate > 0 && p.learning_rate < 1, "es.learning_rate",
                 "must be in (0, 1); default 0.01");
  require_config(std::isfinite(p.weight_decay) && p.weight_decay >= 0 && p.weight_decay < 1, "es.weight_decay",
                 "must be in [0, 1); default 0.005");
  require_config(std::isfinite(p.adam_eps) && p.adam_eps > 0, "es.adam_eps", "must be > 0; default 1e-8");
  require_config(std::isfinite(p.obs_clip) && p.obs_clip > 0, "es.obs_clip", "must be > 0; default 10");
}

}  // namespace erl2d::rl
