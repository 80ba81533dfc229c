#include "evo/design_scale.h"

#include <limits>
#include <optional>
#include <stdexcept>

#include "evo/finish_mutant.h"
#include "evo/reshape.h"

namespace erl2d::evo {

ScaledBody scale_segments(const morph::Morphology& base, std::span<const double> factors, const MutationParams& p,
                          const morph::MorphLimits& limits) {
  const auto bodies = static_cast<std::size_t>(morph::count_segments(base.root));
  if (factors.size() != 2 * bodies) throw std::invalid_argument("evo::scale_segments: two factors per segment");
  for (const double f : factors)
    if (!(f > 0) || f == std::numeric_limits<double>::infinity())
      throw std::invalid_argument("evo::scale_segments: factors must be positive and finite");
  ScaledBody out;
  out.applied.assign(factors.size(), false);
  std::optional<MutationResult> edited;
  for (const ReshapeKind kind : {ReshapeKind::kLength, ReshapeKind::kThickness})
    for (std::size_t b = 0; b < bodies; ++b) {
      const std::size_t k = 2 * b + (kind == ReshapeKind::kLength ? 0 : 1);
      const morph::Morphology& current = edited ? edited->child : base;
      if (auto r = reshape_body(current, b, kind, factors[k], p)) {
        edited = std::move(r);
        out.applied[k] = true;
      }
    }
  if (edited) edited->description = "design sample";
  out.body = finish_mutant(std::move(edited), base, limits, "design").child;
  return out;
}

}  // namespace erl2d::evo
