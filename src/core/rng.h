#pragma once
// Counter-based random streams (Philox4x32-10) with splitting keyed by (seed, purpose, indices).
//
// Every random draw in erl2d comes from a Stream made for one purpose and one set of indices
// (trial seed, generation, individual, episode ...). A stream's numbers depend only on its key
// and how many numbers were drawn before, never on which thread draws them or in which order
// streams are used, so parallel evaluation cannot change a bit. The distributions below are
// erl2d's own (std::*_distribution are implementation-defined and differ between libraries).
#include <array>
#include <cstdint>
#include <initializer_list>
#include <string_view>

namespace erl2d {

// Purposes: one constant per use of randomness. Append only; never renumber (it moves goldens).
enum class Purpose : std::uint32_t {
  kTest = 0,            // unit tests
  kSimActions = 1,      // scripted random actions in `erl2d simulate`
  kEnvReset = 2,        // initial-state noise of an episode
  kPolicyInit = 3,      // controller weight initialisation
  kPolicySample = 4,    // Gaussian action sampling during rollouts
  kMinibatch = 5,       // PPO minibatch permutations
  kMutation = 6,        // morphology mutation
  kSelection = 7,       // parent choice and selection tie-breaks
  kTerrain = 8,         // the rough terrain of a trial (sim/terrain.cpp), keyed by the trial seed alone
  kController = 9,      // every stream of an individual's controllers 1..K-1 (exp/controller_streams.h); controller 0 keeps today's
  kDesign = 10,         // design learning's body samples (exp/design_learning.h), keyed (individual, controller, episode)
};

// The complete, serialisable state of a stream.
struct StreamState {
  std::array<std::uint32_t, 2> key{};      // Philox key, derived from (seed, purpose, indices)
  std::uint64_t counter = 0;               // index of the next 128-bit block
  std::uint32_t used = 4;                  // words of `block` already handed out (4 = none left)
  std::array<std::uint32_t, 4> block{};    // the current block of four 32-bit outputs
  bool operator==(const StreamState&) const = default;
};

class Stream {
 public:
  // A stream for `purpose` under `seed`, further split by up to any number of indices.
  Stream(std::uint64_t seed, Purpose purpose, std::initializer_list<std::uint64_t> indices = {});
  explicit Stream(const StreamState& state) : state_(state) {}

  // A child stream keyed by this stream's key and `index`; independent of how much this
  // stream has been used.
  Stream split(std::uint64_t index) const;

  std::uint32_t next_u32();
  std::uint64_t next_u64();
  // Uniform in [0, 1) with 24 (float) or 53 (double) random bits.
  float uniform_float();
  double uniform_double();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi);
  // Uniform integer in [0, n), unbiased (rejection sampling); n > 0.
  std::uint64_t below(std::uint64_t n);
  // Standard normal by Box-Muller on the deterministic log and cos (one value per call).
  double normal();

  const StreamState& state() const { return state_; }

 private:
  void refill();
  StreamState state_;
};

// Philox4x32-10 block function, exposed for known-answer tests.
std::array<std::uint32_t, 4> philox4x32(std::array<std::uint32_t, 4> counter,
                                        std::array<std::uint32_t, 2> key);

}  // namespace erl2d
