#include "rl/learner_inheritance.h"

#include <stdexcept>
#include <string>

namespace erl2d::rl {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("inherit_learner: ") + what);
}

void check_sources(const EntrySource& source, int parent_width, int child_width, const char* what) {
  require(static_cast<int>(source.size()) == child_width, what);
  for (const int s : source) require(s >= -1 && s < parent_width, what);
}

// Moves an MLP's trained values into `child` (the fresh one): inputs by `in`, outputs by `out`
// (null: the output is the same signal, as a critic's value), hidden layers whole.
template <class T>
void move_mlp(nn::MlpParams<T>& child, const nn::MlpParams<T>& parent, const EntrySource& in, const EntrySource* out) {
  require(child.layers.size() == parent.layers.size(), "the networks differ in depth (another config)");
  const std::size_t last = child.layers.size() - 1;
  for (std::size_t l = 0; l < child.layers.size(); ++l) {
    nn::Linear<T>& c = child.layers[l];
    const nn::Linear<T>& p = parent.layers[l];
    const bool first = l == 0, output = l == last && out != nullptr;
    // A hidden width must match; a moved width is the sources' business.
    require(first || p.weight.cols() == c.weight.cols(), "the hidden layers differ in width (another config)");
    require(output || p.weight.rows() == c.weight.rows(), "the hidden layers differ in width (another config)");
    for (Eigen::Index r = 0; r < c.weight.rows(); ++r) {
      const int pr = output ? (*out)[static_cast<std::size_t>(r)] : static_cast<int>(r);
      if (pr < 0) continue;  // a new output: the fresh row
      for (Eigen::Index k = 0; k < c.weight.cols(); ++k) {
        const int pk = first ? in[static_cast<std::size_t>(k)] : static_cast<int>(k);
        if (pk >= 0) c.weight(r, k) = p.weight(pr, pk);
      }
      c.bias(r) = p.bias(pr);
    }
  }
}

void move_policy(nn::PolicyParams& child, const nn::PolicyParams& parent, const EntrySource& obs,
                 const EntrySource& act) {
  if (!child.actor.layers.empty()) move_mlp(child.actor, parent.actor, obs, &act);
  if (!child.critic.layers.empty()) move_mlp(child.critic, parent.critic, obs, nullptr);
  require(child.log_std.size() == 0 || parent.log_std.size() > 0, "the states differ in shape");
  for (Eigen::Index r = 0; r < child.log_std.size(); ++r)
    if (const int pr = act[static_cast<std::size_t>(r)]; pr >= 0) child.log_std(r) = parent.log_std(pr);
}

void move_stats(RunningStats& child, const RunningStats& parent, const EntrySource& source) {
  for (std::size_t i = 0; i < child.mean.size(); ++i)
    if (const int s = source[i]; s >= 0) {
      child.mean[i] = parent.mean[static_cast<std::size_t>(s)];
      child.var[i] = parent.var[static_cast<std::size_t>(s)];
    }
  child.count = parent.count;
}

}  // namespace

LearnerState inherit_learner(const LearnerState& parent, const LearnerState& fresh, const EntrySource& obs_source,
                             const EntrySource& action_source) {
  require(parent.algorithm == fresh.algorithm, "the parent's and the fresh learner's algorithms differ");
  check_sources(obs_source, parent.obs_dim, fresh.obs_dim, "the observation sources do not fit the two states");
  check_sources(action_source, parent.act_dim, fresh.act_dim, "the action sources do not fit the two states");
  require(parent.policy.actor.layers.size() == fresh.policy.actor.layers.size() &&
              parent.policy.critic.layers.size() == fresh.policy.critic.layers.size(),
          "the networks differ in depth (another config)");
  LearnerState child = fresh;
  move_policy(child.policy, parent.policy, obs_source, action_source);
  move_policy(child.adam.m, parent.adam.m, obs_source, action_source);
  move_policy(child.adam.v, parent.adam.v, obs_source, action_source);
  child.adam.step = parent.adam.step;
  child.adam.beta1_power = parent.adam.beta1_power;
  child.adam.beta2_power = parent.adam.beta2_power;
  require(child.obs_stats.mean.size() == obs_source.size() &&
              parent.obs_stats.mean.size() == static_cast<std::size_t>(parent.obs_dim),
          "the observation statistics do not fit the widths");
  move_stats(child.obs_stats, parent.obs_stats, obs_source);
  child.return_stats = parent.return_stats;
  child.discounted_return = parent.discounted_return;
  child.episodes = 0;
  return child;
}

}  // namespace erl2d::rl
