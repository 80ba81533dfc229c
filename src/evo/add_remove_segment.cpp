#include "evo/add_remove_segment.h"

#include <optional>

#include "core/error.h"
#include "evo/add_segment.h"
#include "evo/remove_segment.h"
#include "evo/segment_geometry.h"
#include "morph/validate.h"

namespace erl2d::evo {

namespace {

class AddRemoveSegment final : public Mutation {
 public:
  std::string_view name() const override { return "add-remove-segment"; }

  MutationResult mutate(const morph::Morphology& parent, Stream& rng, const morph::MorphLimits& limits) const override {
    const bool add_first = rng.uniform_double() < 0.5;  // the thesis: add or remove, 0.5 each
    std::optional<MutationResult> r = add_first ? add_segment(parent, rng, limits) : remove_segment(parent, rng);
    // The other edit when the chosen one is impossible: a mutant should differ from its parent.
    if (!r) r = add_first ? remove_segment(parent, rng) : add_segment(parent, rng, limits);
    if (!r) return {parent, "no valid mutation"};
    rest_on_ground(r->child, kRestClearance);
    try {
      morph::validate(r->child, limits);
    } catch (const InputError& e) {
      // The parent was valid and the edits keep every rule: an invalid child is erl2d's fault.
      throw RuntimeError("add-remove-segment (" + r->description + ") made an invalid body, a bug in erl2d: " +
                         e.what());
    }
    return std::move(*r);
  }
};

}  // namespace

std::unique_ptr<Mutation> make_add_remove_segment() { return std::make_unique<AddRemoveSegment>(); }

}  // namespace erl2d::evo
