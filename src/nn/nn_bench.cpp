// erl2d_nn_bench: throughput of the PPO networks at the reference shapes (obs 24, act 8, 64x64;
// docs/ppo.md, "The reference").
//   update: per minibatch of 64, actor+critic forward, Gaussian log-prob and its backward, actor
//           and critic backward, global grad-norm clip, Adam step; reported in samples/s.
//   inference: per step, actor mean + Gaussian sample + log-prob + critic value; steps/s.
// Also counts heap allocations inside the timed loops (expected: 0). Not a test.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

#include "core/rng.h"
#include "nn/adam.h"
#include "nn/diag_gaussian.h"
#include "nn/gaussian_policy.h"
#include "nn/grad_clip.h"

// Heap-allocation counter: glibc routes every malloc of the process through this definition.
extern "C" void* __libc_malloc(std::size_t);
namespace {
std::atomic<bool> g_counting{false};  // count only inside timed loops
std::atomic<long> g_allocs{0};        // mallocs seen while counting
}  // namespace
extern "C" void* malloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}

namespace {

using erl2d::Purpose;
using erl2d::Stream;
using namespace erl2d::nn;
using Clock = std::chrono::steady_clock;

constexpr int kObs = 24, kAct = 8, kBatch = 64, kSamples = 3000, kEpochs = 10;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 3;
  Stream init(1, Purpose::kPolicyInit, {0});
  GaussianPolicy policy(kObs, kAct, init);
  Stream data(2, Purpose::kTest, {0});

  // A fake rollout: observations, actions, advantages-like weights, returns.
  MatrixT<float> obs(kObs, kSamples), act(kAct, kSamples);
  std::vector<float> weight(kSamples), target(kSamples);
  for (int j = 0; j < kSamples; ++j) {
    for (int i = 0; i < kObs; ++i) obs(i, j) = static_cast<float>(data.normal());
    for (int i = 0; i < kAct; ++i) act(i, j) = static_cast<float>(data.normal());
    weight[j] = static_cast<float>(data.normal());
    target[j] = static_cast<float>(data.normal());
  }

  PolicyWorkspace ws = policy.make_workspace(kBatch);
  PolicyGradients grads = policy.zero_gradients();
  AdamState<PolicyParams> adam = make_adam_state(policy.params());
  const AdamDef adam_def;
  MatrixT<float> mb_obs(kObs, kBatch), mb_act(kAct, kBatch), d_mu(kAct, kBatch), d_v(1, kBatch);
  std::vector<float> logp(kBatch), d_logp(kBatch);

  // --- update ---
  double best_update = 0;
  long update_allocs = 0;
  for (int r = 0; r < repeats; ++r) {
    g_allocs = 0;
    g_counting = true;
    const auto t0 = Clock::now();
    long samples = 0;
    for (int e = 0; e < kEpochs; ++e) {
      for (int start = 0; start + kBatch <= kSamples; start += kBatch) {  // 46 full minibatches
        mb_obs = obs.middleCols(start, kBatch);
        mb_act = act.middleCols(start, kBatch);
        const auto mu = policy.mean_batch(mb_obs, ws);
        const auto v = policy.value_batch(mb_obs, ws);
        gaussian_log_prob_columns(mu, flat(std::as_const(policy.params().log_std)), mb_act, logp);
        for (int j = 0; j < kBatch; ++j) {
          d_logp[j] = -weight[start + j] * logp[j] * (1.0f / kBatch);  // stands in for the PPO surrogate
          d_v(0, j) = (v(0, j) - target[start + j]) * (1.0f / kBatch);  // 0.5 * value coef * MSE
        }
        gaussian_log_prob_backward_columns(mu, flat(std::as_const(policy.params().log_std)), mb_act, d_logp, d_mu,
                                           flat(grads.log_std));
        policy.actor_backward(d_mu, ws, grads);
        policy.critic_backward(d_v, ws, grads);
        clip_grad_norm(grads, 0.5);
        adam_step(adam, adam_def, policy.params(), grads);
        samples += kBatch;
      }
    }
    const double s = seconds_since(t0);
    g_counting = false;
    update_allocs += g_allocs;
    best_update = std::max(best_update, samples / s);
  }

  // --- inference ---
  PolicyScratch scratch = policy.make_scratch();
  Stream sampler(3, Purpose::kPolicySample, {0});
  std::vector<float> action(kAct);
  double best_infer = 0, checksum = 0;
  long infer_allocs = 0;
  for (int r = 0; r < repeats; ++r) {
    g_allocs = 0;
    g_counting = true;
    const auto t0 = Clock::now();
    const int steps = 100000;
    for (int t = 0; t < steps; ++t) {
      const std::span<const float> o(obs.col(t % kSamples).data(), kObs);
      const PolicyStep step = policy.act(o, sampler, action, scratch);
      checksum += step.log_prob + step.value;
    }
    const double s = seconds_since(t0);
    g_counting = false;
    infer_allocs += g_allocs;
    best_infer = std::max(best_infer, steps / s);
  }

  std::printf("erl2d_nn_bench: obs %d, act %d, hidden 64x64 (actor and critic), float, 1 thread, best of %d\n", kObs,
              kAct, repeats);
  std::printf("update (fwd+bwd+clip+Adam, minibatch %d): %.0f samples/s (%.2f s per %d-sample x %d-epoch update)\n",
              kBatch, best_update, kSamples * kEpochs / best_update, kSamples, kEpochs);
  std::printf("inference (mean+sample+log_prob+value):  %.0f steps/s (%.2f us/step)\n", best_infer, 1e6 / best_infer);
  std::printf("heap allocations in timed loops: update %ld, inference %ld\n", update_allocs, infer_allocs);
  std::printf("policy hash %016llx, checksum %.6g\n", static_cast<unsigned long long>(policy.hash()), checksum);
  return 0;
}
