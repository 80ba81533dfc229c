#include "evo/mutation_params.h"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "core/error.h"

namespace erl2d::evo {
namespace {

// lo <= v <= hi, and finite (NaN fails every comparison).
bool in(double v, double lo, double hi) { return v >= lo && v <= hi; }

void bounds_pair(double lo, double hi, const char* lo_key, const char* hi_key, double floor, double ceiling,
                 const char* unit) {
  require_config(in(lo, floor, ceiling), lo_key, fmt::format("must be in [{}, {}] {}", floor, ceiling, unit));
  require_config(in(hi, floor, ceiling), hi_key, fmt::format("must be in [{}, {}] {}", floor, ceiling, unit));
  require_config(lo <= hi, hi_key, fmt::format("must be >= {} ({})", lo_key, lo));
}

void weight(double w, const char* key) {
  require_config(in(w, 0, 1e6), key, "must be a weight in [0, 1e6] (0 turns the choice off)");
}

}  // namespace

void validate(const MutationParams& p) {
  require_config(in(p.scale_min, 0.1, 1), "mutation.scale_min", "must be in [0.1, 1]; default 0.8");
  require_config(in(p.scale_max, 1, 10), "mutation.scale_max", "must be in [1, 10]; default 1.25");
  require_config(p.scale_min < p.scale_max, "mutation.scale_max", "must be > mutation.scale_min");
  // Box2D needs shapes a few linear slops (5 mm) wide; sim builds a capsule's box above 2 cm.
  bounds_pair(p.length_min, p.length_max, "mutation.length_min", "mutation.length_max", 0.02, 10, "m");
  bounds_pair(p.radius_min, p.radius_max, "mutation.radius_min", "mutation.radius_max", 0.01, 5, "m");
  bounds_pair(p.range_min, p.range_max, "mutation.range_min", "mutation.range_max", 0.5, 180, "degrees");
  bounds_pair(p.gear_min, p.gear_max, "mutation.gear_min", "mutation.gear_max", 0.001, 1e6, "N m");
  weight(p.reshape_length_weight, "mutation.reshape_length_weight");
  weight(p.reshape_thickness_weight, "mutation.reshape_thickness_weight");
  weight(p.reshape_range_weight, "mutation.reshape_range_weight");
  weight(p.reshape_gear_weight, "mutation.reshape_gear_weight");
  weight(p.reshape_box_weight, "mutation.reshape_box_weight");
  require_config(p.reshape_length_weight + p.reshape_thickness_weight + p.reshape_range_weight +
                         p.reshape_gear_weight + p.reshape_box_weight > 0,
                 "mutation.reshape_length_weight", "the five reshape_*_weight keys may not all be 0");
  require_config(in(p.limb_length, p.length_min, p.length_max), "mutation.limb_length",
                 fmt::format("must be in [mutation.length_min, mutation.length_max] = [{}, {}] m", p.length_min,
                             p.length_max));
  require_config(in(p.limb_radius, p.radius_min, p.radius_max), "mutation.limb_radius",
                 fmt::format("must be in [mutation.radius_min, mutation.radius_max] = [{}, {}] m", p.radius_min,
                             p.radius_max));
  require_config(in(p.limb_torso_probability, 0, 1), "mutation.limb_torso_probability", "must be in [0, 1]");
  require_config(in(p.limb_two_segment_probability, 0, 1), "mutation.limb_two_segment_probability",
                 "must be in [0, 1]");
  weight(p.part_capsule_weight, "mutation.part_capsule_weight");
  weight(p.part_box_weight, "mutation.part_box_weight");
  weight(p.part_sphere_weight, "mutation.part_sphere_weight");
  require_config(p.part_capsule_weight + p.part_box_weight + p.part_sphere_weight > 0, "mutation.part_capsule_weight",
                 "the three part_*_weight keys may not all be 0");
  weight(p.add_weight, "mutation.add_weight");
  weight(p.remove_weight, "mutation.remove_weight");
  weight(p.reshape_weight, "mutation.reshape_weight");
  weight(p.grow_weight, "mutation.grow_weight");
  require_config(p.add_weight + p.remove_weight + p.reshape_weight + p.grow_weight > 0, "mutation.add_weight",
                 "add_weight, remove_weight, reshape_weight and grow_weight may not all be 0");
  require_config(p.draws >= 1 && p.draws <= 64, "mutation.draws", "must be in [1, 64]; default 8");
}

}  // namespace erl2d::evo
