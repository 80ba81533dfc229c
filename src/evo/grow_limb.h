#pragma once
// New limbs, registered as "grow-limb" (docs/evolution.md, "grow-limb"): a new hinged, motorized
// segment, or a two-segment leg, grows out of the torso or any segment at a site and angle drawn
// from the stream, so that a body that lost a leg can grow one again.
#include <cstddef>
#include <memory>
#include <optional>

#include "core/rng.h"
#include "evo/mutation.h"
#include "evo/mutation_params.h"
#include "evo/part_shapes.h"
#include "morph/morphology.h"

namespace erl2d::evo {

// Where and what to grow.
struct LimbSite {
  std::size_t host = 0;                // the body it grows on, in tree order (0 = the torso)
  double t = 1;                        // where along the host's first geom's axis (0 proximal, 1 distal; capsule, box)
  int angle = -90;                     // direction of the limb from +x towards +z, whole degrees in [-180, 180)
  PartShape first = PartShape::kCapsule;        // shape of the first new segment
  std::optional<PartShape> second;              // shape of the second (hanging straight down), if any
};

// Grows the limb of `s` (docs/evolution.md): the first segment's body sits on the host's surface
// in direction `angle` from the host's axis point at t (a sphere's: its centre), hinged there;
// the second's at the first's distal end. Nothing when it does not fit: the tree would exceed
// limits.max_segments, the first segment overlaps at rest a geom of any body but the host, or the
// second one a geom of any body but the first. Not yet re-rested nor validated.
std::optional<MutationResult> grow_limb_at(const morph::Morphology& parent, const LimbSite& s,
                                           const morph::MorphLimits& limits, const MutationParams& p);

// Up to p.draws sites drawn from rng (the draw order of docs/evolution.md), the first that fits
// grown. Nothing, and no draw, when even one segment would exceed limits.max_segments.
std::optional<MutationResult> grow_limb(const morph::Morphology& parent, Stream& rng,
                                        const morph::MorphLimits& limits, const MutationParams& p);

// The operator (name() "grow-limb"): grow_limb, then re-rested and validated; "no valid
// mutation" (the parent) when nothing fits.
std::unique_ptr<Mutation> make_grow_limb(const MutationParams& p);

}  // namespace erl2d::evo
