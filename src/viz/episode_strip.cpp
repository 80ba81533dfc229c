#include "viz/episode_strip.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "viz/episode_svg.h"
#include "viz/ground.h"
#include "viz/link_shapes.h"

namespace erl2d::viz {
namespace {

constexpr double kMargin = 12;      // px, left and right
constexpr double kStripCaptionLineH = 20;
constexpr double kHeaderH = 40;     // a panel's time and x labels, px
constexpr double kGap = 8;          // between panels, px
constexpr double kGroundRoom = 36;  // below the lowest ground: ticks and metre labels, px
constexpr double kPlotGap = 26;     // between the panels and the plot, px
constexpr double kPlotH = 130;      // the plot's area, px
constexpr double kPlotBelow = 40;   // its time labels, px

struct StripLayout {
  double k = 100;
  double caption_h = 0;
  double panel_w = 0;      // px
  double scene_h = 0;      // px
  double top_m = 0;        // world y at the scenes' top, m
  double low_m = 0;        // the lowest ground any panel shows, m
  double half_m = 0;       // half a panel's width, m
  double width = 0, height = 0;
  std::vector<double> centre_m;  // each panel's camera x, m
  double panels_y = 0;     // top of the panels (their headers), px
  double plot_y = 0;       // top of the plot area, px
};

// Rough text width for the picture's width (DejaVu Sans averages about 0.55 em).
double text_width(const std::string& s, double size) { return static_cast<double>(s.size()) * size * 0.56; }

StripLayout layout_of(const sim::Model& model, std::span<const std::vector<sim::LinkState>> frames,
                 std::span<const std::size_t> picks, const StripOptions& o) {
  StripLayout l;
  l.k = o.pixels_per_metre;
  double widest = 0, top = 0.3;
  for (const std::size_t p : picks) {
    const Bounds b = body_bounds(model, frames[p]);
    widest = std::max(widest, static_cast<double>(b.x1 - b.x0));
    top = std::max(top, static_cast<double>(b.y1));
    l.centre_m.push_back(0.5 * (b.x0 + b.x1));
  }
  l.half_m = std::max(0.5, widest / 2 + 0.25);
  l.panel_w = 2 * l.half_m * l.k;
  double low = 0;
  for (const double c : l.centre_m)
    low = std::min(low, static_cast<double>(ground_low(model.ground, static_cast<float>(c - l.half_m),
                                                       static_cast<float>(c + l.half_m))));
  for (const double c : l.centre_m)  // the ground itself may rise above the bodies
    top = std::max(top, static_cast<double>(ground_high(model.ground, static_cast<float>(c - l.half_m),
                                                        static_cast<float>(c + l.half_m))));
  l.top_m = top + 0.12;
  l.low_m = low;
  l.scene_h = (l.top_m - l.low_m) * l.k + kGroundRoom;
  l.caption_h = o.caption.empty() ? 6 : kStripCaptionLineH * static_cast<double>(o.caption.size()) + 12;
  const double n = static_cast<double>(picks.size());
  l.width = 2 * kMargin + n * l.panel_w + (n - 1) * kGap;
  for (std::size_t t = 0; t < o.caption.size(); ++t)
    l.width = std::max(l.width, 2 * kMargin + text_width(o.caption[t], t == 0 ? 16 : 14));
  l.width = std::ceil(l.width);
  l.panels_y = l.caption_h;
  l.plot_y = l.panels_y + kHeaderH + l.scene_h + kPlotGap;
  l.height = std::ceil(l.plot_y + kPlotH + kPlotBelow);
  return l;
}

// A step of 1, 2 or 5 times a power of ten giving about `want` intervals over span.
double nice_step(double span, int want) {
  const double raw = span / want;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

bool contains(const std::vector<std::size_t>& v, std::size_t i) { return std::find(v.begin(), v.end(), i) != v.end(); }

}  // namespace

std::string strip_seconds(double seconds) {
  std::string s = fmt::format("{:.2f}", seconds + 0.0);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::vector<std::size_t> strip_frames(std::span<const int> steps, std::span<const int> targets) {
  std::vector<std::size_t> out;
  for (const int t : targets) {
    std::size_t i = 0;
    while (i + 1 < steps.size() && steps[i] < t) ++i;
    out.push_back(i);
  }
  return out;
}

StripSize episode_strip_size(const sim::Model& model, std::span<const std::vector<sim::LinkState>> frames,
                             std::span<const std::size_t> picks, const StripOptions& o) {
  const StripLayout l = layout_of(model, frames, picks, o);
  return {l.width, l.height};
}

void draw_episode_strip(draw::Canvas& c, const sim::Model& model, std::span<const std::vector<sim::LinkState>> frames,
                        std::span<const int> steps, std::span<const std::size_t> picks, const StripOptions& o) {
  const StripLayout l = layout_of(model, frames, picks, o);
  const double k = l.k;
  const draw::Colour black{}, ink = draw::Colour::hex("#333333"), grey = draw::Colour::hex("#555555"),
                     red = draw::Colour::hex("#cc3333"), green = draw::Colour::hex("#22aa77");
  const sim::Ground& ground = model.ground;
  const bool flat = ground.terrain == sim::Terrain::kFlat;
  auto seconds_of = [&](std::size_t i) { return static_cast<double>(steps[i]) * o.seconds_per_step; };

  for (std::size_t t = 0; t < o.caption.size(); ++t)
    c.text({kMargin, 22 + kStripCaptionLineH * static_cast<double>(t)}, o.caption[t],
           {.size = t == 0 ? 16.0 : 14.0, .bold = t == 0, .colour = black});

  const double start_height = frames.front()[0].y;  // the torso's height at the start pose
  std::vector<double> panel_x;                      // each panel's left edge, px
  for (std::size_t p = 0; p < picks.size(); ++p) {
    const std::size_t f = picks[p];
    const double px = kMargin + static_cast<double>(p) * (l.panel_w + kGap), sy = l.panels_y + kHeaderH;
    panel_x.push_back(px);
    const double cam = l.centre_m[p];
    auto X = [&](double x) { return px + l.panel_w / 2 + (x - cam) * k; };
    auto Y = [&](double y) { return sy + (l.top_m - y) * k; };
    // The header: the time, then the torso's x.
    c.text({px + l.panel_w / 2, l.panels_y + 16}, fmt::format("t = {} s", strip_seconds(seconds_of(f))),
           {.size = 14, .bold = true, .anchor = draw::Anchor::kMiddle, .colour = black});
    c.text({px + l.panel_w / 2, l.panels_y + 33}, fmt::format("x = {:.2f} m", frames[f][0].x + 0.0f),
           {.size = 12, .anchor = draw::Anchor::kMiddle, .colour = ink});

    c.push_clip(px, sy, l.panel_w, l.scene_h);
    c.rect(px, sy, l.panel_w, l.scene_h, {.fill = draw::Colour::hex("#eef4fb"), .stroke = {}});
    const double gx0 = std::floor(cam - l.half_m) - 1, gx1 = std::ceil(cam + l.half_m) + 1;
    const double bottom = l.low_m - l.scene_h / k;  // below the panel's bottom edge
    if (flat) {
      c.rect(X(gx0), Y(0), (gx1 - gx0) * k, (0 - bottom) * k, {.fill = draw::Colour::hex("#d9ccb3"), .stroke = {}});
      c.line({X(gx0), Y(0)}, {X(gx1), Y(0)}, {grey, 2});
    } else {
      std::vector<draw::Point> line;
      for (const GroundPoint& g : ground_profile(ground, static_cast<float>(gx0), static_cast<float>(gx1)))
        line.push_back({X(g.x), Y(g.y)});
      std::vector<draw::Point> fill = line;
      fill.push_back({X(gx1), Y(bottom)});
      fill.push_back({X(gx0), Y(bottom)});
      c.polygon(fill, {.fill = draw::Colour::hex("#d9ccb3"), .stroke = {}});
      c.polyline(line, {grey, 2});
    }
    for (double gx = gx0; gx <= gx1; gx += 0.5) {
      const bool metre = std::fmod(gx, 1.0) == 0;
      const double gy = flat ? Y(0) : Y(ground.height_at(static_cast<float>(gx)));
      c.line({X(gx), gy}, {X(gx), gy + (metre ? 10 : 5)}, {grey, 1});
      if (metre)
        c.text({X(gx), gy + 24}, fmt::format("{:.0f} m", gx + 0.0), {.size = 12, .anchor = draw::Anchor::kMiddle, .colour = ink});
    }
    c.line({X(0), Y(l.top_m)}, {X(0), Y(0)}, {green, 1.5, {6, 4}});  // the start line (clipped when out of view)
    c.line({px, Y(start_height)}, {px + l.panel_w, Y(start_height)}, {draw::Colour::hex("#8899aa"), 1, {2, 3}});
    const PixelMap m{static_cast<float>(cam - (px + l.panel_w / 2) / k), static_cast<float>(l.top_m + sy / k),
                     static_cast<float>(k)};
    for (std::size_t li = 0; li < model.links.size(); ++li) {
      draw::Colour fill = draw::Colour::hex(link_colour(li));
      fill.alpha = 0.9;
      draw_link_shapes(c, model, li, frames[f][li], m, fill);
    }
    for (std::size_t li = 0; li < model.links.size(); ++li)
      draw_link_hinges(c, model, li, frames[f][li], m, std::max(2.0f, 0.025f * static_cast<float>(k)));
    const int episode = episode_of_frame(o.resets, f);
    if (contains(o.terminals, f))
      c.text({px + 6, sy + 15}, "fell: episode ends", {.size = 11, .bold = true, .colour = red});
    else if (episode > 0)
      c.text({px + 6, sy + 15}, fmt::format("after reset {}", episode), {.size = 11, .bold = true, .colour = red});
    c.pop_clip();
    c.rect(px, sy, l.panel_w, l.scene_h, {.fill = {}, .stroke = draw::Stroke{draw::Colour::hex("#99aabb"), 1}});
  }

  // The torso's x against time, each panel's time under its centre.
  const double t_first = seconds_of(picks.front()), t_last = seconds_of(picks.back());
  double ax0 = panel_x.front() + l.panel_w / 2, ax1 = panel_x.back() + l.panel_w / 2, ta = t_first, tb = t_last;
  if (picks.size() < 2 || !(t_last > t_first)) {  // one time: the whole recording across the panels
    ax0 = kMargin + 56;
    ax1 = l.width - kMargin - 8;
    ta = 0;
    tb = std::max(1e-9, seconds_of(frames.size() - 1));
  }
  auto T = [&](double t) { return ax0 + (t - ta) / (tb - ta) * (ax1 - ax0); };
  double xmin = 1e30, xmax = -1e30;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double t = seconds_of(i);
    if (t < ta - 1e-9 || t > tb + 1e-9) continue;
    xmin = std::min(xmin, static_cast<double>(frames[i][0].x));
    xmax = std::max(xmax, static_cast<double>(frames[i][0].x));
  }
  if (!(xmax >= xmin)) xmin = xmax = 0;
  if (xmax - xmin < 0.1) {
    xmin -= 0.05;
    xmax += 0.05;
  }
  const double ystep = nice_step(xmax - xmin, 4);
  const double ylo = std::floor(xmin / ystep) * ystep, yhi = std::ceil(xmax / ystep) * ystep;
  const double py0 = l.plot_y, py1 = l.plot_y + kPlotH;
  auto V = [&](double x) { return py1 - (x - ylo) / (yhi - ylo) * kPlotH; };
  c.text({ax0 - 50, py0 - 10}, "torso x (m)", {.size = 12, .colour = ink});
  for (double y = ylo; y <= yhi + ystep * 1e-6; y += ystep) {
    c.line({ax0, V(y)}, {ax1, V(y)}, {draw::Colour::hex("#e4e4e4"), 1});
    c.text({ax0 - 6, V(y) + 4}, fmt::format("{:.{}f}", y + 0.0, ystep < 0.1 ? 2 : ystep < 1 ? 1 : 0),
           {.size = 11, .anchor = draw::Anchor::kEnd, .colour = ink});
  }
  c.line({ax0, py1}, {ax1, py1}, {grey, 1});
  c.line({ax0, py0}, {ax0, py1}, {grey, 1});
  // Resets: where the environment started again from the start pose. Every reset gets its line;
  // a label only where it does not run into the one before (a body falling every half second
  // would otherwise bury the plot's top in text).
  double labelled_until = -1e300;
  for (const std::size_t r : o.resets) {
    const double t = seconds_of(r);
    if (t < ta - 1e-9 || t > tb + 1e-9) continue;
    c.line({T(t), py0}, {T(t), py1}, {red, 1.5, {5, 3}});
    if (T(t) < labelled_until) continue;
    c.text({T(t) + 3, py0 + 11}, "reset after fall", {.size = 10, .colour = red});
    labelled_until = T(t) + 3 + 80;  // the label is about 75 px wide at size 10
  }
  // The curve, broken at each reset.
  std::vector<draw::Point> curve;
  auto flush = [&] {
    if (curve.size() > 1) c.polyline(curve, {draw::Colour::hex("#c0504d"), 1.8});
    curve.clear();
  };
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double t = seconds_of(i);
    if (t < ta - 1e-9 || t > tb + 1e-9) continue;
    if (contains(o.resets, i)) flush();
    curve.push_back({T(t), V(frames[i][0].x)});
  }
  flush();
  for (std::size_t p = 0; p < picks.size(); ++p) {
    const double t = seconds_of(picks[p]);
    const double cx = T(t), cy = V(frames[picks[p]][0].x);
    c.line({cx, py1}, {cx, py1 + 5}, {grey, 1});
    c.text({cx, py1 + 18}, strip_seconds(t), {.size = 11, .anchor = draw::Anchor::kMiddle, .colour = ink});
    c.circle({cx, cy}, 3.5, {.fill = black, .stroke = {}});
  }
  c.text({(ax0 + ax1) / 2, py1 + 34}, "time (s)", {.size = 12, .anchor = draw::Anchor::kMiddle, .colour = ink});
}

}  // namespace erl2d::viz
