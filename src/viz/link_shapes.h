#pragma once
// Drawing pieces shared by the pictures: a link's shapes and hinges as SVG elements, and the
// extent of a body at a pose. Drawing only (float, <cmath>); nothing feeds back into a run.
#include <span>
#include <string>

#include "draw/canvas.h"

#include "sim/model.h"
#include "sim/world.h"

namespace erl2d::viz {

// World metres to picture pixels: px = (x - x0) * k, py = (y1 - y) * k (SVG's y points down).
struct PixelMap {
  float x0 = 0;   // world x at the picture's left edge, m
  float y1 = 0;   // world y at the picture's top edge, m
  float k = 100;  // pixels per metre
  float X(float x) const { return (x - x0) * k; }
  float Y(float y) const { return (y1 - y) * k; }
};

// World-axis bounds of what is drawn, m.
struct Bounds {
  float x0 = 1e30f, x1 = -1e30f, y0 = 1e30f, y1 = -1e30f;
  void grow(float x, float y, float r);
  void grow(const Bounds& b);
};

// The colour of link l (render_pose_svg's palette; only the torso, link 0, is red).
const char* link_colour(std::size_t l);

// The shapes of link l at pose s, as SVG elements (fill from the enclosing group).
std::string link_shapes_svg(const sim::Model& model, std::size_t l, const sim::LinkState& s, const PixelMap& m);
// The hinge dots of the joints whose child is link l (white, ringed black when motorized).
std::string link_hinges_svg(const sim::Model& model, std::size_t l, const sim::LinkState& s, const PixelMap& m,
                            float dot_radius);

// The same shapes and hinges drawn on a draw::Canvas (video frames): shapes filled with `fill`.
void draw_link_shapes(draw::Canvas& canvas, const sim::Model& model, std::size_t l, const sim::LinkState& s,
                      const PixelMap& m, const draw::Colour& fill);
void draw_link_hinges(draw::Canvas& canvas, const sim::Model& model, std::size_t l, const sim::LinkState& s,
                      const PixelMap& m, float dot_radius);

// Bounds of the whole body at pose (one LinkState per link).
Bounds body_bounds(const sim::Model& model, std::span<const sim::LinkState> pose);
// Every link at its rest origin, angle 0.
std::vector<sim::LinkState> rest_pose(const sim::Model& model);

}  // namespace erl2d::viz
