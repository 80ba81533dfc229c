#include "evo/keep_best_half_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace erl2d::evo {

namespace {

class KeepBestHalf final : public Selection {
 public:
  std::string_view name() const override { return "keep-best-half"; }

  std::vector<std::size_t> survivors(std::span<const Individual> pop, Stream& /*rng*/) const override {
    std::vector<std::size_t> order(pop.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    // A total order (index last), so the result cannot depend on the sort algorithm.
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const double fa = ranked_fitness(pop[a]), fb = ranked_fitness(pop[b]);
      if (fa != fb) return fa > fb;
      if (pop[a].age != pop[b].age) return pop[a].age < pop[b].age;
      if (pop[a].id != pop[b].id) return pop[a].id < pop[b].id;
      return a < b;
    });
    order.resize((pop.size() + 1) / 2);
    std::sort(order.begin(), order.end());
    return order;
  }
};

}  // namespace

std::unique_ptr<Selection> make_keep_best_half_selection() { return std::make_unique<KeepBestHalf>(); }

}  // namespace erl2d::evo
