#pragma once
// Running mean and variance (Chan et al.'s parallel update, as gym's RunningMeanStd), in
// double, updated one sample at a time in step order. Used for observation normalisation and
// reward scaling; part of the learner state that snapshots save.
#include <span>
#include <vector>

namespace erl2d::rl {

struct RunningStats {
  std::vector<double> mean;  // per dimension
  std::vector<double> var;   // per dimension, population variance
  double count = 1e-4;       // samples seen; gym starts at 1e-4 so the first update dominates
  bool operator==(const RunningStats&) const = default;

  explicit RunningStats(int dim = 0) : mean(dim, 0.0), var(dim, 1.0) {}
  void update(std::span<const float> x);   // one sample
  void update_scalar(double x);            // dim must be 1
};

// Observation normaliser: clip((x - mean) / sqrt(var + 1e-8), -clip, clip) after updating with x.
class ObsNormalizer {
 public:
  ObsNormalizer(int dim, float clip) : stats_(dim), clip_(clip) {}
  // Updates the statistics with `x` when `update` and writes the normalised x to `out`.
  void normalize(std::span<const float> x, std::span<float> out, bool update);
  const RunningStats& stats() const { return stats_; }
  RunningStats& stats() { return stats_; }

 private:
  RunningStats stats_;
  float clip_;
};

// Reward scaler: divides rewards by the running std of the discounted return (gym's
// NormalizeReward), clipped; the return accumulator restarts at each episode.
class RewardScaler {
 public:
  RewardScaler(double gamma, float clip) : stats_(1), gamma_(gamma), clip_(clip) {}
  float scale(float reward);       // updates the statistics, returns the scaled reward
  void end_episode() { ret_ = 0; } // the discounted return restarts
  const RunningStats& stats() const { return stats_; }
  RunningStats& stats() { return stats_; }
  double discounted_return() const { return ret_; }
  void set_discounted_return(double r) { ret_ = r; }

 private:
  RunningStats stats_;
  double gamma_;
  float clip_;
  double ret_ = 0;  // running discounted return of the current episode
};

}  // namespace erl2d::rl
