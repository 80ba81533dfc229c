#include "exp/controller_streams.h"

#include "exp/train_episode.h"

namespace erl2d::exp {
namespace {

// The second index under Purpose::kController: which of a controller's streams.
enum What : std::uint64_t { kInit = 0, kSample = 1, kMinibatch = 2, kReset = 3, kCopySample = 4, kCopyMinibatch = 5 };

Stream stream(std::uint64_t seed, std::uint64_t individual, int controller, What what) {
  return Stream(seed, Purpose::kController, {individual, static_cast<std::uint64_t>(controller), what});
}

}  // namespace

rl::LearnerSeeds controller_seeds(std::uint64_t seed, std::uint64_t individual, int controller) {
  if (controller == 0) return learner_seeds(seed, {individual});
  return rl::LearnerSeeds{stream(seed, individual, controller, kInit), stream(seed, individual, controller, kSample),
                          stream(seed, individual, controller, kMinibatch)};
}

Stream controller_reset_stream(std::uint64_t seed, std::uint64_t individual, int controller, std::uint64_t episode) {
  if (controller == 0) return Stream(seed, Purpose::kEnvReset, {individual, episode});
  return Stream(seed, Purpose::kController, {individual, static_cast<std::uint64_t>(controller), kReset, episode});
}

rl::LearnerState controller_copy(const rl::LearnerState& best, std::uint64_t seed, std::uint64_t individual,
                                 int controller, int generation) {
  rl::LearnerState s = best;
  if (controller == 0) return s;
  const auto c = static_cast<std::uint64_t>(controller), g = static_cast<std::uint64_t>(generation);
  s.action_stream = Stream(seed, Purpose::kController, {individual, c, kCopySample, g}).state();
  s.minibatch_stream = Stream(seed, Purpose::kController, {individual, c, kCopyMinibatch, g}).state();
  return s;
}

}  // namespace erl2d::exp
