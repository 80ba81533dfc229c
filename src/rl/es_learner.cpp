#include "rl/es_learner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/error.h"
#include "core/normal_fill.h"
#include "nn/gaussian_policy.h"
#include "nn/zeros_like.h"

namespace erl2d::rl {
namespace {

constexpr const char* kRunningMean = "running_obs_mean";
constexpr const char* kRunningVar = "running_obs_var";
constexpr const char* kRunningCount = "running_obs_count";
constexpr const char* kReturns = "iteration_returns";

std::vector<int> widths(int obs_dim, int act_dim, const std::vector<int>& hidden) {
  std::vector<int> w{obs_dim};
  w.insert(w.end(), hidden.begin(), hidden.end());
  w.push_back(act_dim);
  return w;
}

nn::AdamDef adam_def(const EsParams& p) {
  nn::AdamDef d;
  d.lr = p.learning_rate;
  d.eps = p.adam_eps;
  return d;
}

// The actor alone, as a PolicyParams (log_std and critic empty).
nn::PolicyParams actor_only(nn::MlpParams<float> actor) {
  nn::PolicyParams p;
  p.actor = std::move(actor);
  return p;
}

const LearnerPart& part(const LearnerState& s, const char* name, std::size_t size, bool at_most = false) {
  const LearnerPart* p = find_part(s, name);
  if (!p) throw InputError(fmt::format("an ES learner state without its part '{}'", name));
  if (at_most ? p->values.size() > size : p->values.size() != size)
    throw InputError(fmt::format("an ES learner state's part '{}' has {} values, not {}{}", name, p->values.size(),
                                 at_most ? "at most " : "", size));
  return *p;
}

}  // namespace

void es_noise(const StreamState& key, std::uint64_t update, std::uint64_t pair, const nn::PolicyParams& shape,
              std::vector<float>& out) {
  Stream rng = Stream(key).split(update).split(pair);
  std::size_t n = 0;
  nn::for_each_tensor([&](auto t) { n += t.size(); }, shape);
  out.resize(n);
  fill_normals(rng, out);
}

double es_update(nn::PolicyParams& theta, nn::AdamState<nn::PolicyParams>& adam, const nn::AdamDef& def,
                 double weight_decay, std::span<const std::vector<float>> noise, std::span<const double> returns) {
  const std::size_t pairs = noise.size(), n = 2 * pairs;
  if (pairs == 0 || returns.size() != n) throw std::invalid_argument("rl::es_update: one return per perturbed rollout");
  // Centred ranks: the lowest return 0, the highest n - 1, equal returns by index.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return returns[a] < returns[b]; });
  std::vector<double> shaped(n);
  for (std::size_t r = 0; r < n; ++r) shaped[order[r]] = static_cast<double>(r) / static_cast<double>(n - 1) - 0.5;
  std::vector<double> g;
  for (std::size_t i = 0; i < pairs; ++i) {
    const double w = shaped[2 * i] - shaped[2 * i + 1];
    const std::vector<float>& eps = noise[i];
    if (g.empty()) g.assign(eps.size(), 0.0);
    if (eps.size() != g.size()) throw std::invalid_argument("rl::es_update: noise of different sizes");
    for (std::size_t k = 0; k < g.size(); ++k) g[k] += w * static_cast<double>(eps[k]);
  }
  double norm2 = 0;
  for (double& x : g) {
    x /= static_cast<double>(n);
    norm2 += x * x;
  }
  // The gradient Adam minimises: -g + weight_decay * theta, each rounded once to float.
  nn::PolicyParams grads = nn::zeros_like(theta);
  std::size_t k = 0;
  nn::for_each_tensor(
      [&](auto gt, auto pt) {
        for (std::size_t e = 0; e < gt.size(); ++e, ++k)
          gt[e] = static_cast<float>(-g.at(k) + weight_decay * static_cast<double>(pt[e]));
      },
      grads, theta);
  if (k != g.size()) throw std::invalid_argument("rl::es_update: noise does not match the weights");
  nn::adam_step(adam, def, theta, grads);
  return std::sqrt(norm2);
}

EsLearner::EsLearner(int obs_dim, int act_dim, const EsParams& params, LearnerSeeds seeds)
    : params_(params),
      net_(widths(obs_dim, act_dim, params.hidden)),
      adam_def_(adam_def(params)),
      normalizer_(obs_dim, params.obs_clip),
      running_(obs_dim),
      noise_key_(seeds.actions.state()),
      unused_minibatch_(seeds.minibatch.state()),
      scratch_(net_.make_scratch()),
      norm_obs_(static_cast<std::size_t>(obs_dim)),
      action_(static_cast<std::size_t>(act_dim)) {
  validate(params_);
  const nn::PolicyDef def;  // PPO's actor's initialisation
  nn::MlpParams<float> actor = net_.zero_params();
  net_.init_orthogonal(actor, seeds.init, def.hidden_gain, def.actor_head_gain);
  theta_ = actor_only(std::move(actor));
  adam_ = nn::make_adam_state(theta_);
  current_ = theta_.actor;
}

EsLearner::EsLearner(const LearnerState& s, const EsParams& params)
    : EsLearner(s.obs_dim, s.act_dim, params, LearnerSeeds{Stream(0, Purpose::kPolicyInit), Stream(s.action_stream),
                                                            Stream(s.minibatch_stream)}) {
  if (s.algorithm != kAlgorithm)
    throw std::invalid_argument("rl::EsLearner: a state made by learner '" + s.algorithm + "', not es");
  if (!s.policy.critic.layers.empty() || s.policy.log_std.size() != 0)
    throw InputError("an ES learner state with a critic or a log_std (a PPO state?)");
  try {
    nn::for_each_tensor([](auto...) {}, theta_, s.policy);
  } catch (const std::invalid_argument&) {
    throw InputError(fmt::format("an ES learner state whose network does not have es.hidden's widths ({} layers)",
                                 s.policy.actor.layers.size()));
  }
  theta_ = s.policy;
  adam_ = s.adam;
  normalizer_.stats() = s.obs_stats;
  const auto dim = static_cast<std::size_t>(s.obs_dim);
  running_.mean = part(s, kRunningMean, dim).values;
  running_.var = part(s, kRunningVar, dim).values;
  running_.count = part(s, kRunningCount, 1).values[0];
  returns_ = part(s, kReturns, static_cast<std::size_t>(rollouts_per_iteration() - 1), true).values;
  episodes_ = s.episodes;
  if (returns_.size() != episodes_ % static_cast<std::uint64_t>(rollouts_per_iteration()))
    throw InputError(fmt::format("an ES learner state with {} returns in its iteration after {} rollouts",
                                 returns_.size(), episodes_));
  current_ = theta_.actor;
}

int EsLearner::rollouts_per_iteration() const { return 2 * params_.pairs + (params_.evaluate_mean ? 1 : 0); }

LearnerState EsLearner::state() const {
  LearnerState s;
  s.algorithm = kAlgorithm;
  s.obs_dim = obs_dim();
  s.act_dim = act_dim();
  s.policy = theta_;
  s.adam = adam_;
  s.obs_stats = normalizer_.stats();
  s.return_stats = RunningStats(1);  // unused: ES scales nothing (PPO's reward scaler's shape)
  s.action_stream = noise_key_;
  s.minibatch_stream = unused_minibatch_;
  s.episodes = episodes_;
  s.parts = {{kRunningMean, running_.mean},
             {kRunningVar, running_.var},
             {kRunningCount, {running_.count}},
             {kReturns, returns_}};
  return s;
}

void EsLearner::begin_episode() {
  episode_return_ = 0;
  const auto j = static_cast<std::uint64_t>(returns_.size());  // this rollout's place in the iteration
  current_ = theta_.actor;
  if (j >= 2 * static_cast<std::uint64_t>(params_.pairs)) return;  // the mean's rollout
  // theta - sigma eps_i follows theta + sigma eps_i: the pair's noise is drawn once (not state:
  // after a resume between the two it is drawn again, the same numbers).
  const std::pair<std::uint64_t, std::uint64_t> pair{adam_.step, j / 2};
  if (noise_of_ != pair) {
    es_noise(noise_key_, pair.first, pair.second, theta_, noise_);
    noise_of_ = pair;
  }
  const float sigma = static_cast<float>(j % 2 == 0 ? params_.sigma : -params_.sigma);
  std::size_t k = 0;
  nn::for_each_tensor(
      [&](auto t) {
        for (std::size_t e = 0; e < t.size(); ++e) t[e] += sigma * noise_[k++];
      },
      current_);
}

void EsLearner::normalize(std::span<const float> obs) {
  if (params_.normalize_observation) normalizer_.normalize(obs, norm_obs_, false);
  else std::copy(obs.begin(), obs.end(), norm_obs_.begin());
}

std::span<const float> EsLearner::act(std::span<const float> obs) {
  if (params_.normalize_observation) running_.update(obs);
  normalize(obs);
  net_.forward_one(current_, norm_obs_, action_, scratch_);
  return action_;
}

void EsLearner::record(float reward) { episode_return_ += static_cast<double>(reward); }

UpdateStats EsLearner::end_episode(std::span<const float>) {
  returns_.push_back(episode_return_);
  episode_return_ = 0;
  ++episodes_;
  if (static_cast<int>(returns_.size()) < rollouts_per_iteration()) return {};
  return update();
}

UpdateStats EsLearner::update() {
  const std::size_t pairs = static_cast<std::size_t>(params_.pairs);
  std::vector<std::vector<float>> noise(pairs);
  for (std::size_t i = 0; i < pairs; ++i) es_noise(noise_key_, adam_.step, i, theta_, noise[i]);
  UpdateStats st;
  st.grad_norm = es_update(theta_, adam_, adam_def_, params_.weight_decay, noise,
                           std::span<const double>(returns_).first(2 * pairs));
  st.minibatches = 1;
  if (!std::isfinite(st.grad_norm)) st.fault = "learning: the ES gradient is not finite";
  nn::for_each_tensor(
      [&](auto t) {
        for (const float x : t)
          if (!std::isfinite(x) && st.fault.empty()) st.fault = "learning: an ES weight is not finite after the update";
      },
      theta_);
  normalizer_.stats() = running_;  // the next iteration's normaliser
  returns_.clear();
  return st;
}

std::span<const float> EsLearner::act_deterministic(std::span<const float> obs) {
  normalize(obs);
  net_.forward_one(theta_.actor, norm_obs_, action_, scratch_);
  return action_;
}

std::span<const float> EsLearner::act_sampled(std::span<const float> obs, Stream&) { return act_deterministic(obs); }

}  // namespace erl2d::rl
