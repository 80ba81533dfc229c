#pragma once
// The height at which a body's torso stands: the root body's origin above the lowest point of
// any geom of the body at its start pose (joint angles 0, every body frame unrotated), m. That
// is the torso's height when the start pose rests on level ground, whatever height the file
// places it at (Gymnasium's Hopper starts with its foot 4 cm up, so 1.25 m in the file,
// 1.21 m standing). The standing-height reward divides the torso height by it (sim::Model's
// stand_height, env/standing_height_reward.h).
//
// Lowest points as the mutation editor's resting (evo/segment_geometry.h) takes them: capsule
// end points and sphere centres minus the radius, box corners; positions accumulated from the
// root's origin, so a body rested with its lowest point at z = 0 has root.pos.z equal to this,
// bit for bit. Only + - * / and det::sincos (for rotated boxes): the same bits on every machine.
#include "morph/morphology.h"

namespace erl2d::morph {

// The root origin's height above the body's lowest point at rest, m (may be <= 0 for a body
// whose every geom lies above its torso's origin).
double standing_height(const Morphology& m);

}  // namespace erl2d::morph
