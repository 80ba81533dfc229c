#pragma once
// OpenAI-ES hyperparameters: config section [es], read when experiment.learner = "es"
// (rl/es_learner.h, docs/es.md). Defaults follow Salimans et al. (2017) where they apply to one
// body's small budget; every key is omitted from a resolved config while at its default, so
// configs that never name the section keep their text and hash.
#include <concepts>
#include <type_traits>
#include <vector>

#include "core/config_field.h"

namespace erl2d::rl {

struct EsParams {
  std::vector<int> hidden = {64, 64};  // hidden layer widths of the policy (es.hidden); PPO's actor's
  int pairs = 2;                       // antithetic perturbation pairs per update (es.pairs); typical 2-50
  double sigma = 0.02;                 // perturbation standard deviation (es.sigma); Salimans: 0.02
  float learning_rate = 0.01f;         // Adam step size on the ES gradient (es.learning_rate); Salimans: 0.01
  double weight_decay = 0.005;         // L2 coefficient added to the gradient (es.weight_decay); Salimans: 0.005
  float adam_eps = 1e-8f;              // Adam epsilon (es.adam_eps)
  bool evaluate_mean = true;           // a rollout of the unperturbed policy ends every iteration (es.evaluate_mean)
  bool normalize_observation = true;   // observation normalisation, fixed within an iteration (es.normalize_observation)
  float obs_clip = 10.0f;              // clip of normalised observations (es.obs_clip)
  bool operator==(const EsParams&) const = default;
};

// The keys of [es], in file order (core/config_field.h); all came after published configs.
template <class P, class V>
  requires std::same_as<std::remove_const_t<P>, EsParams>
void visit_fields(P& p, V&& v) {
  v(FieldInfo{"hidden", "units", true}, p.hidden);
  v(FieldInfo{"pairs", "", true}, p.pairs);
  v(FieldInfo{"sigma", "", true}, p.sigma);
  v(FieldInfo{"learning_rate", "", true}, p.learning_rate);
  v(FieldInfo{"weight_decay", "", true}, p.weight_decay);
  v(FieldInfo{"adam_eps", "", true}, p.adam_eps);
  v(FieldInfo{"evaluate_mean", "", true}, p.evaluate_mean);
  v(FieldInfo{"normalize_observation", "", true}, p.normalize_observation);
  v(FieldInfo{"obs_clip", "", true}, p.obs_clip);
}

// Throws InputError naming the config key of the first value out of range.
void validate(const EsParams& p);

}  // namespace erl2d::rl
