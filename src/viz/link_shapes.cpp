#include "viz/link_shapes.h"

#include "viz/link_frame.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <utility>
#include <vector>

namespace erl2d::viz {

void Bounds::grow(float x, float y, float r) {
  x0 = std::min(x0, x - r);
  x1 = std::max(x1, x + r);
  y0 = std::min(y0, y - r);
  y1 = std::max(y1, y + r);
}

void Bounds::grow(const Bounds& b) {
  x0 = std::min(x0, b.x0);
  x1 = std::max(x1, b.x1);
  y0 = std::min(y0, b.y0);
  y1 = std::max(y1, b.y1);
}

namespace {

// The corners of box shape `sh` of a link at pose s, world m, in drawing order.
std::array<Pt, 4> box_corners(const sim::LinkState& s, const sim::ShapeModel& sh) {
  const float c = std::cos(sh.angle), sn = std::sin(sh.angle);
  std::array<Pt, 4> out;
  std::size_t i = 0;
  for (auto [u, v] : {std::pair{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}})
    out[i++] = to_world(s, sh.center.x + c * u * sh.half_w - sn * v * sh.half_h,
                        sh.center.y + sn * u * sh.half_w + c * v * sh.half_h);
  return out;
}

// f(anchor, motorized) for each joint whose child is link l: its anchor in world m at pose s.
template <class F>
void for_each_hinge(const sim::Model& model, std::size_t l, const sim::LinkState& s, F f) {
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const sim::JointModel& jm = model.joints[j];
    if (jm.child_link != static_cast<int>(l)) continue;
    const sim::LinkModel& child = model.links[l];
    bool motor = false;
    for (const sim::MotorModel& mo : model.motors) motor = motor || mo.joint == static_cast<int>(j);
    f(to_world(s, jm.anchor.x - child.origin.x, jm.anchor.y - child.origin.y), motor);
  }
}

}  // namespace

// The torso alone is red: the other links cycle through the rest of the palette.
const char* link_colour(std::size_t l) { return l == 0 ? kLinkColours[0] : kLinkColours[1 + (l - 1) % (std::size(kLinkColours) - 1)]; }

std::string link_shapes_svg(const sim::Model& model, std::size_t l, const sim::LinkState& s, const PixelMap& m) {
  std::string out;
  for (const sim::ShapeModel& sh : model.links[l].shapes) {
    if (sh.kind == sim::ShapeKind::kCircle) {
      const Pt c = to_world(s, sh.center.x, sh.center.y);
      out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\"/>\n", m.X(c.x), m.Y(c.y), sh.radius * m.k);
    } else {
      std::string pts;
      for (const Pt& p : box_corners(s, sh)) pts += fmt::format("{:.1f},{:.1f} ", m.X(p.x), m.Y(p.y));
      out += fmt::format("<polygon points=\"{}\"/>\n", pts);
    }
  }
  return out;
}

std::string link_hinges_svg(const sim::Model& model, std::size_t l, const sim::LinkState& s, const PixelMap& m,
                            float dot_radius) {
  std::string out;
  for_each_hinge(model, l, s, [&](const Pt& p, bool motor) {
    out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"#fff\" stroke=\"#000\" "
                       "stroke-width=\"{:.1f}\"/>\n",
                       m.X(p.x), m.Y(p.y), dot_radius, motor ? dot_radius / 2 : dot_radius / 6);
  });
  return out;
}

void draw_link_shapes(draw::Canvas& canvas, const sim::Model& model, std::size_t l, const sim::LinkState& s,
                      const PixelMap& m, const draw::Colour& fill) {
  for (const sim::ShapeModel& sh : model.links[l].shapes) {
    if (sh.kind == sim::ShapeKind::kCircle) {
      const Pt c = to_world(s, sh.center.x, sh.center.y);
      canvas.circle({m.X(c.x), m.Y(c.y)}, sh.radius * m.k, {.fill = fill, .stroke = {}});
    } else {
      std::vector<draw::Point> pts;
      for (const Pt& p : box_corners(s, sh)) pts.push_back({m.X(p.x), m.Y(p.y)});
      canvas.polygon(pts, {.fill = fill, .stroke = {}});
    }
  }
}

void draw_link_hinges(draw::Canvas& canvas, const sim::Model& model, std::size_t l, const sim::LinkState& s,
                      const PixelMap& m, float dot_radius) {
  for_each_hinge(model, l, s, [&](const Pt& p, bool motor) {
    canvas.circle({m.X(p.x), m.Y(p.y)}, dot_radius,
                  {.fill = draw::Colour::hex("#ffffff"),
                   .stroke = draw::Stroke{draw::Colour{}, motor ? dot_radius / 2 : dot_radius / 6}});
  });
}

Bounds body_bounds(const sim::Model& model, std::span<const sim::LinkState> pose) {
  Bounds b;
  for (std::size_t l = 0; l < model.links.size(); ++l)
    for (const sim::ShapeModel& s : model.links[l].shapes) {
      const Pt c = to_world(pose[l], s.center.x, s.center.y);
      b.grow(c.x, c.y, s.kind == sim::ShapeKind::kCircle ? s.radius : std::hypot(s.half_w, s.half_h));
    }
  return b;
}

std::vector<sim::LinkState> rest_pose(const sim::Model& model) {
  std::vector<sim::LinkState> pose(model.links.size());
  for (std::size_t l = 0; l < model.links.size(); ++l)
    pose[l] = {model.links[l].origin.x, model.links[l].origin.y, 0, 0, 0, 0};
  return pose;
}

}  // namespace erl2d::viz
