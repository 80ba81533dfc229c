#pragma once
// Design learning (experiment.design_learning = "reinforce", docs/design-learning.md), after Ha
// (2018), "Reinforcement Learning for Improving Agent Design": each individual learns the sizes
// of its segments with the same reward signal its controller learns from.
//
// The distribution: one Gaussian per segment and size (length, thickness: evo/design_scale.h's
// 2 x segments factors), over the log of the factor that scales the individual's own body (its
// genome, morphologies/ind_*.xml): z_k ~ N(mu_k, sigma_k^2), factor_k = exp(z_k). A fresh one has
// mu = 0 (the genome's sizes) and sigma = design.init_std.
//
// Each training episode but the evaluation's last runs on a body sampled from it: the z_k in
// order k = 0, 1, ... one Stream::normal each, from Stream(seed, kDesign, {individual, controller,
// the learner's episode count}), then evo::scale_segments. The evaluation's last episode (the one
// whose final x is the fitness: one more than the learner's episode count is a multiple of experiment.episodes_per_generation)
// runs on the mean body, factor_k = exp(mu_k), and teaches the design nothing.
//
// After a sampled episode with return R (the episode record's), REINFORCE with a baseline, in
// the natural-gradient form PEPG and NES use for a Gaussian:
//   before any update: b = R, v = 0 (the first sampled episode only sets the baseline)
//   A = clamp((R - b) / sqrt(v + 1), -3, 3)
//   mu_k      += learning_rate     * A * (z_k - mu_k)                        for each applied k
//   log sig_k += std_learning_rate * A * ((z_k - mu_k)^2 / sig_k^2 - 1) / 2  for each applied k
//   then mu_k clamped to [-max_log_factor, max_log_factor], sig_k to [min_std, max_std];
//   d = R - b; b += (1 - baseline_decay) d; v = baseline_decay (v + (1 - baseline_decay) d^2)
// A factor the body could not take (evo::scale_segments' unapplied ones) teaches nothing.
//
// The state lives in the learner's state as three parts (rl::LearnerState::parts):
// "design_mean" and "design_log_std" (2 x segments each) and "design_baseline" (count, b, v),
// so snapshots, resumes, MPI and survivors keep it with the controller.
#include <cstdint>
#include <span>
#include <vector>

#include "core/rng.h"
#include "evo/design_scale.h"
#include "evo/mutation_params.h"
#include "exp/design_params.h"
#include "morph/morphology.h"
#include "rl/learner_state.h"

namespace erl2d::exp {

class DesignDistribution {
 public:
  // A fresh distribution over `factors` = 2 x segments log factors.
  DesignDistribution(std::size_t factors, const DesignParams& params);
  // The one stored in `state`'s parts, or a fresh one when it has none; InputError when the
  // stored one has another size or bad values.
  static DesignDistribution from_state(const rl::LearnerState& state, std::size_t factors, const DesignParams& params);
  // Replaces the design parts of `state` with this distribution's.
  void store(rl::LearnerState& state) const;

  std::vector<double> sample(Stream& rng) const;  // z, one normal per factor in order
  const std::vector<double>& mean() const { return mean_; }
  const std::vector<double>& log_std() const { return log_std_; }
  // The REINFORCE step above after a sampled episode.
  void update(std::span<const double> z, const std::vector<bool>& applied, double episode_return,
              const DesignParams& params);

 private:
  std::vector<double> mean_, log_std_;
  double count_ = 0, baseline_ = 0, spread_ = 0;  // returns seen, b, v
};

// exp(z_k) for every k (det::exp).
std::vector<double> design_factors(std::span<const double> z);

// The body a distribution's mean gives `genome` (the body of the evaluation's last episode).
morph::Morphology learned_body(const morph::Morphology& genome, const rl::LearnerState& state,
                               const DesignParams& design, const evo::MutationParams& mutation,
                               const morph::MorphLimits& limits);

}  // namespace erl2d::exp
