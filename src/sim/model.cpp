#include "sim/model.h"

#include <cmath>
#include <fmt/format.h>

#include "core/det_math.h"
#include "core/error.h"
#include "morph/standing_height.h"

namespace erl2d::sim {
namespace {

// Mass properties accumulated in double about the link origin, then stored as float.
struct MassSum {
  double mass = 0, mx = 0, my = 0, inertia = 0;  // kg, kg m, kg m, kg m^2 (about the origin)
  void add(double m, double cx, double cy, double i_centroid) {
    mass += m;
    mx += m * cx;
    my += m * cy;
    inertia += i_centroid + m * (cx * cx + cy * cy);
  }
};

struct Compiler {
  const morph::Morphology& morph;
  const SimParams& params;
  Model model;
  std::vector<MassSum> mass;

  std::string where(int line) const { return located(morph.source.empty() ? "morphology" : morph.source, line, ""); }

  // Adds one geom, given in a body whose origin is at `body` (world, MJCF x-z), to link `li`.
  void add_geom(int li, const morph::Geom& g, double bx, double bz) {
    LinkModel& link = model.links[li];
    const double ox = link.origin.x, oy = link.origin.y;
    const double rho = g.density * params.planar_depth;  // kg/m^2
    ShapeModel s;
    s.friction = static_cast<float>(g.friction);
    switch (g.type) {
      case morph::GeomType::kSphere: {
        const double cx = bx + g.pos.x - ox, cy = bz + g.pos.z - oy, r = g.radius;
        s.kind = ShapeKind::kCircle;
        s.center = {static_cast<float>(cx), static_cast<float>(cy)};
        s.radius = static_cast<float>(r);
        link.shapes.push_back(s);
        const double m = rho * det::kPi * r * r;
        mass[li].add(m, cx, cy, 0.5 * m * r * r);
        break;
      }
      case morph::GeomType::kBox: {
        const double cx = bx + g.pos.x - ox, cy = bz + g.pos.z - oy;
        s.kind = ShapeKind::kBox;
        s.center = {static_cast<float>(cx), static_cast<float>(cy)};
        s.half_w = static_cast<float>(g.half_x);
        s.half_h = static_cast<float>(g.half_z);
        s.angle = static_cast<float>(-morph::to_radians(morph, g.angle));  // about +y = clockwise
        link.shapes.push_back(s);
        const double m = rho * 4.0 * g.half_x * g.half_z;
        mass[li].add(m, cx, cy, m * (g.half_x * g.half_x + g.half_z * g.half_z) / 3.0);
        break;
      }
      case morph::GeomType::kCapsule: {
        const double ax = bx + g.from.x - ox, ay = bz + g.from.z - oy;
        const double cx2 = bx + g.to.x - ox, cy2 = bz + g.to.z - oy;
        const double dx = cx2 - ax, dy = cy2 - ay, len = std::sqrt(dx * dx + dy * dy), r = g.radius;
        const double mx = 0.5 * (ax + cx2), my = 0.5 * (ay + cy2);
        // Shapes: the two end discs, and the rectangle between them when the axis is long enough.
        s.kind = ShapeKind::kCircle;
        s.radius = static_cast<float>(r);
        s.center = {static_cast<float>(ax), static_cast<float>(ay)};
        link.shapes.push_back(s);
        if (len > 1e-9) {
          s.center = {static_cast<float>(cx2), static_cast<float>(cy2)};
          link.shapes.push_back(s);
        }
        if (len > 0.02) {  // Box2D needs a box longer than a few linear slops
          ShapeModel box = s;
          box.kind = ShapeKind::kBox;
          box.center = {static_cast<float>(mx), static_cast<float>(my)};
          box.half_w = static_cast<float>(0.5 * len);
          box.half_h = static_cast<float>(r);
          box.angle = static_cast<float>(det::atan2(dy, dx));
          link.shapes.push_back(box);
        }
        // Exact capsule: rectangle len x 2r plus two half discs whose centroids sit 4r/(3 pi)
        // beyond the ends.
        const double m_rect = rho * len * 2.0 * r;
        const double i_rect = m_rect * (len * len + 4.0 * r * r) / 12.0;
        const double m_half = rho * det::kPi * r * r * 0.5;
        const double d = 4.0 * r / (3.0 * det::kPi);
        const double i_half = m_half * r * r * 0.5 - m_half * d * d + m_half * (0.5 * len + d) * (0.5 * len + d);
        mass[li].add(m_rect + 2.0 * m_half, mx, my, i_rect + 2.0 * i_half);
        break;
      }
    }
  }

  void add_body(const morph::Body& b, int li, double px, double pz, int parent_link) {
    const double bx = px + b.pos.x, bz = pz + b.pos.z;
    if (b.joint && parent_link >= 0) {
      const morph::Joint& j = *b.joint;
      LinkModel link;
      link.name = b.name;
      link.parent = parent_link;
      link.origin = {static_cast<float>(bx), static_cast<float>(bz)};
      model.links.push_back(std::move(link));
      mass.emplace_back();
      li = static_cast<int>(model.links.size()) - 1;
      JointModel jm;
      jm.name = j.name;
      jm.parent_link = parent_link;
      jm.child_link = li;
      jm.anchor = {static_cast<float>(bx + j.pos.x), static_cast<float>(bz + j.pos.z)};
      // MJCF hinge about (0, s, 0): q rotates the child by s*q about +y, i.e. by -s*q in Box2D.
      jm.sign = static_cast<float>(-j.axis_sign);
      jm.limited = j.limited;
      const double lo = morph::to_radians(morph, j.range_lo), hi = morph::to_radians(morph, j.range_hi);
      jm.lower = static_cast<float>(jm.sign > 0 ? lo : -hi);
      jm.upper = static_cast<float>(jm.sign > 0 ? hi : -lo);
      model.joints.push_back(std::move(jm));
    }
    for (const morph::Geom& g : b.geoms) add_geom(li, g, bx, bz);
    for (const morph::Body& c : b.children) add_body(c, li, bx, bz, li);
  }
};

}  // namespace

Model compile(const morph::Morphology& m, const SimParams& params, std::uint64_t terrain_seed) {
  validate(params);
  Compiler c{m, params, {}, {}};
  c.model.params = params;
  c.model.ground = make_ground(params, terrain_seed);
  LinkModel root;
  root.name = m.root.name;
  root.origin = {static_cast<float>(m.root.pos.x), static_cast<float>(m.root.pos.z)};
  c.model.links.push_back(root);
  c.mass.emplace_back();
  c.add_body(m.root, 0, 0.0, 0.0, -1);

  double total = 0;
  for (const MassSum& s : c.mass) total += s.mass;
  const double scale = m.total_mass > 0 ? m.total_mass / total : 1.0;
  for (std::size_t i = 0; i < c.model.links.size(); ++i) {
    const MassSum& s = c.mass[i];
    LinkModel& link = c.model.links[i];
    if (!(s.mass > 0)) throw InputError(c.where(m.root.line) + fmt::format("link '{}' has no mass", link.name));
    link.mass = static_cast<float>(s.mass * scale);
    link.com = {static_cast<float>(s.mx / s.mass), static_cast<float>(s.my / s.mass)};
    link.inertia = static_cast<float>(s.inertia * scale);
    // Box2D aborts (a live assert) unless the inertia about the centre of mass is positive in float.
    const float central = link.inertia - link.mass * (link.com.x * link.com.x + link.com.y * link.com.y);
    if (!(central > 0.0f))
      throw InputError(c.where(m.root.line) +
                       fmt::format("link '{}': its rotational inertia about its centre of mass rounds to {} in float; "
                                   "make its geoms larger or place them nearer its body's origin",
                                   link.name, central));
  }
  c.model.total_mass = static_cast<float>(total * scale);
  c.model.stand_height = static_cast<float>(morph::standing_height(m));

  for (const morph::Motor& mo : m.motors) {
    MotorModel mm;
    mm.name = mo.name.empty() ? mo.joint : mo.name;
    mm.max_torque = static_cast<float>(mo.gear * mo.ctrl_max);
    mm.joint = -1;
    for (std::size_t j = 0; j < c.model.joints.size(); ++j)
      if (c.model.joints[j].name == mo.joint) mm.joint = static_cast<int>(j);
    if (mm.joint < 0)
      throw InputError(c.where(mo.line) + fmt::format("motor drives '{}', which is not a hinge of this body", mo.joint));
    c.model.motors.push_back(std::move(mm));
  }
  return std::move(c.model);
}

}  // namespace erl2d::sim
