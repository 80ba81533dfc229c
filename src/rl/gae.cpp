#include "rl/gae.h"

namespace erl2d::rl {

void compute_gae(std::span<const float> rewards, std::span<const float> values, float bootstrap, double gamma,
                 double lambda, std::span<float> advantages, std::span<float> returns,
                 std::span<const std::uint8_t> terminal) {
  const std::size_t n = rewards.size();
  double next_value = bootstrap;
  double last = 0.0;
  for (std::size_t k = n; k-- > 0;) {
    if (!terminal.empty() && terminal[k]) {
      const double delta = static_cast<double>(rewards[k]) - static_cast<double>(values[k]);
      last = delta;
    } else {
      const double delta = static_cast<double>(rewards[k]) + gamma * next_value - static_cast<double>(values[k]);
      last = delta + gamma * lambda * last;
    }
    advantages[k] = static_cast<float>(last);
    returns[k] = static_cast<float>(last + static_cast<double>(values[k]));
    next_value = values[k];
  }
}

}  // namespace erl2d::rl
