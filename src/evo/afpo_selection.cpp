#include "evo/afpo_selection.h"

#include <cmath>
#include <limits>

namespace erl2d::evo {

namespace {

// The thesis says an agent is removed if another has "both a higher fitness and a lower age",
// both strict. Read literally that can never remove anyone in generation 0, where every age is
// 0, so the population would stay the initial one forever, while the thesis says changes begin
// at generation one. Standard AFPO dominance (one criterion may tie if the other is strictly
// better) removes all but the fittest of equal-aged individuals, which is what it describes.
class AfpoSelection final : public Selection {
 public:
  std::string_view name() const override { return "afpo"; }

  // rng is unused: dominance alone decides, and exact ties all survive rather than being drawn.
  std::vector<std::size_t> survivors(std::span<const Individual> pop, Stream& /*rng*/) const override {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < pop.size(); ++i) {
      bool dominated = false;
      for (std::size_t j = 0; j < pop.size() && !dominated; ++j)
        dominated = j != i && afpo_dominates(pop[j], pop[i]);
      if (!dominated) out.push_back(i);
    }
    return out;
  }
};

}  // namespace

bool afpo_dominates(const Individual& j, const Individual& i) {
  const double fj = ranked_fitness(j), fi = ranked_fitness(i);
  return fj >= fi && j.age <= i.age && (fj > fi || j.age < i.age);
}

std::unique_ptr<Selection> make_afpo_selection() { return std::make_unique<AfpoSelection>(); }

}  // namespace erl2d::evo
