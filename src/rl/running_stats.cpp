#include "rl/running_stats.h"

#include <algorithm>
#include <cmath>

namespace erl2d::rl {

void RunningStats::update(std::span<const float> x) {
  const double n = count + 1.0;
  for (std::size_t i = 0; i < mean.size(); ++i) {
    // Chan's combination of (mean, var, count) with one sample (batch mean x, batch var 0).
    const double delta = static_cast<double>(x[i]) - mean[i];
    mean[i] += delta / n;
    var[i] = (var[i] * count + delta * delta * count / n) / n;
  }
  count = n;
}

void RunningStats::update_scalar(double x) {
  const double n = count + 1.0;
  const double delta = x - mean[0];
  mean[0] += delta / n;
  var[0] = (var[0] * count + delta * delta * count / n) / n;
  count = n;
}

void ObsNormalizer::normalize(std::span<const float> x, std::span<float> out, bool update) {
  if (update) stats_.update(x);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double z = (static_cast<double>(x[i]) - stats_.mean[i]) / std::sqrt(stats_.var[i] + 1e-8);
    out[i] = static_cast<float>(std::clamp(z, -static_cast<double>(clip_), static_cast<double>(clip_)));
  }
}

float RewardScaler::scale(float reward) {
  ret_ = ret_ * gamma_ + reward;
  stats_.update_scalar(ret_);
  const double s = reward / std::sqrt(stats_.var[0] + 1e-8);
  return static_cast<float>(std::clamp(s, -static_cast<double>(clip_), static_cast<double>(clip_)));
}

}  // namespace erl2d::rl
