#include "morph/mjcf_reader.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include <fmt/format.h>
#include <pugixml.hpp>

#include "core/error.h"
#include "core/file_io.h"
#include "morph/line_index.h"
#include "morph/mjcf_schema.h"
#include "morph/number_list.h"
#include "morph/planar_rotation.h"
#include "morph/trim_space.h"
#include "morph/validate.h"

namespace erl2d::morph {

namespace {

constexpr const char* kRootJointsHint =
    "the root body needs the three planar root joints of Gymnasium's Hopper: "
    "<joint name=\"rootx\" type=\"slide\" axis=\"1 0 0\" limited=\"false\"/>, "
    "<joint name=\"rootz\" type=\"slide\" axis=\"0 0 1\" limited=\"false\"/> and "
    "<joint name=\"rooty\" type=\"hinge\" axis=\"0 1 0\" limited=\"false\"/>";

constexpr const char* kRotationAttributes[] = {"quat", "axisangle", "euler", "xyaxes", "zaxis"};

bool is(pugi::xml_node n, std::string_view name) { return std::string_view(n.name()) == name; }

// An attribute as the element states it, else as the top-level <default> states it.
struct Attr {
  pugi::xml_attribute attr;
  pugi::xml_node holder;  // the element, or the <default> child that gave the value
  explicit operator bool() const { return static_cast<bool>(attr); }
  std::string_view value() const { return attr.value(); }
  std::string_view name() const { return attr.name(); }
};

class Reader {
 public:
  Reader(std::string_view xml, const std::string& source, const MorphLimits& limits,
         std::vector<std::string>* warnings)
      : xml_(xml), source_(source), limits_(limits), warnings_(warnings), lines_(xml) {}

  Morphology run() {
    const pugi::xml_parse_result parsed =
        doc_.load_buffer(xml_.data(), xml_.size(), pugi::parse_default | pugi::parse_comments);
    if (!parsed)
      fail_at(lines_.line_of(parsed.offset),
              fmt::format("malformed XML: {}; fix the XML syntax", parsed.description()));
    pugi::xml_node root;
    bool have_description = false;
    for (pugi::xml_node n : doc_.children()) {
      if (n.type() == pugi::node_comment && !root && !have_description) {
        m_.description = std::string(trim_space(n.value()));  // trimmed, so that writing and reading it is stable
        have_description = true;
      } else if (n.type() == pugi::node_element) {
        if (root)
          fail(n, fmt::format("a second top-level element <{}>: an MJCF file has exactly one "
                              "<mujoco> element", n.name()));
        root = n;
      }
    }
    if (!root) fail_at(0, "no <mujoco> element: this is not an MJCF model");
    if (!is(root, "mujoco"))
      fail(root, fmt::format("the top-level element is <{}>: an MJCF model starts with <mujoco>",
                             root.name()));
    check_attributes(root, "mujoco");
    if (auto a = root.attribute("model")) m_.model = a.value();

    // Compiler settings and defaults apply wherever they stand, so they are read first.
    pugi::xml_node worldbody;
    for (pugi::xml_node c : root.children()) {
      if (is(c, "compiler")) {
        read_compiler(c);
      } else if (is(c, "option")) {
        read_option(c);
      } else if (is(c, "default")) {
        read_default(c);
      } else if (is(c, "worldbody")) {
        if (worldbody)
          fail(c, fmt::format("a second <worldbody> (the first is at line {}): put everything in one",
                              line(worldbody)));
        worldbody = c;
      } else if (is(c, "contact")) {
        check_attributes(c, "contact");
        for (pugi::xml_node e : c.children()) skip_or_fail(e, c);
      } else if (!is(c, "actuator")) {
        skip_or_fail(c, root);
      }
    }
    if (!worldbody) fail(root, "no <worldbody>: add one holding the robot's root <body>");
    read_worldbody(worldbody);
    for (pugi::xml_node c : root.children())
      if (is(c, "actuator")) read_actuator(c);

    m_.source = source_;
    validate(m_, limits_);
    return std::move(m_);
  }

 private:
  // ---- messages ----------------------------------------------------------------------------

  int line(pugi::xml_node n) const { return lines_.line_of(n.offset_debug()); }

  [[noreturn]] void fail_at(int line, const std::string& message) const {
    throw InputError(located(source_, line, message));
  }
  [[noreturn]] void fail(pugi::xml_node n, const std::string& message) const {
    fail_at(line(n), message);
  }

  void warn(pugi::xml_node n, const std::string& message) {
    if (warnings_) warnings_->push_back(located(source_, line(n), message));
  }

  // "<geom 'foot'>", "<geom>" or "<geom> in <default>", for messages.
  static std::string label(pugi::xml_node n) {
    std::string s = fmt::format("<{}", n.name());
    if (const char* name = n.attribute("name").value(); *name) s += fmt::format(" '{}'", name);
    s += ">";
    if (is(n.parent(), "default")) s += " in <default>";
    return s;
  }

  // An element this reader does not interpret here: cosmetic ones are skipped, others refused.
  void skip_or_fail(pugi::xml_node n, pugi::xml_node parent) const {
    if (n.type() != pugi::node_element) return;
    if (const ElemRule* rule = find_element_rule(n.name())) {
      if (rule->kind == ElemKind::kCosmetic) return;
      fail(n, fmt::format("<{}> is not supported: {}", n.name(), rule->why));
    }
    fail(n, fmt::format("unknown element <{}> in <{}>: erl2d reads a planar subset of MJCF "
                        "(docs/morphology-format.md lists it); remove the element",
                        n.name(), parent.name()));
  }

  // ---- attributes --------------------------------------------------------------------------

  // Refuses unknown and physics-changing attributes; warns once per ignored attribute name.
  void check_attributes(pugi::xml_node n, std::string_view schema) {
    for (pugi::xml_attribute a : n.attributes()) {
      const AttrRule* rule = find_attribute_rule(schema, a.name());
      if (!rule)
        fail(n, fmt::format("unknown attribute '{}' on <{}>: erl2d's planar MJCF subset does not "
                            "read it (docs/morphology-format.md lists what it reads); remove it",
                            a.name(), n.name()));
      if (rule->kind == AttrKind::kRefused)
        fail(n, fmt::format("attribute '{}' on <{}> is not supported: {}", a.name(), n.name(), rule->why));
      if (rule->kind == AttrKind::kIgnored && warned_.insert(a.name()).second)
        warn(n, fmt::format("attribute '{}' (on <{}>) is accepted but ignored: {}", a.name(),
                            n.name(), rule->why));
    }
  }

  pugi::xml_node default_for(pugi::xml_node n) const {
    if (is(n, "geom")) return def_geom_;
    if (is(n, "joint")) return def_joint_;
    if (is(n, "motor")) return def_motor_;
    return {};
  }

  Attr get(pugi::xml_node n, const char* name) const {
    if (pugi::xml_attribute a = n.attribute(name)) return {a, n};
    if (pugi::xml_node d = default_for(n))
      if (pugi::xml_attribute a = d.attribute(name)) return {a, d};
    return {};
  }

  std::vector<double> numbers(const Attr& a, std::size_t min_count, std::size_t max_count) const {
    const auto v = parse_number_list(a.value());
    const std::string expected =
        min_count == max_count ? fmt::format("{} number{}", min_count, min_count == 1 ? "" : "s")
                               : fmt::format("{} to {} numbers", min_count, max_count);
    if (!v)
      fail(a.holder, fmt::format("bad number in attribute '{}' of {}: \"{}\" is not a list of {} "
                                 "(decimal numbers separated by spaces)",
                                 a.name(), label(a.holder), a.value(), expected));
    if (v->size() < min_count || v->size() > max_count)
      fail(a.holder, fmt::format("attribute '{}' of {} needs {}, got {} (\"{}\")", a.name(),
                                 label(a.holder), expected, v->size(), a.value()));
    return *v;
  }

  double number(const Attr& a) const { return numbers(a, 1, 1)[0]; }

  // An "x y z" position whose y must be 0; absent = the origin.
  Vec2 planar_point(const Attr& a) const {
    if (!a) return {};
    const std::vector<double> v = numbers(a, 3, 3);
    if (v[1] != 0)
      fail(a.holder, fmt::format("non-planar coordinate: {} of {} has y = {}; erl2d's robots lie in "
                                 "the x-z plane, so y must be 0", a.name(), label(a.holder), v[1]));
    return {v[0], v[2]};
  }

  bool boolean(const Attr& a) const {
    if (a.value() == "true") return true;
    if (a.value() == "false") return false;
    fail(a.holder, fmt::format("attribute '{}' of {} must be \"true\" or \"false\", got \"{}\"",
                               a.name(), label(a.holder), a.value()));
  }

  // MuJoCo's limited="auto" (the default, with compiler autolimits): limited iff a range is given.
  bool effective_limited(pugi::xml_node n) const {
    const Attr limited = get(n, "limited");
    if (!limited || limited.value() == "auto") return static_cast<bool>(get(n, "range"));
    if (limited.value() == "true") return true;
    if (limited.value() == "false") return false;
    fail(limited.holder, fmt::format("attribute 'limited' of {} must be \"true\", \"false\" or "
                                     "\"auto\", got \"{}\"", label(limited.holder), limited.value()));
  }

  // The orientation of a body or geom: the element's own attribute, else its default's.
  PlanarRotation rotation(pugi::xml_node n, Attr* found) const {
    for (pugi::xml_node holder : {n, default_for(n)}) {
      if (!holder) continue;
      Attr attr;
      for (const char* name : kRotationAttributes) {
        if (pugi::xml_attribute a = holder.attribute(name)) {
          if (attr)
            fail(holder, fmt::format("{} has both '{}' and '{}': give one orientation",
                                     label(holder), attr.name(), name));
          attr = {a, holder};
        }
      }
      if (!attr) continue;
      const std::size_t count = attr.name() == "euler" || attr.name() == "zaxis" ? 3
                                : attr.name() == "xyaxes"                      ? 6
                                                                               : 4;
      PlanarRotation r = planar_rotation(attr.name(), numbers(attr, count, count), m_.degrees);
      if (!r.error.empty()) fail(holder, fmt::format("{}: {}", label(holder), r.error));
      if (found) *found = attr;
      return r;
    }
    return {};
  }

  // ---- top-level elements ------------------------------------------------------------------

  void read_compiler(pugi::xml_node n) {
    check_attributes(n, "compiler");
    for (pugi::xml_node c : n.children()) skip_or_fail(c, n);
    if (const Attr a = get(n, "angle")) {
      if (a.value() == "degree") m_.degrees = true;
      else if (a.value() == "radian") m_.degrees = false;
      else fail(n, fmt::format("compiler angle must be \"degree\" or \"radian\", got \"{}\"", a.value()));
    }
    if (const Attr a = get(n, "coordinate"); a && a.value() != "local") {
      if (a.value() == "global")
        fail(n, "coordinate=\"global\" is not supported (MuJoCo itself dropped it): convert the "
                "model to local coordinates, as Gymnasium's v5 models are");
      fail(n, fmt::format("compiler coordinate must be \"local\", got \"{}\"", a.value()));
    }
    if (const Attr a = get(n, "autolimits")) boolean(a);
    // MuJoCo rescales masses only for a positive settotalmass (its default is -1).
    if (const Attr a = get(n, "settotalmass")) m_.total_mass = std::max(0.0, number(a));
  }

  void read_option(pugi::xml_node n) {
    check_attributes(n, "option");
    for (pugi::xml_node c : n.children()) {
      if (c.type() != pugi::node_element) continue;
      if (!is(c, "flag")) {
        skip_or_fail(c, n);
        continue;
      }
      if (warned_.insert("option/flag").second)
        warn(c, "<flag> in <option> is accepted but ignored: erl2d's [sim] config governs the "
                "simulation step and world");
    }
  }

  void read_default(pugi::xml_node n) {
    if (have_default_) fail(n, "a second top-level <default>: merge it into the first");
    have_default_ = true;
    check_attributes(n, "default");
    if (const Attr a = get(n, "class"); a && a.value() != "main")
      fail(n, fmt::format("<default class=\"{}\"> at the top level: default classes are not "
                          "supported; use one top-level <default> without a class", a.value()));
    for (pugi::xml_node c : n.children()) {
      if (c.type() != pugi::node_element) continue;
      pugi::xml_node* slot = is(c, "geom") ? &def_geom_ : is(c, "joint") ? &def_joint_
                             : is(c, "motor") ? &def_motor_ : nullptr;
      if (is(c, "default"))
        fail(c, "nested <default class=...> is not supported: put the attribute values in the "
                "top-level <default> or on the elements themselves");
      if (!slot) {
        skip_or_fail(c, n);
        continue;
      }
      if (*slot) fail(c, fmt::format("a second <{}> in <default>: merge it into the first", c.name()));
      check_attributes(c, c.name());
      *slot = c;
    }
  }

  void read_worldbody(pugi::xml_node n) {
    check_attributes(n, "worldbody");
    pugi::xml_node root_body;
    for (pugi::xml_node c : n.children()) {
      if (c.type() != pugi::node_element) continue;
      if (is(c, "body")) {
        if (root_body)
          fail(c, fmt::format("a second top-level body {} (the first, {}, is at line {}): an erl2d "
                              "robot has one root body; make this one a child of it",
                              label(c), label(root_body), line(root_body)));
        root_body = c;
        m_.root = read_body(c, true);
      } else if (is(c, "geom")) {
        const Attr type = get(c, "type");
        if (!type || type.value() != "plane")
          fail(c, fmt::format("{} stands in <worldbody> outside any body: erl2d reads only the "
                              "robot (one root <body>) and supplies its own ground; only a "
                              "type=\"plane\" floor may stand there, and it is ignored", label(c)));
        warn(c, fmt::format("the plane {} in <worldbody> is ignored: erl2d supplies its own ground",
                            label(c)));
      } else if (is(c, "joint") || is(c, "freejoint")) {
        fail(c, fmt::format("{} stands in <worldbody> outside any body: joints belong in bodies",
                            label(c)));
      } else {
        skip_or_fail(c, n);
      }
    }
    if (!root_body) fail(n, "<worldbody> has no <body>: add the robot's root body");
  }

  // ---- bodies ------------------------------------------------------------------------------

  Body read_body(pugi::xml_node n, bool is_root) {
    // Counted on the way down, so that a deep file stops before the recursion gets deep.
    if (++segments_ > limits_.max_segments)
      fail(n, fmt::format("too many body segments: more than the limit of {}; remove bodies or "
                          "raise the limit with the config key morph.max_segments",
                          limits_.max_segments));
    check_attributes(n, "body");
    Body b;
    b.line = line(n);
    b.name = n.attribute("name").value();
    if (b.name.empty())
      fail(n, "<body> has no name: erl2d needs a unique name=\"...\" on every body");
    b.pos = planar_point(get(n, "pos"));
    if (!rotation(n, nullptr).identity)
      fail(n, fmt::format("{} is rotated: erl2d does not support rotated body frames; give the "
                          "body the identity orientation and rotate its geoms instead", label(n)));

    RootJoints root_joints;
    bool found[3] = {false, false, false};  // slide x, slide z, hinge y
    pugi::xml_node hinge;
    for (pugi::xml_node c : n.children()) {
      if (c.type() != pugi::node_element) continue;
      if (is(c, "joint")) {
        if (is_root) {
          read_root_joint(c, root_joints, found);
        } else {
          if (hinge)
            fail(c, fmt::format("body '{}' has a second joint {} (the first is at line {}): an "
                                "erl2d body has at most one hinge to its parent",
                                b.name, label(c), line(hinge)));
          hinge = c;
          b.joint = read_hinge(c);
        }
      } else if (is(c, "freejoint")) {
        fail(c, fmt::format("{} is a free joint, which is not planar: {}", label(c), kRootJointsHint));
      } else if (is(c, "geom")) {
        b.geoms.push_back(read_geom(c));
      } else if (is(c, "body")) {
        b.children.push_back(read_body(c, false));
      } else {
        skip_or_fail(c, n);
      }
    }
    if (is_root) {
      if (!found[0] || !found[1] || !found[2]) {
        std::string missing;
        const char* what[3] = {"a slide along x (axis 1 0 0)", "a slide along z (axis 0 0 1)",
                               "a hinge about y (axis 0 1 0)"};
        for (int i = 0; i < 3; ++i)
          if (!found[i]) missing += (missing.empty() ? "" : ", ") + std::string(what[i]);
        fail(n, fmt::format("the root body '{}' lacks its planar root joints ({}): {}", b.name,
                            missing, kRootJointsHint));
      }
      m_.root_joints = root_joints;
    }
    return b;
  }

  std::string joint_type(pugi::xml_node n) const {
    const Attr type = get(n, "type");
    const std::string t = type ? std::string(type.value()) : "hinge";  // MuJoCo's default
    if (t != "hinge" && t != "slide" && t != "ball" && t != "free")
      fail(type.holder, fmt::format("{} has type \"{}\": MJCF joint types are hinge, slide, ball "
                                    "and free", label(type.holder), t));
    return t;
  }

  void read_root_joint(pugi::xml_node n, RootJoints& out, bool found[3]) {
    check_attributes(n, "joint");
    const std::string name = n.attribute("name").value();
    const std::string type = joint_type(n);
    if (type == "ball" || type == "free")
      fail(n, fmt::format("{} is a {} joint, which is not planar: {}", label(n), type,
                          kRootJointsHint));
    if (name.empty()) fail(n, "a root joint has no name: give it name=\"...\"");
    const Attr axis_attr = get(n, "axis");
    const std::vector<double> axis = axis_attr ? numbers(axis_attr, 3, 3) : std::vector<double>{0, 0, 1};
    const double ax = axis[0], ay = axis[1], az = axis[2];
    int slot = -1;
    if (type == "slide" && ax > 0 && ay == 0 && az == 0) slot = 0;
    if (type == "slide" && ax == 0 && ay == 0 && az > 0) slot = 1;
    if (type == "hinge" && ax == 0 && ay > 0 && az == 0) slot = 2;
    if (slot < 0) {
      const std::string kind = type == "hinge" && (ax != 0 || az != 0) ? "non-planar axis" : "axis";
      fail(n, fmt::format("root joint '{}' ({}, {} \"{} {} {}\") is not one of the three planar "
                          "root joints: {}", name, type, kind, ax, ay, az, kRootJointsHint));
    }
    std::string* names[3] = {&out.slide_x, &out.slide_z, &out.hinge_y};
    if (found[slot])
      fail(n, fmt::format("root joint '{}' repeats the root joint '{}' (same type and axis)", name,
                          *names[slot]));
    found[slot] = true;
    *names[slot] = name;
    // Where a root joint sits and its reference only shift the reported coordinates of a body
    // that moves freely in the plane; they are checked but not kept.
    planar_point(get(n, "pos"));
    if (const Attr ref = get(n, "ref")) number(ref);
    if (const Attr range = get(n, "range")) numbers(range, 2, 2);
    if (effective_limited(n))
      fail(n, fmt::format("root joint '{}' is limited: the root moves freely in the plane; set "
                          "limited=\"false\"", name));
  }

  Joint read_hinge(pugi::xml_node n) {
    check_attributes(n, "joint");
    Joint j;
    j.line = line(n);
    j.name = n.attribute("name").value();
    const std::string type = joint_type(n);
    if (type == "ball" || type == "free")
      fail(n, fmt::format("{} is a {} joint, which is not planar: erl2d's bodies turn about "
                          "y through one hinge with axis=\"0 1 0\" or \"0 -1 0\"", label(n), type));
    if (type == "slide")
      fail(n, fmt::format("{} is a slide joint: only the root body may slide; bodies are "
                          "connected by hinges", label(n)));
    if (j.name.empty()) fail(n, "<joint> has no name: erl2d needs a unique name=\"...\" on every joint");
    const Attr axis_attr = get(n, "axis");
    if (!axis_attr)
      fail(n, fmt::format("non-planar axis on {}: it has no axis, and MuJoCo's default axis "
                          "is \"0 0 1\"; add axis=\"0 1 0\" or axis=\"0 -1 0\"", label(n)));
    const std::vector<double> axis = numbers(axis_attr, 3, 3);
    if (axis[0] != 0 || axis[2] != 0)
      fail(axis_attr.holder,
           fmt::format("non-planar axis \"{} {} {}\" on {}: erl2d's hinges turn about y; use "
                       "axis=\"0 1 0\" or axis=\"0 -1 0\"", axis[0], axis[1], axis[2], label(n)));
    if (axis[1] == 0)
      fail(axis_attr.holder, fmt::format("{} has a zero axis: use axis=\"0 1 0\" or "
                                         "axis=\"0 -1 0\"", label(n)));
    j.axis_sign = axis[1] > 0 ? 1 : -1;
    j.pos = planar_point(get(n, "pos"));
    const Attr range = get(n, "range");
    if (range) {
      const std::vector<double> r = numbers(range, 2, 2);
      j.range_lo = r[0];
      j.range_hi = r[1];
    }
    j.limited = effective_limited(n);
    if (j.limited && !range)
      fail(n, fmt::format("{} is limited but has no range: add range=\"min max\" (in {})",
                          label(n), m_.degrees ? "degrees" : "radians"));
    if (const Attr ref = get(n, "ref"); ref && number(ref) != 0)
      fail(ref.holder, fmt::format("{} has ref=\"{}\": a nonzero reference angle is not "
                                   "supported off the root; remove it", label(n), ref.value()));
    return j;
  }

  // ---- geoms -------------------------------------------------------------------------------

  Geom read_geom(pugi::xml_node n) {
    check_attributes(n, "geom");
    Geom g;
    g.line = line(n);
    g.name = n.attribute("name").value();
    const Attr type_attr = get(n, "type");
    const std::string type = type_attr ? std::string(type_attr.value()) : "sphere";  // MuJoCo's default
    if (type == "capsule") g.type = GeomType::kCapsule;
    else if (type == "sphere") g.type = GeomType::kSphere;
    else if (type == "box") g.type = GeomType::kBox;
    else if (type == "plane")
      fail(n, fmt::format("{} is a plane inside a body: only a floor in <worldbody> may be a plane "
                          "(and erl2d ignores it)", label(n)));
    else if (type == "cylinder" || type == "ellipsoid" || type == "mesh" || type == "hfield" || type == "sdf")
      fail(type_attr.holder, fmt::format("{} has type \"{}\", which erl2d does not support: use "
                                         "capsule, sphere or box", label(n), type));
    else
      fail(type_attr.holder, fmt::format("{} has unknown type \"{}\": use capsule, sphere or box",
                                         label(n), type));

    const Attr size = get(n, "size");
    const Attr fromto = get(n, "fromto");
    if (!size) fail(n, fmt::format("{} has no size", label(n)));
    if (fromto && g.type != GeomType::kCapsule)
      fail(fromto.holder, fmt::format("{} has fromto, which erl2d reads on capsules only; give "
                                      "pos and size instead", label(n)));
    Attr rotation_attr;
    const PlanarRotation rot = rotation(n, &rotation_attr);
    const Attr pos_attr = get(n, "pos");

    if (g.type == GeomType::kCapsule && fromto) {
      const std::vector<double> v = numbers(fromto, 6, 6);
      if (v[1] != 0 || v[4] != 0)
        fail(fromto.holder, fmt::format("non-planar coordinate: fromto of {} has y = {} and {}; "
                                        "erl2d's robots lie in the x-z plane, so y must be 0",
                                        label(n), v[1], v[4]));
      g.from = {v[0], v[2]};
      g.to = {v[3], v[5]};
      g.radius = numbers(size, 1, 3)[0];
      // MuJoCo ignores the frame attributes of a geom given by fromto; say so rather than guess.
      if (pos_attr || rotation_attr)
        warn(n, fmt::format("{} has fromto, so its {} is ignored (as MuJoCo does)", label(n),
                            pos_attr ? "pos" : rotation_attr.name()));
    } else if (g.type == GeomType::kCapsule) {
      const std::vector<double> s = numbers(size, 1, 3);
      if (s.size() < 2)
        fail(size.holder, fmt::format("capsule {} needs size=\"radius half-length\" (or "
                                      "fromto=\"x1 0 z1 x2 0 z2\" with size=\"radius\")", label(n)));
      g.radius = s[0];
      const double half = s[1];
      if (half <= 0)
        fail(size.holder, fmt::format("{} has half-length {}: sizes must be > 0", label(n), half));
      const Vec2 c = planar_point(pos_attr);
      // Local +z is the capsule's axis; rot.z_axis is where the rotation takes it.
      g.from = {c.x - half * rot.z_axis.x, c.z - half * rot.z_axis.z};
      g.to = {c.x + half * rot.z_axis.x, c.z + half * rot.z_axis.z};
    } else if (g.type == GeomType::kSphere) {
      g.radius = numbers(size, 1, 3)[0];
      g.pos = planar_point(pos_attr);  // a sphere's rotation changes nothing
    } else {
      const std::vector<double> s = numbers(size, 3, 3);
      g.half_x = s[0];
      g.half_y = s[1];
      g.half_z = s[2];
      g.pos = planar_point(pos_attr);
      g.angle = rot.angle;
    }
    if (const Attr a = get(n, "density")) g.density = number(a);
    if (const Attr a = get(n, "friction")) g.friction = numbers(a, 1, 3)[0];  // sliding friction
    return g;
  }

  // ---- actuators ---------------------------------------------------------------------------

  void read_actuator(pugi::xml_node n) {
    check_attributes(n, "actuator");
    for (pugi::xml_node c : n.children()) {
      if (c.type() != pugi::node_element) continue;
      if (is(c, "motor")) m_.motors.push_back(read_motor(c));
      else skip_or_fail(c, n);
    }
  }

  Motor read_motor(pugi::xml_node n) {
    check_attributes(n, "motor");
    Motor mo;
    mo.line = line(n);
    mo.name = n.attribute("name").value();
    const Attr joint = get(n, "joint");
    if (!joint || joint.value().empty())
      fail(n, fmt::format("{} names no joint: add joint=\"...\" naming the hinge it drives", label(n)));
    mo.joint = std::string(joint.value());
    mo.gear = get(n, "gear") ? numbers(get(n, "gear"), 1, 6)[0] : 1.0;  // MuJoCo's default gear
    if (const Attr range = get(n, "ctrlrange")) {
      const std::vector<double> r = numbers(range, 2, 2);
      if (r[0] > r[1])
        fail(range.holder, fmt::format("{} has ctrlrange min {} > max {}: swap the two numbers",
                                       label(n), r[0], r[1]));
      if (r[0] != -r[1])
        fail(range.holder, fmt::format("{} has the asymmetric ctrlrange \"{}\": erl2d's motors are "
                                       "symmetric; use ctrlrange=\"-c c\"", label(n), range.value()));
      mo.ctrl_max = r[1];
    }
    return mo;
  }

  std::string_view xml_;
  std::string source_;
  MorphLimits limits_;
  std::vector<std::string>* warnings_;
  LineIndex lines_;
  pugi::xml_document doc_;
  Morphology m_;
  bool have_default_ = false;
  pugi::xml_node def_geom_, def_joint_, def_motor_;  // children of the top-level <default>
  std::set<std::string, std::less<>> warned_;        // attribute names already warned about
  int segments_ = 0;
};

}  // namespace

Morphology parse_morphology(std::string_view xml, const std::string& source,
                            const MorphLimits& limits, std::vector<std::string>* warnings) {
  return Reader(xml, source, limits, warnings).run();
}

Morphology read_morphology(const std::string& path, const MorphLimits& limits,
                           std::vector<std::string>* warnings) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st))
    throw InputError(located(path, 0, "no such morphology file"));
  if (!std::filesystem::is_regular_file(st))
    throw InputError(located(path, 0, "not a regular file: give the path of an MJCF (.xml) file"));
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(located(path, 0, "cannot read the morphology file: " + ec.message()));
  if (bytes > limits.max_file_bytes)
    throw InputError(located(path, 0, fmt::format("the file is {} bytes, more than the limit of {} "
                                                  "bytes; raise it with the config key "
                                                  "morph.max_file_bytes", bytes,
                                                  limits.max_file_bytes)));
  // The checks above give the specific messages; read_file still caps what it reads.
  return parse_morphology(read_file(path, limits.max_file_bytes, "morphology file",
                                    "raise the limit with the config key morph.max_file_bytes"), path, limits, warnings);
}

}  // namespace erl2d::morph
