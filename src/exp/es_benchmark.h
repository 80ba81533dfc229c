#pragma once
// Speed of the OpenAI-ES learner (rl::EsLearner) on a body's shapes, as `erl2d bench es` quotes
// it against the PyTorch ES anchor (tools/anchors/torch_es_anchor.py): rollout-step inference
// (normalise, the tanh MLP) and the update (every pair's noise, ranks, the weighted sum, Adam),
// with synthetic observations and returns so that only the learner is timed.
#include "rl/es_params.h"

namespace erl2d::exp {

struct EsBenchmark {
  int obs_dim = 0, act_dim = 0;    // network shapes measured
  int parameters = 0;              // weights of the policy
  double infer_steps_per_s = 0;    // act(): normalise, forward one observation
  double updates_per_s = 0;        // one ES update: es_noise for every pair, then es_update
};

// The best of `repetitions` timed batches (3000 inference steps, 50 updates each).
EsBenchmark benchmark_es(int obs_dim, int act_dim, const rl::EsParams& params, int repetitions);

}  // namespace erl2d::exp
