#pragma once
// PPO hyperparameters: config section [ppo]. Defaults are the CleanRL / Stable-Baselines3
// consensus written out in docs/ppo.md ("The reference"); any departure is a config key.
#include <concepts>
#include <type_traits>
#include <vector>

#include "core/config_field.h"

namespace erl2d::rl {

struct PpoParams {
  std::vector<int> hidden = {64, 64};  // hidden layer widths of actor and critic (ppo.hidden)
  double gamma = 0.99;                 // discount (ppo.gamma)
  double gae_lambda = 0.95;            // GAE lambda (ppo.gae_lambda)
  int epochs = 10;                     // passes over the episode per update (ppo.epochs)
  int minibatch = 64;                  // samples per gradient step (ppo.minibatch)
  float clip = 0.2f;                   // policy ratio clip (ppo.clip)
  float value_coef = 0.5f;             // weight of the value loss (ppo.value_coef)
  float entropy_coef = 0.0f;           // weight of the entropy bonus (ppo.entropy_coef)
  float max_grad_norm = 0.5f;          // global gradient-norm clip (ppo.max_grad_norm)
  float learning_rate = 3e-4f;         // Adam step size (ppo.learning_rate)
  float adam_eps = 1e-5f;              // Adam epsilon (ppo.adam_eps)
  bool normalize_advantage = true;     // per-minibatch advantage normalisation (ppo.normalize_advantage)
  bool normalize_observation = true;   // running observation normalisation (ppo.normalize_observation)
  bool normalize_reward = true;        // reward scaling by the running std of the return (ppo.normalize_reward)
  float obs_clip = 10.0f;              // clip of normalised observations (ppo.obs_clip)
  float reward_clip = 10.0f;           // clip of scaled rewards (ppo.reward_clip)
  float init_log_std = 0.0f;           // initial log standard deviation of the policy (ppo.init_log_std)
};

// The keys of [ppo], in file order (core/config_field.h).
template <class P, class V>
  requires std::same_as<std::remove_const_t<P>, PpoParams>
void visit_fields(P& p, V&& v) {
  v(FieldInfo{"hidden", "units"}, p.hidden);
  v(FieldInfo{"gamma"}, p.gamma);
  v(FieldInfo{"gae_lambda"}, p.gae_lambda);
  v(FieldInfo{"epochs"}, p.epochs);
  v(FieldInfo{"minibatch", "samples"}, p.minibatch);
  v(FieldInfo{"clip"}, p.clip);
  v(FieldInfo{"value_coef"}, p.value_coef);
  v(FieldInfo{"entropy_coef"}, p.entropy_coef);
  v(FieldInfo{"max_grad_norm"}, p.max_grad_norm);
  v(FieldInfo{"learning_rate"}, p.learning_rate);
  v(FieldInfo{"adam_eps"}, p.adam_eps);
  v(FieldInfo{"normalize_advantage"}, p.normalize_advantage);
  v(FieldInfo{"normalize_observation"}, p.normalize_observation);
  v(FieldInfo{"normalize_reward"}, p.normalize_reward);
  v(FieldInfo{"obs_clip"}, p.obs_clip);
  v(FieldInfo{"reward_clip"}, p.reward_clip);
  v(FieldInfo{"init_log_std"}, p.init_log_std);
}

// Throws InputError naming the config key of the first value out of range.
void validate(const PpoParams& p);

}  // namespace erl2d::rl
