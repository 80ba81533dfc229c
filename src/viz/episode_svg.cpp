#include "viz/episode_svg.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/xml_text.h"
#include "viz/ground.h"
#include "viz/link_shapes.h"

namespace erl2d::viz {
namespace {

constexpr float kResetLabelHalfWidth = 16;  // px: half the width of a "reset" label at font size 11
constexpr float kPi = 3.14159265358979f;

}  // namespace

int episode_of_frame(std::span<const std::size_t> resets, std::size_t i) {
  int e = 0;
  for (const std::size_t r : resets) e += r <= i ? 1 : 0;
  return e;
}

std::string render_episode_svg(const sim::Model& model, std::span<const std::vector<sim::LinkState>> frames,
                               std::span<const int> steps, const EpisodeSvgOptions& o) {
  const float k = o.pixels_per_metre, w = o.width;
  Bounds all;  // everything any frame draws
  for (const auto& f : frames) all.grow(body_bounds(model, f));
  const float top_m = std::max(all.y1, 0.5f) + 0.25f;  // world y at the top of the scene
  const float gx0 = std::floor(all.x0) - 4, gx1 = std::ceil(all.x1) + 4;  // the ground drawn, m
  const sim::Ground& ground = model.ground;
  const bool flat = ground.terrain == sim::Terrain::kFlat;
  const float low = ground_low(ground, gx0, gx1);      // 0 on flat ground
  const float scene_h = (top_m - low + 0.3f) * k;      // down to 0.3 m below the lowest ground
  const float caption_h = kCaptionLineH * static_cast<float>(o.caption.size()) + 14;
  const float h = caption_h + scene_h + kBarH;
  const float seconds = std::max(1e-3f, static_cast<float>(steps.back()) * o.seconds_per_step);
  const std::string dur = fmt::format("{:.3f}s", seconds);
  PixelMap m{0, top_m, k};  // scene coordinates; the camera group shifts x
  // Frames are evenly spaced in time unless the rollout was reset: then each reset adds a frame
  // off the `every` grid (the terminal pose and the restart share a step), and keyTimes put every
  // frame at its own step, the restart jumping there. Without resets: no keyTimes, as before.
  std::string key_times;
  if (!o.resets.empty()) {
    const double last = std::max(1, steps.back());
    key_times = " keyTimes=\"";
    for (std::size_t f = 0; f < steps.size(); ++f)
      key_times += fmt::format("{}{:.5f}", f ? ";" : "", f + 1 == steps.size() ? 1.0 : steps[f] / last);
    key_times += "\"";
  }

  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n",
      w, h);
  for (std::size_t t = 0; t < o.caption.size(); ++t)
    out += fmt::format("<text x=\"12\" y=\"{:.1f}\" font-size=\"{}\" fill=\"#000\"{}>{}</text>\n",
                       22 + kCaptionLineH * static_cast<float>(t), t == 0 ? 16 : 14,
                       t == 0 ? " font-weight=\"bold\"" : "", xml_escape(o.caption[t]));
  out += fmt::format("<svg x=\"0\" y=\"{:.1f}\" width=\"{:.0f}\" height=\"{:.1f}\" overflow=\"hidden\">\n", caption_h, w,
                     scene_h);
  out += fmt::format("<rect width=\"100%\" height=\"100%\" fill=\"#eef4fb\"/>\n");

  // The camera keeps the torso at the middle of the picture.
  std::string camera;
  for (const auto& f : frames) camera += fmt::format("{:.1f},0;", w / 2 - m.X(f[0].x));
  camera.pop_back();
  out += fmt::format("<g transform=\"translate({:.1f},0)\">\n", w / 2 - m.X(frames[0][0].x));
  out += fmt::format("<animateTransform attributeName=\"transform\" type=\"translate\" dur=\"{}\" "
                     "repeatCount=\"indefinite\" values=\"{}\"{}/>\n", dur, camera, key_times);

  // Ground with a tick every 0.5 m and a label every metre, past both ends of the walk.
  if (flat) {
    out += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#d9ccb3\"/>\n", m.X(gx0),
                       m.Y(0), (gx1 - gx0) * k, 0.3f * k);
    out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{2:.1f}\" x2=\"{1:.1f}\" y2=\"{2:.1f}\" stroke=\"#555\" stroke-width=\"2\"/>\n",
                       m.X(gx0), m.X(gx1), m.Y(0));
    for (float gx = gx0; gx <= gx1; gx += 0.5f) {
      const bool metre = std::fmod(gx, 1.0f) == 0;
      out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#555\" stroke-width=\"1\"/>\n",
                         m.X(gx), m.Y(0), m.Y(0) + (metre ? 10 : 5));
      if (metre)
        out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"13\" fill=\"#333\" text-anchor=\"middle\">{:.0f} m</text>\n",
                           m.X(gx), m.Y(0) + 25, gx + 0.0f);  // + 0.0f turns -0 into 0
    }
  } else {
    // The terrain's profile, filled down to the bottom of the scene; ticks on the ground under them.
    std::string line;
    for (const GroundPoint& p : ground_profile(ground, gx0, gx1)) line += fmt::format("{:.1f},{:.1f} ", m.X(p.x), m.Y(p.y));
    line.pop_back();
    out += fmt::format("<polygon points=\"{} {:.1f},{:.1f} {:.1f},{:.1f}\" fill=\"#d9ccb3\"/>\n", line, m.X(gx1),
                       m.Y(low - 0.3f), m.X(gx0), m.Y(low - 0.3f));
    out += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"#555\" stroke-width=\"2\"/>\n", line);
    for (float gx = gx0; gx <= gx1; gx += 0.5f) {
      const bool metre = std::fmod(gx, 1.0f) == 0;
      const float gy = m.Y(ground.height_at(gx));
      out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#555\" stroke-width=\"1\"/>\n",
                         m.X(gx), gy, gy + (metre ? 10 : 5));
      if (metre)
        out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"13\" fill=\"#333\" text-anchor=\"middle\">{:.0f} m</text>\n",
                           m.X(gx), gy + 25, gx + 0.0f);
    }
  }
  out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#2a7\" stroke-width=\"2\" "
                     "stroke-dasharray=\"6,4\"/>\n",
                     m.X(0), m.Y(top_m), m.Y(0));
  const float last_x = std::isnan(o.final_x) ? frames.back()[0].x : o.final_x;
  out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#c33\" stroke-width=\"2\" "
                     "stroke-dasharray=\"6,4\"/>\n<text x=\"{3:.1f}\" y=\"{4:.1f}\" font-size=\"13\" fill=\"#c33\">"
                     "final x {5:.3f} m</text>\n",
                     m.X(last_x), m.Y(top_m), m.Y(ground.height_at(last_x)), m.X(last_x) + 5, m.Y(top_m) + 16, last_x);
  // The torso's path over the whole episode (one line per environment episode when it was reset).
  for (std::size_t seg = 0; seg <= o.resets.size(); ++seg) {
    const std::size_t from = seg == 0 ? 0 : o.resets[seg - 1], to = seg < o.resets.size() ? o.resets[seg] : frames.size();
    std::string path;
    for (std::size_t f = from; f < to; ++f) path += fmt::format("{:.1f},{:.1f} ", m.X(frames[f][0].x), m.Y(frames[f][0].y));
    out += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"#999\" stroke-width=\"1.5\" "
                       "stroke-dasharray=\"3,3\"/>\n", path);
  }

  // Each link drawn once in its own frame, moved by its recorded pose.
  const PixelMap local{0, 0, k};
  const sim::LinkState origin{};
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    std::string move, turn;
    for (const auto& f : frames) {
      move += fmt::format("{:.1f},{:.1f};", m.X(f[l].x), m.Y(f[l].y));
      turn += fmt::format("{:.2f};", -f[l].angle * 180 / kPi);
    }
    move.pop_back();
    turn.pop_back();
    const sim::LinkState& s0 = frames[0][l];
    out += fmt::format("<g fill=\"{}\" fill-opacity=\"0.9\" transform=\"translate({:.1f},{:.1f}) rotate({:.2f})\">\n",
                       link_colour(l), m.X(s0.x), m.Y(s0.y), -s0.angle * 180 / kPi);
    out += fmt::format("<animateTransform attributeName=\"transform\" type=\"translate\" dur=\"{}\" "
                       "repeatCount=\"indefinite\" values=\"{}\"{}/>\n", dur, move, key_times);
    out += fmt::format("<animateTransform attributeName=\"transform\" type=\"rotate\" additive=\"sum\" dur=\"{}\" "
                       "repeatCount=\"indefinite\" values=\"{}\"{}/>\n", dur, turn, key_times);
    out += link_shapes_svg(model, l, origin, local);
    out += link_hinges_svg(model, l, origin, local, std::max(2.5f, 0.025f * k));
    out += "</g>\n";
  }
  out += "</g>\n";
  // After a reset: which episode is showing, in the scene's corner while it plays (hidden in a still).
  const float total = static_cast<float>(std::max(1, steps.back()));
  for (std::size_t r = 0; r < o.resets.size(); ++r) {
    const float t0 = static_cast<float>(steps[o.resets[r]]) / total;
    const bool last = r + 1 == o.resets.size();
    const float t1 = last ? 1.0f : static_cast<float>(steps[o.resets[r + 1]]) / total;
    out += fmt::format("<text x=\"12\" y=\"22\" font-size=\"15\" font-weight=\"bold\" fill=\"#c33\" opacity=\"0\">"
                       "episode {} of {}: reset after a fall (the health rule ended episode {})\n"
                       "<animate attributeName=\"opacity\" calcMode=\"discrete\" dur=\"{}\" repeatCount=\"indefinite\" "
                       "values=\"{}\" keyTimes=\"{}\"/></text>\n",
                       r + 2, o.resets.size() + 1, r + 1, dur, last ? "0;1" : "0;1;0",
                       last ? fmt::format("0;{:.4f}", t0) : fmt::format("0;{:.4f};{:.4f}", t0, t1));
  }
  out += "</svg>\n";

  // Time bar.
  const float by = caption_h + scene_h + 14, bw = w - 190;
  out += fmt::format("<rect x=\"12\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"10\" fill=\"#ddd\"/>\n", by, bw);
  out += fmt::format("<rect x=\"12\" y=\"{:.1f}\" width=\"0\" height=\"10\" fill=\"#4f81bd\">\n"
                     "<animate attributeName=\"width\" from=\"0\" to=\"{:.1f}\" dur=\"{}\" repeatCount=\"indefinite\"/>"
                     "</rect>\n", by, bw, dur);
  out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"13\" fill=\"#333\">{:.1f} s, {} steps</text>\n", bw + 20,
                     by + 10, seconds, steps.back());
  // Each reset marked on the time bar; its label only where it clears the one before.
  float labelled_until = -1e30f;
  for (std::size_t r = 0; r < o.resets.size(); ++r) {
    const float rx = 12 + bw * static_cast<float>(steps[o.resets[r]]) / total;
    out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#c33\" stroke-width=\"2\"/>\n",
                       rx, by - 3, by + 13);
    if (rx - kResetLabelHalfWidth < labelled_until) continue;
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" fill=\"#c33\" text-anchor=\"middle\">reset</text>\n",
                       rx, by + 25);
    labelled_until = rx + kResetLabelHalfWidth;
  }
  out += "</svg>\n";
  return out;
}

}  // namespace erl2d::viz
