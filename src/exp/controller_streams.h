#pragma once
// The random streams of an individual's K controllers (experiment.controllers_per_body).
// Controller 0 uses exactly the streams a one-controller trial always used, so K = 1 is the
// thesis' trial bit for bit; controllers 1..K-1 draw every number from Purpose::kController,
// keyed by (individual, controller, what), so no stream of one controller is another's:
//   - a fresh controller's weights, actions, minibatches: (id, k, kInit / kSample / kMinibatch);
//   - each episode's reset noise: (id, k, kReset, the controller's episode count);
//   - a survivor's copy of its best controller into slot k after generation g: action and
//     minibatch streams re-keyed to (id, k, kCopySample / kCopyMinibatch, g), so the K copies
//     train on differently from the same weights.
#include <cstdint>

#include "core/rng.h"
#include "rl/learner_state.h"
#include "rl/ppo_learner.h"

namespace erl2d::exp {

// The streams of a fresh learner for controller `controller` of `individual` under `seed`.
rl::LearnerSeeds controller_seeds(std::uint64_t seed, std::uint64_t individual, int controller);

// The reset noise of episode `episode` (the learner's own count) of that controller.
Stream controller_reset_stream(std::uint64_t seed, std::uint64_t individual, int controller, std::uint64_t episode);

// `best` (a survivor's best controller after generation `generation`) as it starts in slot
// `controller` of the next generation: slot 0 gets it exactly; a slot >= 1 the same state with
// its action and minibatch streams re-keyed for that slot.
rl::LearnerState controller_copy(const rl::LearnerState& best, std::uint64_t seed, std::uint64_t individual,
                                 int controller, int generation);

}  // namespace erl2d::exp
