#pragma once
// The settings of the shape operators ("reshape", "grow-limb", "body-edit"): config section
// [mutation] (docs/configuration.md; what each operator does with them: docs/evolution.md).
//
// Every key is written into a resolved config only when it differs from its default, and the
// section itself only when one of its keys is written, so configs older than these operators
// keep their text and config hash. The thesis operator add-remove-segment and the plug-ins read
// none of them.
#include <concepts>
#include <map>
#include <string>
#include <type_traits>

#include "core/config_field.h"

namespace erl2d::evo {

struct MutationParams {
  // Reshape: the factor f of one step is log-uniform in [scale_min, scale_max].
  double scale_min = 0.8;             // smallest factor of one reshape step; typical 0.5-0.95
  double scale_max = 1.25;            // largest factor; typical 1.05-2
  // Bounds a reshaped part is clamped to (a part already outside them is clamped into them).
  double length_min = 0.05;           // shortest capsule axis or box length (2 half_x), m
  double length_max = 1.0;            // longest, m
  double radius_min = 0.02;           // thinnest capsule or sphere radius or box half thickness (half_z), m
  double radius_max = 0.3;            // thickest, m
  double range_min = 5;               // narrowest hinge half range, degrees (whatever the file's unit)
  double range_max = 90;              // widest hinge half range, degrees
  double gear_min = 10;               // weakest motor gear, N m per unit control
  double gear_max = 1000;             // strongest motor gear, N m per unit control
  // Reshape: what one step changes, by weight (0 turns a kind off; at least one must be > 0).
  double reshape_length_weight = 1;     // a capsule's or box's length
  double reshape_thickness_weight = 1;  // a capsule's or sphere's radius, a box's half thickness
  double reshape_range_weight = 1;      // a hinge's range
  double reshape_gear_weight = 1;       // a motor's gear
  double reshape_box_weight = 0;        // a capsule becomes a box of the same extent
  // Grow-limb: the new limb.
  double limb_length = 0.28;                // length of each new segment, m (the baseline's thigh)
  double limb_radius = 0.08;                // radius (capsule) or half thickness (box) of a new segment, m
  double limb_torso_probability = 0.5;      // chance that the limb grows on the torso rather than a segment
  double limb_two_segment_probability = 0.5;  // chance of a two-segment leg rather than one segment
  // Grow-limb: the shape of each new part, by weight (at least one > 0).
  double part_capsule_weight = 1;     // a capsule (as every baseline part)
  double part_box_weight = 0;         // a box
  double part_sphere_weight = 0;      // a sphere
  // Body-edit: which edit, by weight (at least one > 0).
  double add_weight = 1;              // the thesis' add (a copy at a segment's distal end)
  double remove_weight = 1;           // the thesis' remove (a segment with its subtree)
  double reshape_weight = 1;          // reshape
  double grow_weight = 1;             // grow-limb
  int draws = 8;                      // picks reshape and grow-limb try before giving up, in [1, 64]
  // [mutation.NAME] of experiment.mutation when it is a plug-in with a section (plugin_section.h):
  // the keys the config set. Not one of the fields below: exp's config reader and writer handle it.
  std::map<std::string, double> plugin;
  bool operator==(const MutationParams&) const = default;
};

// The keys of config section [mutation], in file order (core/config_field.h); all came after
// published configs, so each is written only when it differs from its default.
template <class P, class V>
  requires std::same_as<std::remove_const_t<P>, MutationParams>
void visit_fields(P& p, V&& v) {
  v(FieldInfo{"scale_min", "", true}, p.scale_min);
  v(FieldInfo{"scale_max", "", true}, p.scale_max);
  v(FieldInfo{"length_min", "m", true}, p.length_min);
  v(FieldInfo{"length_max", "m", true}, p.length_max);
  v(FieldInfo{"radius_min", "m", true}, p.radius_min);
  v(FieldInfo{"radius_max", "m", true}, p.radius_max);
  v(FieldInfo{"range_min", "deg", true}, p.range_min);
  v(FieldInfo{"range_max", "deg", true}, p.range_max);
  v(FieldInfo{"gear_min", "N m", true}, p.gear_min);
  v(FieldInfo{"gear_max", "N m", true}, p.gear_max);
  v(FieldInfo{"reshape_length_weight", "", true}, p.reshape_length_weight);
  v(FieldInfo{"reshape_thickness_weight", "", true}, p.reshape_thickness_weight);
  v(FieldInfo{"reshape_range_weight", "", true}, p.reshape_range_weight);
  v(FieldInfo{"reshape_gear_weight", "", true}, p.reshape_gear_weight);
  v(FieldInfo{"reshape_box_weight", "", true}, p.reshape_box_weight);
  v(FieldInfo{"limb_length", "m", true}, p.limb_length);
  v(FieldInfo{"limb_radius", "m", true}, p.limb_radius);
  v(FieldInfo{"limb_torso_probability", "", true}, p.limb_torso_probability);
  v(FieldInfo{"limb_two_segment_probability", "", true}, p.limb_two_segment_probability);
  v(FieldInfo{"part_capsule_weight", "", true}, p.part_capsule_weight);
  v(FieldInfo{"part_box_weight", "", true}, p.part_box_weight);
  v(FieldInfo{"part_sphere_weight", "", true}, p.part_sphere_weight);
  v(FieldInfo{"add_weight", "", true}, p.add_weight);
  v(FieldInfo{"remove_weight", "", true}, p.remove_weight);
  v(FieldInfo{"reshape_weight", "", true}, p.reshape_weight);
  v(FieldInfo{"grow_weight", "", true}, p.grow_weight);
  v(FieldInfo{"draws", "", true}, p.draws);
}

// Throws InputError naming the config key (mutation.KEY) of the first value out of range.
void validate(const MutationParams& p);

}  // namespace erl2d::evo
