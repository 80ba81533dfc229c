#include "rl/ppo_loss.h"

#include <algorithm>

#include "core/det_math.h"
#include "nn/diag_gaussian.h"

namespace erl2d::rl {

LossParts ppo_loss(const nn::GaussianPolicy& policy, nn::PolicyWorkspace& ws, const Minibatch& mb,
                   const PpoParams& params, LossScratch& s, nn::PolicyGradients* grads) {
  const int b = static_cast<int>(mb.obs.cols());
  const int act_dim = policy.act_dim();
  const float clip_lo = 1.0f - params.clip, clip_hi = 1.0f + params.clip;
  const float inv_b = 1.0f / static_cast<float>(b);
  s.log_probs.resize(b);
  s.d_log_prob.resize(b);
  s.d_log_std.resize(act_dim);
  const std::span<const float> log_std = nn::flat(policy.params().log_std);

  LossParts out;
  const auto mu = policy.mean_batch(mb.obs, ws);
  nn::gaussian_log_prob_columns(mu, log_std, mb.actions, s.log_probs);
  // Surrogate: its gradient w.r.t. log_prob_j is -A_j r_j / b where the unclipped term is the
  // smaller one or r_j lies inside the clip range (torch's min and clamp gradients), else 0.
  for (int j = 0; j < b; ++j) {
    const float log_ratio = s.log_probs[j] - mb.old_log_probs[j];
    const float ratio = det::exp(log_ratio);
    const float a = mb.advantages[j];
    const float u = a * ratio, w = a * std::clamp(ratio, clip_lo, clip_hi);
    const bool inside = ratio >= clip_lo && ratio <= clip_hi;
    out.policy += -std::min(u, w);
    s.d_log_prob[j] = (u < w || inside) ? -a * ratio * inv_b : 0.0f;
    out.approx_kl += (static_cast<double>(ratio) - 1.0) - log_ratio;
    out.clipped += inside ? 0 : 1;
  }
  out.policy /= b;
  out.approx_kl /= b;
  out.entropy = policy.entropy();
  if (grads) {
    nn::gaussian_log_prob_backward_columns(mu, log_std, mb.actions, s.d_log_prob, s.d_mean, s.d_log_std);
    policy.actor_backward(s.d_mean, ws, *grads);
    for (int i = 0; i < act_dim; ++i) grads->log_std[i] = s.d_log_std[i] - params.entropy_coef;
  }

  const auto v = policy.value_batch(mb.obs, ws);
  s.d_value.resize(1, b);
  for (int j = 0; j < b; ++j) {
    const float err = v(0, j) - mb.returns[j];
    out.value += 0.5 * static_cast<double>(err) * err;
    s.d_value(0, j) = params.value_coef * err * inv_b;
  }
  out.value /= b;
  if (grads) policy.critic_backward(s.d_value, ws, *grads);
  out.total = out.policy + params.value_coef * out.value - params.entropy_coef * out.entropy;
  return out;
}

}  // namespace erl2d::rl
