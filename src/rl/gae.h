#pragma once
// Generalised advantage estimation over one rollout that ends by time-limit truncation, and may
// hold terminations inside it (health rules).
#include <cstdint>
#include <span>

namespace erl2d::rl {

// rewards[t], values[t] = V(s_t) for t < T; `bootstrap` = V(s_T), the value of the observation
// after the last step: the episode was cut by the time limit, not terminated, so the return
// continues past it. `terminal` (empty: none) flags steps that ended an episode by termination:
// there the return stops (delta_t = r_t - V(s_t), A_t = delta_t), and neither `bootstrap` nor the
// next episode's values reach back past it. Writes advantages[t] and returns[t] = advantages[t] +
// values[t]. Sums run backwards in double, in index order; without terminals, exactly the
// thesis' arithmetic.
void compute_gae(std::span<const float> rewards, std::span<const float> values, float bootstrap, double gamma,
                 double lambda, std::span<float> advantages, std::span<float> returns,
                 std::span<const std::uint8_t> terminal = {});

}  // namespace erl2d::rl
