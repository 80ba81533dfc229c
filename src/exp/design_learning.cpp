#include "exp/design_learning.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/det_math.h"
#include "core/error.h"

namespace erl2d::exp {
namespace {

constexpr const char* kMean = "design_mean";
constexpr const char* kLogStd = "design_log_std";
constexpr const char* kBaseline = "design_baseline";

bool is_design_part(const rl::LearnerPart& p) { return p.name == kMean || p.name == kLogStd || p.name == kBaseline; }

}  // namespace

void validate(const DesignParams& p) {
  auto finite = [](double x) { return std::isfinite(x); };
  require_config(finite(p.learning_rate) && p.learning_rate > 0 && p.learning_rate <= 10, "design.learning_rate",
                 "must be in (0, 10]; default 0.2");
  require_config(finite(p.std_learning_rate) && p.std_learning_rate >= 0 && p.std_learning_rate <= 10,
                 "design.std_learning_rate", "must be in [0, 10]; default 0.1");
  require_config(finite(p.min_std) && p.min_std > 0 && p.min_std <= 1, "design.min_std", "must be in (0, 1]; default 0.02");
  require_config(finite(p.max_std) && p.max_std >= p.min_std && p.max_std <= 1, "design.max_std",
                 "must be in [design.min_std, 1]; default 0.3");
  require_config(finite(p.init_std) && p.init_std >= p.min_std && p.init_std <= p.max_std, "design.init_std",
                 "must be in [design.min_std, design.max_std]; default 0.1");
  require_config(finite(p.max_log_factor) && p.max_log_factor > 0 && p.max_log_factor <= 3, "design.max_log_factor",
                 "must be in (0, 3]; default 0.7");
  require_config(finite(p.baseline_decay) && p.baseline_decay >= 0 && p.baseline_decay < 1, "design.baseline_decay",
                 "must be in [0, 1); default 0.8");
}

DesignDistribution::DesignDistribution(std::size_t factors, const DesignParams& params)
    : mean_(factors, 0.0), log_std_(factors, det::log(params.init_std)) {}

DesignDistribution DesignDistribution::from_state(const rl::LearnerState& state, std::size_t factors,
                                                  const DesignParams& params) {
  DesignDistribution d(factors, params);
  const rl::LearnerPart* mean = rl::find_part(state, kMean);
  const rl::LearnerPart* log_std = rl::find_part(state, kLogStd);
  const rl::LearnerPart* baseline = rl::find_part(state, kBaseline);
  if (!mean && !log_std && !baseline) return d;
  if (!mean || !log_std || !baseline)
    throw InputError("a learner state with only some of design learning's parts (design_mean, design_log_std, "
                     "design_baseline)");
  if (mean->values.size() != factors || log_std->values.size() != factors || baseline->values.size() != 3)
    throw InputError(fmt::format("a learner state's design has {} factors, but its body has {} (2 per segment)",
                                 mean->values.size(), factors));
  for (const double x : mean->values)
    if (!std::isfinite(x)) throw InputError("a learner state's design_mean is not finite");
  for (const double x : log_std->values)
    if (!std::isfinite(x)) throw InputError("a learner state's design_log_std is not finite");
  d.mean_ = mean->values;
  d.log_std_ = log_std->values;
  d.count_ = baseline->values[0];
  d.baseline_ = baseline->values[1];
  d.spread_ = baseline->values[2];
  return d;
}

void DesignDistribution::store(rl::LearnerState& state) const {
  std::erase_if(state.parts, is_design_part);
  state.parts.push_back({kMean, mean_});
  state.parts.push_back({kLogStd, log_std_});
  state.parts.push_back({kBaseline, {count_, baseline_, spread_}});
}

std::vector<double> DesignDistribution::sample(Stream& rng) const {
  std::vector<double> z(mean_.size());
  for (std::size_t k = 0; k < z.size(); ++k) z[k] = mean_[k] + det::exp(log_std_[k]) * rng.normal();
  return z;
}

void DesignDistribution::update(std::span<const double> z, const std::vector<bool>& applied, double episode_return,
                                const DesignParams& p) {
  if (count_ > 0) {
    const double a = std::clamp((episode_return - baseline_) / std::sqrt(spread_ + 1.0), -3.0, 3.0);
    const double lo = det::log(p.min_std), hi = det::log(p.max_std);
    for (std::size_t k = 0; k < mean_.size(); ++k) {
      if (!applied[k]) continue;
      const double d = z[k] - mean_[k];
      const double var = det::exp(2 * log_std_[k]);
      mean_[k] = std::clamp(mean_[k] + p.learning_rate * a * d, -p.max_log_factor, p.max_log_factor);
      log_std_[k] = std::clamp(log_std_[k] + p.std_learning_rate * a * (d * d / var - 1) / 2, lo, hi);
    }
    const double d = episode_return - baseline_;
    baseline_ += (1 - p.baseline_decay) * d;
    spread_ = p.baseline_decay * (spread_ + (1 - p.baseline_decay) * d * d);
  } else {
    baseline_ = episode_return;
    spread_ = 0;
  }
  count_ += 1;
}

std::vector<double> design_factors(std::span<const double> z) {
  std::vector<double> f(z.size());
  for (std::size_t k = 0; k < z.size(); ++k) f[k] = det::exp(z[k]);
  return f;
}

morph::Morphology learned_body(const morph::Morphology& genome, const rl::LearnerState& state,
                               const DesignParams& design, const evo::MutationParams& mutation,
                               const morph::MorphLimits& limits) {
  const std::size_t factors = 2 * static_cast<std::size_t>(morph::count_segments(genome.root));
  const DesignDistribution d = DesignDistribution::from_state(state, factors, design);
  return evo::scale_segments(genome, design_factors(d.mean()), mutation, limits).body;
}

}  // namespace erl2d::exp
