#pragma once
// SVG drawings of a compiled body: shapes, hinges and motors labelled, at any pose.
// Plain arithmetic in float on the drawing side only; nothing here feeds back into a run.
#include <span>
#include <string>

#include "sim/model.h"
#include "sim/world.h"

namespace erl2d::viz {

struct SvgOptions {
  float pixels_per_metre = 400;  // drawing scale; the body is about 1.2 m wide
  bool labels = true;            // write link, joint and motor names
  std::string title;             // caption under the drawing; empty = model summary only
};

// The body at its rest pose (every link at its origin, angle 0).
std::string render_rest_svg(const sim::Model& model, const SvgOptions& options);
// The body at `pose` (one LinkState per link, as World::link_state gives).
std::string render_pose_svg(const sim::Model& model, std::span<const sim::LinkState> pose,
                            const SvgOptions& options);

}  // namespace erl2d::viz
