#include "morph/validate.h"

#include <cmath>
#include <map>
#include <string>

#include <fmt/format.h>

#include "core/error.h"

namespace erl2d::morph {

namespace {

// Name -> line of first use; ordered so that nothing here depends on hashing.
using NameLines = std::map<std::string, int, std::less<>>;

std::string geom_label(const Geom& g, const Body& b) {
  return g.name.empty() ? fmt::format("a geom of body '{}'", b.name) : fmt::format("geom '{}'", g.name);
}

class Validator {
 public:
  Validator(const Morphology& m, const MorphLimits& limits)
      : m_(m), limits_(limits), source_(m.source.empty() ? "morphology" : m.source) {}

  void run() {
    check_top();
    // Root joints are registered first: a hinge may not reuse their names.
    const RootJoints& r = m_.root_joints;
    for (const std::string* n : {&r.slide_x, &r.slide_z, &r.hinge_y}) {
      check_name_text("root joint", *n, m_.root.line);
      unique(joints_, "joint", *n, m_.root.line);
      root_joint_names_.push_back(*n);
    }
    body(m_.root, true);
    motors();
  }

 private:
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw InputError(located(source_, line, message));
  }

  void finite(double v, int line, const std::string& what) const {
    if (!std::isfinite(v)) fail(line, fmt::format("{} is not a finite number", what));
  }

  // Names travel through XML attributes: control characters would not read back the same.
  void check_name_text(const char* kind, const std::string& name, int line) const {
    if (name.empty()) fail(line, fmt::format("a {} has no name: every {} needs a unique name", kind, kind));
    for (char c : name)
      if (static_cast<unsigned char>(c) < 0x20)
        fail(line, fmt::format("{} name '{}' contains a control character", kind, name));
  }

  void unique(NameLines& seen, const char* kind, const std::string& name, int line) const {
    const auto [it, inserted] = seen.emplace(name, line);
    if (inserted) return;
    if (it->second > 0 && line > 0)
      fail(line, fmt::format("duplicate {} name '{}' (first used at line {}): {} names must be unique",
                             kind, name, it->second, kind));
    fail(line, fmt::format("duplicate {} name '{}': {} names must be unique", kind, name, kind));
  }

  void check_top() const {
    // The writer puts it between "<!--\n" and "\n-->", so only an inner "--" breaks the XML.
    if (m_.description.find("--") != std::string::npos)
      fail(0, "the description contains '--', which an XML comment cannot hold");
    finite(m_.total_mass, 0, "settotalmass");
    if (m_.total_mass < 0) fail(0, fmt::format("settotalmass must be >= 0 (0 = masses from densities), got {}", m_.total_mass));
    for (char c : m_.model)
      if (static_cast<unsigned char>(c) < 0x20) fail(0, "the model name contains a control character");
  }

  void body(const Body& b, bool is_root) {
    check_name_text("body", b.name, b.line);
    unique(bodies_, "body", b.name, b.line);
    if (++segments_ > limits_.max_segments)
      fail(b.line, fmt::format("too many body segments: more than the limit of {}; remove bodies or "
                               "raise the limit with the config key morph.max_segments",
                               limits_.max_segments));
    finite(b.pos.x, b.line, fmt::format("body '{}' pos x", b.name));
    finite(b.pos.z, b.line, fmt::format("body '{}' pos z", b.name));
    if (is_root && b.joint)
      fail(b.joint->line ? b.joint->line : b.line,
           fmt::format("the root body '{}' cannot have a hinge: it moves freely through the root joints", b.name));
    if (b.joint) joint(*b.joint);
    if (b.geoms.empty())
      fail(b.line, fmt::format("body '{}' has no geom: add at least one <geom> (it gives the body its shape and mass)", b.name));
    for (const Geom& g : b.geoms) geom(g, b);
    for (const Body& c : b.children) body(c, false);
  }

  void joint(const Joint& j) {
    check_name_text("joint", j.name, j.line);
    unique(joints_, "joint", j.name, j.line);
    if (j.axis_sign != 1 && j.axis_sign != -1)
      fail(j.line, fmt::format("joint '{}' has axis_sign {}: it must be +1 or -1", j.name, j.axis_sign));
    finite(j.pos.x, j.line, fmt::format("joint '{}' pos x", j.name));
    finite(j.pos.z, j.line, fmt::format("joint '{}' pos z", j.name));
    finite(j.range_lo, j.line, fmt::format("joint '{}' range min", j.name));
    finite(j.range_hi, j.line, fmt::format("joint '{}' range max", j.name));
    if (j.range_lo > j.range_hi)
      fail(j.line, fmt::format("joint '{}' has range min {} > max {}: swap the two numbers", j.name,
                               j.range_lo, j.range_hi));
  }

  void geom(const Geom& g, const Body& b) {
    const std::string label = geom_label(g, b);
    if (!g.name.empty()) {
      check_name_text("geom", g.name, g.line);
      unique(geoms_, "geom", g.name, g.line);
    }
    const auto positive = [&](double v, const char* what) {
      finite(v, g.line, fmt::format("{} {}", label, what));
      if (v <= 0) fail(g.line, fmt::format("{} has {} {}: sizes must be > 0", label, what, v));
    };
    switch (g.type) {
      case GeomType::kCapsule:
        positive(g.radius, "radius");
        for (double v : {g.from.x, g.from.z, g.to.x, g.to.z}) finite(v, g.line, label + " fromto");
        if (g.from == g.to)
          fail(g.line, fmt::format("{} is a capsule of length 0 (its fromto end points coincide): sizes must be > 0", label));
        break;
      case GeomType::kSphere:
        positive(g.radius, "radius");
        finite(g.pos.x, g.line, label + " pos x");
        finite(g.pos.z, g.line, label + " pos z");
        break;
      case GeomType::kBox:
        positive(g.half_x, "half size x");
        positive(g.half_y, "half size y");
        positive(g.half_z, "half size z");
        finite(g.pos.x, g.line, label + " pos x");
        finite(g.pos.z, g.line, label + " pos z");
        finite(g.angle, g.line, label + " angle");
        break;
    }
    finite(g.density, g.line, label + " density");
    if (g.density <= 0) fail(g.line, fmt::format("{} has density {}: it must be > 0 (kg/m^3)", label, g.density));
    finite(g.friction, g.line, label + " friction");
    if (g.friction < 0) fail(g.line, fmt::format("{} has friction {}: it must be >= 0", label, g.friction));
  }

  void motors() const {
    NameLines names, driven;  // motor names; joint -> line of the motor driving it
    for (const Motor& mo : m_.motors) {
      const std::string label = mo.name.empty() ? std::string("a motor") : fmt::format("motor '{}'", mo.name);
      if (!mo.name.empty()) {
        check_name_text("motor", mo.name, mo.line);
        unique(names, "motor", mo.name, mo.line);
      }
      if (mo.joint.empty()) fail(mo.line, label + " names no joint: add joint=\"...\"");
      for (const std::string& r : root_joint_names_)
        if (mo.joint == r)
          fail(mo.line, fmt::format("{} drives the root joint '{}': root joints are passive; motors "
                                    "drive the hinges between bodies", label, mo.joint));
      if (!joints_.contains(mo.joint))
        fail(mo.line, fmt::format("{} drives joint '{}', which does not exist: name one of the "
                                  "body hinges", label, mo.joint));
      const auto [it, inserted] = driven.emplace(mo.joint, mo.line);
      if (!inserted) {
        const std::string first = it->second > 0 ? fmt::format(" (the first at line {})", it->second) : "";
        fail(mo.line, fmt::format("joint '{}' has two motors{}: a hinge takes at most one motor; remove one",
                                  mo.joint, first));
      }
      finite(mo.gear, mo.line, label + " gear");
      if (mo.gear <= 0) fail(mo.line, fmt::format("{} has gear {}: it must be > 0 (N m per unit control)", label, mo.gear));
      finite(mo.ctrl_max, mo.line, label + " ctrlrange");
      if (mo.ctrl_max <= 0)
        fail(mo.line, fmt::format("{} has ctrlrange \"-{} {}\": the bound must be > 0", label, mo.ctrl_max, mo.ctrl_max));
    }
  }

  const Morphology& m_;
  const MorphLimits& limits_;
  std::string source_;
  NameLines bodies_, joints_, geoms_;
  std::vector<std::string> root_joint_names_;
  int segments_ = 0;
};

}  // namespace

void validate(const Morphology& m, const MorphLimits& limits) { Validator(m, limits).run(); }

}  // namespace erl2d::morph
