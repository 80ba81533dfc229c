// Tournament selection, registered as "tournament": the course assignment (docs/course/assignment.md).
//
// THIS IS THE STUDENT'S FILE. The body of survivors() below is a placeholder that keeps the
// first half of the population and draws nothing: it compiles and runs, and `tools/grade`
// reports where its results first leave the golden. Replace it with tournament selection
// exactly as the handout specifies (tournament size, the order of the draws, ties).
//
// Keep make_tournament_selection the only name this file defines outside the anonymous
// namespace (src/evo/plugins/plugins.def registers it; nothing else is needed).
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "evo/selection.h"

namespace erl2d::evo {
namespace {

[[maybe_unused]] constexpr std::size_t kTournamentSize = 3;  // contestants drawn per tournament (for your code)

class Tournament final : public Selection {
 public:
  std::string_view name() const override { return "tournament"; }

  // pop: the evaluated population (fitness set, NaN = failed). rng: the generation's selection
  // stream; draw from it only with rng.below(n). Return the survivors' indices, ascending.
  std::vector<std::size_t> survivors(std::span<const Individual> pop, Stream& rng) const override {
    (void)rng;
    // TODO(student): replace this placeholder (it keeps individuals 0 .. ceil(n/2) - 1).
    std::vector<std::size_t> keep;
    for (std::size_t i = 0; i < (pop.size() + 1) / 2; ++i) keep.push_back(i);
    return keep;
  }
};

}  // namespace

std::unique_ptr<Selection> make_tournament_selection() { return std::make_unique<Tournament>(); }

}  // namespace erl2d::evo
