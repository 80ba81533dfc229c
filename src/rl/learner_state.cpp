#include "rl/learner_state.h"

#include <cstring>

#include "core/hash.h"
#include "nn/param_hash.h"

namespace erl2d::rl {
namespace {

void hash_stats(Hasher& h, const RunningStats& s) {
  h.doubles(s.mean);
  h.doubles(s.var);
  h.f64(s.count);
}

void hash_stream(Hasher& h, const StreamState& s) {
  h.u32(s.key[0]);
  h.u32(s.key[1]);
  h.u64(s.counter);
  h.u32(s.used);
  for (std::uint32_t w : s.block) h.u32(w);
}

bool same_bits(const nn::PolicyParams& a, const nn::PolicyParams& b) {
  bool same = true;
  try {
    nn::for_each_tensor(
        [&same](auto x, auto y) {  // empty tensors have no data pointer: memcmp must not see them
          same = same && (x.size_bytes() == 0 || std::memcmp(x.data(), y.data(), x.size_bytes()) == 0);
        },
        a, b);
  } catch (const std::invalid_argument&) {
    return false;  // different shapes
  }
  return same;
}

bool same_parts(const std::vector<LearnerPart>& a, const std::vector<LearnerPart>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].values.size() != b[i].values.size() ||
        (!a[i].values.empty() &&
         std::memcmp(a[i].values.data(), b[i].values.data(), a[i].values.size() * sizeof(double)) != 0))
      return false;
  return true;
}

}  // namespace

const LearnerPart* find_part(const LearnerState& s, const std::string& name) {
  for (const LearnerPart& p : s.parts)
    if (p.name == name) return &p;
  return nullptr;
}

bool operator==(const LearnerState& a, const LearnerState& b) {
  return a.algorithm == b.algorithm && a.obs_dim == b.obs_dim && a.act_dim == b.act_dim && same_bits(a.policy, b.policy) &&
         same_bits(a.adam.m, b.adam.m) && same_bits(a.adam.v, b.adam.v) && a.adam.step == b.adam.step &&
         a.adam.beta1_power == b.adam.beta1_power && a.adam.beta2_power == b.adam.beta2_power &&
         a.obs_stats == b.obs_stats && a.return_stats == b.return_stats &&
         std::memcmp(&a.discounted_return, &b.discounted_return, sizeof(double)) == 0 &&
         a.action_stream == b.action_stream && a.minibatch_stream == b.minibatch_stream && a.episodes == b.episodes &&
         same_parts(a.parts, b.parts);
}

std::uint64_t hash_learner_state(const LearnerState& s) {
  Hasher h;
  h.u64(static_cast<std::uint64_t>(s.obs_dim));
  h.u64(static_cast<std::uint64_t>(s.act_dim));
  h.u64(nn::hash_params(s.policy));
  h.u64(nn::hash_params(s.adam.m));
  h.u64(nn::hash_params(s.adam.v));
  h.u64(s.adam.step);
  h.f64(s.adam.beta1_power);
  h.f64(s.adam.beta2_power);
  hash_stats(h, s.obs_stats);
  hash_stats(h, s.return_stats);
  h.f64(s.discounted_return);
  hash_stream(h, s.action_stream);
  hash_stream(h, s.minibatch_stream);
  h.u64(s.episodes);
  if (!s.parts.empty()) {
    h.u64(s.parts.size());
    for (const LearnerPart& p : s.parts) {
      h.str(p.name);
      h.u64(p.values.size());
      h.doubles(p.values);
    }
  }
  return h.value();
}

}  // namespace erl2d::rl
