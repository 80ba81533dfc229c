#include "viz/body_svg.h"

#include "viz/link_frame.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace erl2d::viz {

std::string render_pose_svg(const sim::Model& model, std::span<const sim::LinkState> pose,
                            const SvgOptions& options) {
  // Bounds of everything drawn, in metres, to size the picture.
  float x0 = 1e30f, x1 = -1e30f, y0 = 0, y1 = -1e30f;
  auto grow = [&](Pt p, float r) {
    x0 = std::min(x0, p.x - r);
    x1 = std::max(x1, p.x + r);
    y0 = std::min(y0, p.y - r);
    y1 = std::max(y1, p.y + r);
  };
  for (std::size_t l = 0; l < model.links.size(); ++l)
    for (const sim::ShapeModel& s : model.links[l].shapes)
      grow(to_world(pose[l], s.center.x, s.center.y), s.kind == sim::ShapeKind::kCircle ? s.radius : std::hypot(s.half_w, s.half_h));
  const float margin = 0.35f, k = options.pixels_per_metre;
  x0 -= margin;
  x1 += margin;
  y0 -= 0.15f;
  y1 += margin;
  const float w = std::max((x1 - x0) * k, 480.0f), h = (y1 - y0) * k + 40;
  const float legend_h = options.labels ? 16.0f * static_cast<float>(model.joints.size()) + 8 : 0.0f;
  auto X = [&](float x) { return (x - x0) * k; };
  auto Y = [&](float y) { return (y1 - y) * k; };

  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.1f} {:.1f}\" "
      "font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n",
      w, h + legend_h, w, h + legend_h);
  out += fmt::format("<line x1=\"0\" y1=\"{0:.1f}\" x2=\"{1:.1f}\" y2=\"{0:.1f}\" stroke=\"#555\" stroke-width=\"3\"/>\n", Y(0), w);
  for (float gx = std::ceil(x0); gx <= x1; gx += 1.0f)
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"12\" fill=\"#555\">x={:.0f} m</text>\n", X(gx),
                       Y(0) + 16, gx + 0.0f);  // + 0.0f turns -0 into 0

  for (std::size_t l = 0; l < model.links.size(); ++l) {
    const char* colour = kLinkColours[l % std::size(kLinkColours)];
    out += fmt::format("<g fill=\"{}\" fill-opacity=\"0.85\"><title>link {}</title>\n",
                       colour, model.links[l].name);
    for (const sim::ShapeModel& s : model.links[l].shapes) {
      if (s.kind == sim::ShapeKind::kCircle) {
        const Pt c = to_world(pose[l], s.center.x, s.center.y);
        out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\"/>\n", X(c.x), Y(c.y), s.radius * k);
      } else {
        const float c = std::cos(s.angle), sn = std::sin(s.angle);
        std::string pts;
        for (auto [u, v] : {std::pair{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}}) {
          const float lx = s.center.x + c * u * s.half_w - sn * v * s.half_h;
          const float ly = s.center.y + sn * u * s.half_w + c * v * s.half_h;
          const Pt p = to_world(pose[l], lx, ly);
          pts += fmt::format("{:.1f},{:.1f} ", X(p.x), Y(p.y));
        }
        out += fmt::format("<polygon points=\"{}\" stroke=\"none\"/>\n", pts);
      }
    }
    out += "</g>\n";
  }
  // Hinges: white dots, motorized ones ringed in black, numbered; the legend names them.
  std::string legend;
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const sim::JointModel& jm = model.joints[j];
    const sim::LinkModel& child = model.links[jm.child_link];
    const Pt p = to_world(pose[jm.child_link], jm.anchor.x - child.origin.x, jm.anchor.y - child.origin.y);
    const sim::MotorModel* motor = nullptr;
    for (const sim::MotorModel& m : model.motors)
      if (m.joint == static_cast<int>(j)) motor = &m;
    out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"6\" fill=\"#fff\" stroke=\"#000\" stroke-width=\"{}\"/>\n",
                       X(p.x), Y(p.y), motor ? 3 : 1);
    if (options.labels) {
      out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"12\" font-weight=\"bold\" fill=\"#000\">{}</text>\n",
                         X(p.x) + 7, Y(p.y) - 7, j + 1);
      const std::string what = motor ? fmt::format("motor {}, max {:.0f} N m", motor->name, motor->max_torque)
                                     : std::string("passive");
      legend += fmt::format("<text x=\"10\" y=\"{:.1f}\" font-size=\"12\" fill=\"#000\">{}  {}  ({})</text>\n",
                            h + 16.0f * static_cast<float>(j), j + 1, jm.name, what);
    }
  }
  const std::string caption =
      fmt::format("{}{}{} links, {} hinges, {} motors, {:.2f} kg", options.title, options.title.empty() ? "" : " — ",
                  model.links.size(), model.joints.size(), model.motors.size(), model.total_mass);
  out += fmt::format("<text x=\"10\" y=\"{:.1f}\" font-size=\"14\" fill=\"#000\">{}</text>\n", h - 12, caption);
  out += legend;
  out += "</svg>\n";
  return out;
}

std::string render_rest_svg(const sim::Model& model, const SvgOptions& options) {
  std::vector<sim::LinkState> pose(model.links.size());
  for (std::size_t l = 0; l < model.links.size(); ++l) pose[l] = {model.links[l].origin.x, model.links[l].origin.y, 0, 0, 0, 0};
  return render_pose_svg(model, pose, options);
}

}  // namespace erl2d::viz
