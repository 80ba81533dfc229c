#include "evo/finish_mutant.h"

#include <string>

#include "core/error.h"
#include "evo/add_remove_segment.h"
#include "evo/segment_geometry.h"
#include "morph/validate.h"

namespace erl2d::evo {

MutationResult finish_mutant(std::optional<MutationResult> r, const morph::Morphology& parent,
                             const morph::MorphLimits& limits, std::string_view operator_name) {
  if (!r) return {parent, "no valid mutation"};
  rest_on_ground(r->child, kRestClearance);
  try {
    morph::validate(r->child, limits);
  } catch (const InputError& e) {
    throw RuntimeError(std::string(operator_name) + " (" + r->description + ") made an invalid body, a bug in erl2d: " +
                       e.what());
  }
  return std::move(*r);
}

}  // namespace erl2d::evo
