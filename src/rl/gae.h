#pragma once
// Generalised advantage estimation over one episode that ends by time-limit truncation.
#include <span>

namespace erl2d::rl {

// rewards[t], values[t] = V(s_t) for t < T; `bootstrap` = V(s_T), the value of the observation
// after the last step: the episode was cut by the time limit, not terminated, so the return
// continues past it (no termination exists in the walker task). Writes advantages[t] and
// returns[t] = advantages[t] + values[t]. Sums run backwards in double, in index order.
void compute_gae(std::span<const float> rewards, std::span<const float> values, float bootstrap, double gamma,
                 double lambda, std::span<float> advantages, std::span<float> returns);

}  // namespace erl2d::rl
