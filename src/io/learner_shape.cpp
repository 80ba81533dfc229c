#include "io/learner_shape.h"

#include <fmt/format.h>

#include <stdexcept>

#include "nn/policy_params.h"

namespace erl2d::io {
namespace {

std::string mlp_problem(const nn::MlpParams<float>& p, int in, int out, const char* what) {
  if (p.layers.empty()) return fmt::format("{} has no layers", what);
  Eigen::Index width = in;
  for (std::size_t l = 0; l < p.layers.size(); ++l) {
    const auto& layer = p.layers[l];
    if (layer.weight.cols() != width || layer.bias.size() != layer.weight.rows())
      return fmt::format("{} layer {} has shape {} x {} with {} biases after width {}", what, l, layer.weight.rows(),
                         layer.weight.cols(), layer.bias.size(), width);
    width = layer.weight.rows();
  }
  if (width != out) return fmt::format("{} ends in width {}, not {}", what, width, out);
  return "";
}

}  // namespace

std::string learner_shape_problem(const rl::LearnerState& s) {
  if (s.obs_dim < 1 || s.act_dim < 1)
    return fmt::format("a learner has observation width {} and action width {}", s.obs_dim, s.act_dim);
  if (std::string p = mlp_problem(s.policy.actor, s.obs_dim, s.act_dim, "a learner's actor"); !p.empty()) return p;
  // An algorithm without a critic or a state-independent log_std (evolution strategies) leaves
  // them empty; whether it may is its own constructor's check.
  if (!s.policy.critic.layers.empty())
    if (std::string p = mlp_problem(s.policy.critic, s.obs_dim, 1, "a learner's critic"); !p.empty()) return p;
  if (s.policy.log_std.size() != s.act_dim && s.policy.log_std.size() != 0)
    return "a learner's log_std does not match its action width";
  try {
    nn::for_each_tensor([](auto...) {}, s.policy, s.adam.m, s.adam.v);
  } catch (const std::invalid_argument&) {
    return "a learner's Adam moments differ in shape from its parameters";
  }
  if (s.obs_stats.mean.size() != static_cast<std::size_t>(s.obs_dim))
    return "a learner's observation statistics do not match its observation width";
  if (s.return_stats.mean.size() != 1) return "a learner's return statistics are not one-dimensional";
  return "";
}

}  // namespace erl2d::io
