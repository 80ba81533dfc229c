#include "morph/mjcf_writer.h"

#include <fmt/format.h>

#include "core/file_io.h"
#include "core/hash.h"
#include "core/xml_text.h"
#include "morph/trim_space.h"

namespace erl2d::morph {

namespace {

// fmt's "{}" is the shortest text that reads back to the same double.
std::string num(double v) { return fmt::format("{}", v); }

std::string point(Vec2 p) { return fmt::format("{} 0 {}", num(p.x), num(p.z)); }

std::string escape(std::string_view s) { return xml_escape(s); }

// What the text is for. kFile is the canonical file. kHash is the text morphology_hash covers:
// the file's text without the description and without the compiler's autolimits declaration.
// autolimits="true" only tells MuJoCo before 2.3 to accept a ctrlrange without ctrllimited (2.3
// made it the default); it changes nothing erl2d models, and leaving it out of the hashed text
// keeps every morphology hash recorded before the writer emitted it (the goldens' and the runs').
enum class Form { kFile, kHash };

class Writer {
 public:
  Writer(const Morphology& m, Form form) : m_(m), form_(form) {}

  std::string run() {
    // Trimmed as the reader trims it, so that writing is byte-stable for any description.
    if (const std::string_view d = trim_space(m_.description); form_ == Form::kFile && !d.empty()) {
      // "--" may not appear inside an XML comment: break every run of dashes apart.
      std::string text;
      for (const char ch : d) {
        if (ch == '-' && !text.empty() && text.back() == '-') text += ' ';
        text += ch;
      }
      out_ += fmt::format("<!--\n{}\n-->\n", text);
    }
    out_ += fmt::format("<mujoco model=\"{}\">\n", escape(m_.model));
    out_ += fmt::format("  <compiler angle=\"{}\"", m_.degrees ? "degree" : "radian");
    if (m_.total_mass > 0) out_ += fmt::format(" settotalmass=\"{}\"", num(m_.total_mass));
    // Every joint states limited= and every motor has a ctrlrange, so autolimits decides nothing
    // but whether MuJoCo 2.2 accepts the motors.
    if (form_ == Form::kFile) out_ += " autolimits=\"true\"";
    out_ += "/>\n";
    out_ += "  <worldbody>\n";
    body(m_.root, 2, true);
    out_ += "  </worldbody>\n";
    if (!m_.motors.empty()) {
      out_ += "  <actuator>\n";
      for (const Motor& mo : m_.motors) {
        out_ += "    <motor";
        if (!mo.name.empty()) out_ += fmt::format(" name=\"{}\"", escape(mo.name));
        out_ += fmt::format(" joint=\"{}\" gear=\"{}\" ctrlrange=\"{} {}\"/>\n", escape(mo.joint),
                            num(mo.gear), num(-mo.ctrl_max), num(mo.ctrl_max));
      }
      out_ += "  </actuator>\n";
    }
    out_ += "</mujoco>\n";
    return std::move(out_);
  }

 private:
  void indent(int depth) { out_.append(static_cast<std::size_t>(2 * depth), ' '); }

  void body(const Body& b, int depth, bool is_root) {
    indent(depth);
    out_ += fmt::format("<body name=\"{}\" pos=\"{}\">\n", escape(b.name), point(b.pos));
    if (is_root) {
      const RootJoints& r = m_.root_joints;
      indent(depth + 1);
      out_ += fmt::format("<joint name=\"{}\" type=\"slide\" axis=\"1 0 0\" limited=\"false\"/>\n", escape(r.slide_x));
      indent(depth + 1);
      out_ += fmt::format("<joint name=\"{}\" type=\"slide\" axis=\"0 0 1\" limited=\"false\"/>\n", escape(r.slide_z));
      indent(depth + 1);
      out_ += fmt::format("<joint name=\"{}\" type=\"hinge\" axis=\"0 1 0\" limited=\"false\"/>\n", escape(r.hinge_y));
    }
    if (b.joint) {
      const Joint& j = *b.joint;
      indent(depth + 1);
      out_ += fmt::format(
          "<joint name=\"{}\" type=\"hinge\" axis=\"0 {} 0\" pos=\"{}\" limited=\"{}\" range=\"{} {}\"/>\n",
          escape(j.name), j.axis_sign, point(j.pos), j.limited ? "true" : "false", num(j.range_lo),
          num(j.range_hi));
    }
    for (const Geom& g : b.geoms) geom(g, depth + 1);
    for (const Body& c : b.children) body(c, depth + 1, false);
    indent(depth);
    out_ += "</body>\n";
  }

  void geom(const Geom& g, int depth) {
    indent(depth);
    out_ += "<geom";
    if (!g.name.empty()) out_ += fmt::format(" name=\"{}\"", escape(g.name));
    switch (g.type) {
      case GeomType::kCapsule:
        out_ += fmt::format(" type=\"capsule\" size=\"{}\" fromto=\"{} {}\"", num(g.radius),
                            point(g.from), point(g.to));
        break;
      case GeomType::kSphere:
        out_ += fmt::format(" type=\"sphere\" size=\"{}\" pos=\"{}\"", num(g.radius), point(g.pos));
        break;
      case GeomType::kBox:
        out_ += fmt::format(" type=\"box\" size=\"{} {} {}\" pos=\"{}\" axisangle=\"0 1 0 {}\"",
                            num(g.half_x), num(g.half_y), num(g.half_z), point(g.pos), num(g.angle));
        break;
    }
    out_ += fmt::format(" density=\"{}\" friction=\"{}\"/>\n", num(g.density), num(g.friction));
  }

  const Morphology& m_;
  const Form form_;
  std::string out_;
};

}  // namespace

std::string write_morphology(const Morphology& m) { return Writer(m, Form::kFile).run(); }

void save_morphology(const Morphology& m, const std::string& path) {
  write_file_atomically(path, write_morphology(m));  // path + ".tmp", fsync, rename
}

std::uint64_t morphology_hash(const Morphology& m) {
  Hasher h;
  h.str(Writer(m, Form::kHash).run());
  return h.value();
}

}  // namespace erl2d::morph
