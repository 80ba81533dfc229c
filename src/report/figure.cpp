#include "report/figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "draw/svg_canvas.h"

namespace erl2d::report {

std::string figure_svg(const Figure& f) {
  draw::SvgCanvas c(f.width, f.height, f.title);
  f.draw(c);
  return c.finish();
}

Ticks data_ticks(double lo, double hi) {
  const double margin = std::isfinite(hi - lo) && hi > lo ? 0.04 * (hi - lo) : 0;
  return nice_ticks(lo - margin, hi + margin, 6, 0, false);
}

bool fixed_colour(const std::string& name) { return name == "erl" || name == "rl-only"; }

draw::Colour method_colour(const std::string& method, std::size_t colour_index) {
  if (method == "erl") return draw::Colour::hex("#1f77b4");
  if (method == "rl-only") return draw::Colour::hex("#d62728");
  static const char* const kOthers[] = {"#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  return draw::Colour::hex(kOthers[colour_index % std::size(kOthers)]);
}

std::size_t colour_index(const std::vector<std::string>& names, std::size_t i) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < i && k < names.size(); ++k) n += fixed_colour(names[k]) ? 0 : 1;
  return n;
}

bool any_labelled(const std::vector<LegendGroup>& groups) {
  for (const LegendGroup& g : groups)
    if (!g.method.empty() && g.method != g.name) return true;
  return false;
}

std::string generation_label(const std::vector<LegendGroup>& groups) {
  for (const LegendGroup& g : groups)
    if (g.method == "rl-only" || (g.method.empty() && g.name == "rl-only"))
      return "Generation (rl-only: one block of PPO episodes, as many as an ERL generation)";
  return "Generation";
}

void draw_axes(draw::Canvas& c, const Axes& a, const AxesText& t) {
  const PlotArea& p = a.area;
  const draw::Colour ink = draw::Colour::hex("#222222");
  const double mid = (p.left + p.right) / 2;
  // Above the plot area (28 and 50 px from the top for a figure of one plot), so that a figure
  // of several plots stacks them.
  c.text({mid, p.top - 42}, t.title, {.size = 17, .bold = true, .anchor = draw::Anchor::kMiddle, .colour = {}});
  c.text({mid, p.top - 20}, t.subtitle, {.size = 12, .anchor = draw::Anchor::kMiddle, .colour = draw::Colour::hex("#444444")});
  const draw::Stroke grid{draw::Colour::hex("#e4e4e4"), 1};
  for (const double v : a.y.values) c.line({p.left, a.Y(v)}, {p.right, a.Y(v)}, grid);
  for (const double g : a.x.values) c.line({a.X(g), p.top}, {a.X(g), p.bottom}, grid);
  if (a.y.lo < 0 && a.y.hi > 0) c.line({p.left, a.Y(0)}, {p.right, a.Y(0)}, {draw::Colour::hex("#999999"), 1});
  const draw::Point axis[] = {{p.left, p.top}, {p.left, p.bottom}, {p.right, p.bottom}};
  c.polyline(axis, {ink, 1.2});
  const draw::TextStyle tick_end{.size = 12, .anchor = draw::Anchor::kEnd, .colour = ink};
  const draw::TextStyle tick_mid{.size = 12, .anchor = draw::Anchor::kMiddle, .colour = ink};
  for (const double v : a.y.values) {
    c.line({p.left - 5, a.Y(v)}, {p.left, a.Y(v)}, {ink, 1});
    c.text({p.left - 8, a.Y(v) + 4}, fmt::format("{:.{}f}", v, a.y.decimals), tick_end);
  }
  for (const double g : a.x.values) {
    c.line({a.X(g), p.bottom}, {a.X(g), p.bottom + 5}, {ink, 1});
    c.text({a.X(g), p.bottom + 20}, fmt::format("{:.{}f}", g, a.x.decimals), tick_mid);
  }
  c.text({mid, p.bottom + 45}, t.x_label, {.size = 13, .anchor = draw::Anchor::kMiddle, .colour = {}});
  c.text({24, (p.top + p.bottom) / 2}, t.y_label, {.size = 13, .anchor = draw::Anchor::kMiddle, .colour = {}, .rotate = -90});
}

double draw_legend(draw::Canvas& c, const PlotArea& area, double y, const std::vector<LegendRow>& rows) {
  const double x = area.legend_x;
  const draw::TextStyle plain{.size = 12, .colour = draw::Colour::hex("#222222")};
  for (const LegendRow& r : rows) {
    switch (r.kind) {
      case LegendRow::kHeading:
        c.text({x, y}, r.text, {.size = 12, .bold = true, .colour = draw::Colour::hex("#222222")});
        y += 22;
        continue;
      case LegendRow::kText:
        c.text({x, y}, r.text, plain);
        y += 18;
        continue;
      case LegendRow::kBand:
      case LegendRow::kBandLine: {
        draw::Colour band = r.colour;
        band.alpha = 0.13;
        c.rect(x, y - 10, 30, 12, {.fill = band, .stroke = {}});
        if (r.kind == LegendRow::kBandLine) c.line({x, y - 4}, {x + 30, y - 4}, {r.colour, 2.2});
        break;
      }
      case LegendRow::kDot:
        c.circle({x + 15, y - 4}, 3.5, {.fill = r.colour, .stroke = {}});
        break;
      case LegendRow::kLine:
        c.line({x, y - 4}, {x + 30, y - 4}, {r.colour, 2.2});
        break;
      case LegendRow::kDashed:
        c.line({x, y - 4}, {x + 30, y - 4}, {r.colour, 1.8, {6, 4}});
        break;
      case LegendRow::kDotted:
        c.line({x, y - 4}, {x + 30, y - 4}, {r.colour, 1.3, {2, 3}});
        break;
    }
    c.text({x + 38, y}, r.text, plain);
    y += 20;
  }
  return y;
}

double draw_method_legend(draw::Canvas& c, const PlotArea& area, const std::vector<LegendGroup>& groups) {
  std::vector<LegendRow> rows{{any_labelled(groups) ? "Label (trials)" : "Method (trials)", {}, LegendRow::kHeading}};
  std::vector<std::string> names;
  for (const LegendGroup& g : groups) names.push_back(g.name);
  for (std::size_t i = 0; i < groups.size(); ++i)
    rows.push_back({fmt::format("{} ({})", groups[i].name, groups[i].trials),
                    method_colour(groups[i].name, colour_index(names, i)), LegendRow::kBandLine});
  return draw_legend(c, area, area.top + 8, rows);
}

TextBox text_box(draw::Point at, std::string_view text, double size) {
  // DejaVu Sans' advances (kFontFamily): digits 0.636 em, "#" 0.838 em; any other character is
  // given 0.9 em, wider than most, so a box is never smaller than its text.
  double em = 0;
  for (const char ch : text) em += ch >= '0' && ch <= '9' ? 0.64 : ch == '#' ? 0.84 : 0.9;
  return {at.x, at.y - size, at.x + em * size, at.y + 0.25 * size};
}

std::vector<std::optional<draw::Point>> place_labels(std::span<const draw::Point> anchors,
                                                     std::span<const std::string> texts, double size,
                                                     const PlotArea& area) {
  std::vector<std::optional<draw::Point>> out(anchors.size());
  std::vector<TextBox> placed;
  for (std::size_t i = 0; i < anchors.size() && i < texts.size(); ++i) {
    const draw::Point p = anchors[i];
    const double w = text_box({0, 0}, texts[i], size).x1;
    const double h = size;
    const draw::Point tries[] = {{p.x + 4, p.y - 6},         {p.x + 4, p.y + 6 + h},         {p.x - 4 - w, p.y - 6},
                                 {p.x - 4 - w, p.y + 6 + h}, {p.x + 4, p.y - 6 - h},         {p.x + 4, p.y + 6 + 2 * h},
                                 {p.x - 4 - w, p.y - 6 - h}, {p.x - 4 - w, p.y + 6 + 2 * h}, {p.x + 4, p.y - 6 - 2 * h},
                                 {p.x + 4, p.y + 6 + 3 * h}};
    for (const draw::Point& at : tries) {
      const TextBox b = text_box(at, texts[i], size);
      if (b.x0 < area.left || b.x1 > area.right || b.y0 < area.top || b.y1 > area.bottom) continue;
      if (std::any_of(placed.begin(), placed.end(), [&](const TextBox& o) { return o.overlaps(b); })) continue;
      placed.push_back(b);
      out[i] = at;
      break;
    }
  }
  return out;
}

void clip_to_plot(draw::Canvas& c, const PlotArea& area) {
  c.push_clip(area.left - 4, area.top - 4, area.right - area.left + 8, area.bottom - area.top + 8);
}

void fill_band(draw::Canvas& c, const std::vector<draw::Point>& upper, const std::vector<draw::Point>& lower,
               draw::Colour colour, double alpha) {
  std::vector<draw::Point> band = upper;
  band.insert(band.end(), lower.rbegin(), lower.rend());
  colour.alpha = alpha;
  c.polygon(band, {.fill = colour, .stroke = {}});
}

void draw_curve_layer(draw::Canvas& c, const Axes& a, std::span<const CurvePoint> run, draw::Colour colour, int layer,
                      bool mark_points) {
  std::vector<draw::Point> upper, lower, mean;
  for (const CurvePoint& g : run) {
    upper.push_back({a.X(g.generation), a.Y(g.stat.mean + g.stat.std)});
    lower.push_back({a.X(g.generation), a.Y(g.stat.mean - g.stat.std)});
    mean.push_back({a.X(g.generation), a.Y(g.stat.mean)});
  }
  if (layer == 0) {
    fill_band(c, upper, lower, colour, 0.13);
  } else if (layer == 1) {
    c.polyline(upper, {colour, 1.3, {2, 3}});
    c.polyline(lower, {colour, 1.3, {2, 3}});
  } else {
    c.polyline(mean, {colour, 2.2, {}, true});
    if (mark_points)
      for (const draw::Point& pt : mean) c.circle(pt, 2.6, {.fill = colour, .stroke = {}});
  }
}

}  // namespace erl2d::report
