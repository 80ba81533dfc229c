#include "viz/episode_frame.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "viz/ground.h"
#include "viz/link_frame.h"
#include "viz/link_shapes.h"

namespace erl2d::viz {
namespace {

struct FrameLayout {
  float top_m = 0;      // world y at the top of the scene, m
  float caption_h = 0;  // px
  float scene_h = 0;    // px
  float low = 0;        // the lowest ground the camera sees in any frame, m (0 on flat ground)
  Bounds all;           // everything any frame draws, m
};

int even_up(float v) {
  const int i = static_cast<int>(std::ceil(v));
  return i + (i & 1);
}

FrameLayout layout_of(const sim::Model& model, std::span<const std::vector<sim::LinkState>> frames,
                 const EpisodeSvgOptions& o) {
  FrameLayout l;
  for (const auto& f : frames) l.all.grow(body_bounds(model, f));
  l.top_m = std::max(l.all.y1, 0.5f) + 0.25f;
  const float half = static_cast<float>(even_up(o.width)) / 2 / o.pixels_per_metre + 2;  // what the camera can see
  l.low = ground_low(model.ground, l.all.x0 - half, l.all.x1 + half);
  l.scene_h = (l.top_m - l.low + 0.3f) * o.pixels_per_metre;
  l.caption_h = kCaptionLineH * static_cast<float>(o.caption.size()) + 14;
  return l;
}

}  // namespace

FrameSize episode_frame_size(const sim::Model& model, std::span<const std::vector<sim::LinkState>> frames,
                             const EpisodeSvgOptions& o) {
  const FrameLayout l = layout_of(model, frames, o);
  return {even_up(o.width), even_up(l.caption_h + l.scene_h + kBarH)};
}

void draw_episode_frame(draw::Canvas& c, const sim::Model& model, std::span<const std::vector<sim::LinkState>> frames,
                        std::span<const int> steps, std::size_t i, const EpisodeSvgOptions& o) {
  const FrameLayout l = layout_of(model, frames, o);
  const FrameSize size = episode_frame_size(model, frames, o);
  const double w = size.width, k = o.pixels_per_metre;
  const std::vector<sim::LinkState>& pose = frames[i];
  // The camera keeps the torso in the middle: world x -> px.
  const double cam = pose[0].x;
  auto X = [&](double x) { return w / 2 + (x - cam) * k; };
  auto Y = [&](double y) { return l.caption_h + (l.top_m - y) * k; };
  const draw::Colour black{}, ink = draw::Colour::hex("#333333");

  for (std::size_t t = 0; t < o.caption.size(); ++t)
    c.text({12, 22 + kCaptionLineH * static_cast<double>(t)}, o.caption[t],
           {.size = t == 0 ? 16.0 : 14.0, .bold = t == 0, .colour = black});
  c.push_clip(0, l.caption_h, w, l.scene_h);
  c.rect(0, l.caption_h, w, l.scene_h, {.fill = draw::Colour::hex("#eef4fb"), .stroke = {}});
  // Ground with a tick every 0.5 m and a label every metre, over what the camera sees.
  const double half = w / 2 / k;
  const double gx0 = std::floor(cam - half) - 1, gx1 = std::ceil(cam + half) + 1;
  const sim::Ground& ground = model.ground;
  const bool flat = ground.terrain == sim::Terrain::kFlat;
  if (flat) {
    c.rect(X(gx0), Y(0), (gx1 - gx0) * k, 0.3 * k, {.fill = draw::Colour::hex("#d9ccb3"), .stroke = {}});
    c.line({X(gx0), Y(0)}, {X(gx1), Y(0)}, {draw::Colour::hex("#555555"), 2});
  } else {  // the terrain's profile, filled down to the bottom of the scene
    std::vector<draw::Point> line;
    for (const GroundPoint& p : ground_profile(ground, static_cast<float>(gx0), static_cast<float>(gx1)))
      line.push_back({X(p.x), Y(p.y)});
    std::vector<draw::Point> fill = line;
    fill.push_back({X(gx1), Y(l.low - 0.3)});
    fill.push_back({X(gx0), Y(l.low - 0.3)});
    c.polygon(fill, {.fill = draw::Colour::hex("#d9ccb3"), .stroke = {}});
    c.polyline(line, {draw::Colour::hex("#555555"), 2});
  }
  for (double gx = gx0; gx <= gx1; gx += 0.5) {
    const bool metre = std::fmod(gx, 1.0) == 0;
    const double gy = flat ? Y(0) : Y(ground.height_at(static_cast<float>(gx)));
    c.line({X(gx), gy}, {X(gx), gy + (metre ? 10 : 5)}, {draw::Colour::hex("#555555"), 1});
    if (metre)
      c.text({X(gx), gy + 25}, fmt::format("{:.0f} m", gx + 0.0), {.size = 13, .anchor = draw::Anchor::kMiddle, .colour = ink});
  }
  c.line({X(0), Y(l.top_m)}, {X(0), Y(0)}, {draw::Colour::hex("#22aa77"), 2, {6, 4}});
  const double last_x = std::isnan(o.final_x) ? frames.back()[0].x : o.final_x;
  const draw::Colour red = draw::Colour::hex("#cc3333");
  c.line({X(last_x), Y(l.top_m)}, {X(last_x), Y(flat ? 0.0 : ground.height_at(static_cast<float>(last_x)))}, {red, 2, {6, 4}});
  c.text({X(last_x) + 5, Y(l.top_m) + 16}, fmt::format("final x {:.3f} m", last_x), {.size = 13, .colour = red});
  // The torso's path so far (broken at each reset of the environment).
  std::vector<draw::Point> path;
  for (std::size_t f = 0; f <= i; ++f) {
    if (std::find(o.resets.begin(), o.resets.end(), f) != o.resets.end()) {
      if (path.size() > 1) c.polyline(path, {draw::Colour::hex("#999999"), 1.5, {3, 3}});
      path.clear();
    }
    path.push_back({X(frames[f][0].x), Y(frames[f][0].y)});
  }
  if (path.size() > 1) c.polyline(path, {draw::Colour::hex("#999999"), 1.5, {3, 3}});
  // The body at this pose, on the same pixel map as the SVG pictures' link shapes.
  const PixelMap m{static_cast<float>(cam - half), static_cast<float>(l.top_m + l.caption_h / k), static_cast<float>(k)};
  for (std::size_t li = 0; li < model.links.size(); ++li) {
    draw::Colour fill = draw::Colour::hex(link_colour(li));
    fill.alpha = 0.9;
    draw_link_shapes(c, model, li, pose[li], m, fill);
  }
  for (std::size_t li = 0; li < model.links.size(); ++li)
    draw_link_hinges(c, model, li, pose[li], m, std::max(2.5f, 0.025f * static_cast<float>(k)));
  const int episode = episode_of_frame(o.resets, i);
  if (episode > 0)
    c.text({12, l.caption_h + 22},
           fmt::format("episode {} of {}: reset after a fall (the health rule ended episode {})", episode + 1,
                       o.resets.size() + 1, episode),
           {.size = 15, .bold = true, .colour = red});
  c.pop_clip();

  // Time bar.
  const double by = l.caption_h + l.scene_h + 14, bw = w - 190;
  const double seconds = static_cast<double>(steps[i]) * o.seconds_per_step,
               total = static_cast<double>(steps.back()) * o.seconds_per_step;
  c.rect(12, by, bw, 10, {.fill = draw::Colour::hex("#dddddd"), .stroke = {}});
  c.rect(12, by, steps.back() > 0 ? bw * steps[i] / steps.back() : bw, 10, {.fill = draw::Colour::hex("#4f81bd"), .stroke = {}});
  c.text({bw + 20, by + 10}, fmt::format("{:.1f} / {:.1f} s, step {}", seconds, total, steps[i]), {.size = 13, .colour = ink});
  double labelled_until = -1e300;  // each reset marked on the bar; a label where it clears the one before
  for (const std::size_t r : o.resets) {
    const double rx = 12 + (steps.back() > 0 ? bw * steps[r] / steps.back() : 0);
    c.line({rx, by - 3}, {rx, by + 13}, {red, 2});
    if (rx - 16 < labelled_until) continue;  // 16 px: half a "reset" label at size 11
    c.text({rx, by + 25}, "reset", {.size = 11, .anchor = draw::Anchor::kMiddle, .colour = red});
    labelled_until = rx + 16;
  }
}

}  // namespace erl2d::viz
