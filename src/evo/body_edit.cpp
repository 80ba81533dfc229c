#include "evo/body_edit.h"

#include <array>
#include <optional>

#include "evo/add_segment.h"
#include "evo/finish_mutant.h"
#include "evo/grow_limb.h"
#include "evo/remove_segment.h"
#include "evo/reshape.h"
#include "evo/weighted_pick.h"

namespace erl2d::evo {
namespace {

class BodyEdit final : public Mutation {
 public:
  explicit BodyEdit(const MutationParams& p) : p_(p) {}
  std::string_view name() const override { return "body-edit"; }

  MutationResult mutate(const morph::Morphology& parent, Stream& rng, const morph::MorphLimits& limits) const override {
    const std::array<double, 4> weights{p_.add_weight, p_.remove_weight, p_.reshape_weight, p_.grow_weight};
    const std::size_t chosen = pick_weighted(rng, weights);
    std::optional<MutationResult> r;
    for (std::size_t k = 0; k < weights.size() && !r; ++k) {
      const std::size_t e = (chosen + k) % weights.size();
      if (!(weights[e] > 0)) continue;  // turned off: never tried
      switch (e) {
        case 0: r = add_segment(parent, rng, limits); break;
        case 1: r = remove_segment(parent, rng); break;
        case 2: r = reshape_segment(parent, rng, p_); break;
        default: r = grow_limb(parent, rng, limits, p_); break;
      }
    }
    return finish_mutant(std::move(r), parent, limits, name());
  }

 private:
  MutationParams p_;
};

}  // namespace

std::unique_ptr<Mutation> make_body_edit(const MutationParams& p) { return std::make_unique<BodyEdit>(p); }

}  // namespace erl2d::evo
