// Tournament selection, registered as "tournament": three contestants drawn with replacement
// from the not-yet-selected individuals, the best (higher fitness, NaN below every number; then lower age;
// then lower index) survives, m = ceil(n / 2) times (docs/evolution.md). It is also the course
// assignment's solution (docs/course/assignment.md): a student's kit (tools/make-student-kit)
// carries docs/course/student-kit/src/evo/plugins/tournament_selection.cpp, a placeholder, in
// this file's place. golden/course/tournament.csv and docs/course/rules/tournament.csv were made
// with this code (when it was tests/course/reference_tournament.cpp, linked into a test-only
// erl2d; its code moved here unchanged).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

#include "evo/selection.h"

namespace erl2d::evo {
namespace {

constexpr std::size_t kTournamentSize = 3;  // contestants drawn per tournament

// Whether a beats b: higher fitness, a NaN below every number (-inf too) and two NaNs equal; then
// lower age; then lower index.
bool beats(std::span<const Individual> pop, std::size_t a, std::size_t b) {
  const double fa = pop[a].fitness, fb = pop[b].fitness;
  if (std::isnan(fa) != std::isnan(fb)) return std::isnan(fb);
  if (!std::isnan(fa) && fa != fb) return fa > fb;
  if (pop[a].age != pop[b].age) return pop[a].age < pop[b].age;
  return a < b;
}

class Tournament final : public Selection {
 public:
  std::string_view name() const override { return "tournament"; }

  std::vector<std::size_t> survivors(std::span<const Individual> pop, Stream& rng) const override {
    std::vector<std::size_t> remaining(pop.size());  // not yet selected, ascending
    for (std::size_t i = 0; i < pop.size(); ++i) remaining[i] = i;
    std::vector<std::size_t> chosen;
    const std::size_t wanted = (pop.size() + 1) / 2;
    while (chosen.size() < wanted) {
      std::size_t winner_pos = static_cast<std::size_t>(rng.below(remaining.size()));
      for (std::size_t c = 1; c < kTournamentSize; ++c) {
        const std::size_t pos = static_cast<std::size_t>(rng.below(remaining.size()));
        if (beats(pop, remaining[pos], remaining[winner_pos])) winner_pos = pos;
      }
      chosen.push_back(remaining[winner_pos]);
      remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(winner_pos));
    }
    std::sort(chosen.begin(), chosen.end());
    return chosen;
  }
};

}  // namespace

std::unique_ptr<Selection> make_tournament_selection() { return std::make_unique<Tournament>(); }

}  // namespace erl2d::evo
