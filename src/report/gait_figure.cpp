#include "report/gait_figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "report/nice_ticks.h"

namespace erl2d::report {
namespace {

using Measure = const MeanStd& (*)(const GaitStats&);
const MeanStd& height_of(const GaitStats& g) { return g.torso_height; }
const MeanStd& upright_of(const GaitStats& g) { return g.upright; }

bool measured(const MeanStd& s) { return s.n > 0 && std::isfinite(s.mean) && std::isfinite(s.std); }

// Runs of consecutive drawable points: a generation without a measured trial (or a NaN) breaks
// the line, never bridges it.
std::vector<std::vector<const GaitPoint*>> runs_of(const MethodGait& m, Measure q) {
  std::vector<std::vector<const GaitPoint*>> runs(1);
  for (const GaitPoint& g : m.curve) {
    if (measured(q(g.stats))) {
      runs.back().push_back(&g);
    } else if (!runs.back().empty()) {
      runs.emplace_back();
    }
  }
  if (runs.back().empty()) runs.pop_back();
  return runs;
}

// One plot: bands first (under every line), then the dotted edges, then the means on top.
void draw_plot(draw::Canvas& c, const GaitSummary& gait, const Axes& a, Measure q) {
  clip_to_plot(c, a.area);
  for (int layer = 0; layer < 3; ++layer)
    for (const MethodGait& m : gait.methods) {
      const draw::Colour colour = method_colour(m.method, m.index);
      for (const auto& run : runs_of(m, q)) {
        std::vector<CurvePoint> points;
        for (const GaitPoint* g : run) points.push_back({g->generation, q(g->stats)});
        draw_curve_layer(c, a, points, colour, layer, m.curve.size() <= 60);  // few points: mark each
      }
    }
  c.pop_clip();
}

void draw_gait(draw::Canvas& c, const GaitSummary& gait) {
  int last_gen = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const MethodGait& m : gait.methods)
    for (const GaitPoint& g : m.curve) {
      last_gen = std::max(last_gen, g.generation);
      if (!measured(g.stats.torso_height)) continue;
      lo = std::min(lo, g.stats.torso_height.mean - g.stats.torso_height.std);
      hi = std::max(hi, g.stats.torso_height.mean + g.stats.torso_height.std);
    }
  if (!(lo <= hi)) lo = 0, hi = 1;  // nothing drawable: an empty plot with a sensible axis
  const Ticks x = nice_ticks(0, std::max(last_gen, 1), 8, 1, false);
  std::vector<LegendGroup> groups;
  for (const MethodGait& m : gait.methods) groups.push_back({m.method, m.kind, m.trials.size()});
  const std::string x_label = generation_label(groups);

  Axes height;
  height.area = {.left = 90, .right = 690, .top = 70, .bottom = 390, .legend_x = 712};
  height.x = x;
  height.y = data_ticks(lo, hi);
  draw_axes(c, height,
            {"Best agent's torso height per generation",
             "Best agent = highest fitness in its generation, its last episode. Solid: mean over trials; dotted and "
             "shaded: mean ± 1 sample std",
             x_label, "Mean torso height above the ground (m)"});
  draw_plot(c, gait, height, height_of);

  Axes upright;
  upright.area = {.left = 90, .right = 690, .top = 530, .bottom = 850, .legend_x = 712};
  upright.x = x;
  upright.y = nice_ticks(0, 1, 5, 0, true);
  draw_axes(c, upright,
            {"Best agent's upright fraction per generation",
             "The fraction of its last episode's steps with the torso upright", x_label, "Upright fraction of steps"});
  draw_plot(c, gait, upright, upright_of);

  // One legend for both plots: a swatch per group (its trials with gait measures), then what
  // solid and dotted mean.
  std::vector<LegendRow> rows{{any_labelled(groups) ? "Label (trials)" : "Method (trials)", {}, LegendRow::kHeading}};
  for (const MethodGait& m : gait.methods)
    rows.push_back({fmt::format("{} ({})", m.method, m.trials.size()), method_colour(m.method, m.index),
                    LegendRow::kBandLine});
  const double y = draw_legend(c, height.area, height.area.top + 8, rows);
  const draw::Colour grey = draw::Colour::hex("#444444");
  draw_legend(c, height.area, y + 10, {{"mean", grey, LegendRow::kLine}, {"mean ± 1 std", grey, LegendRow::kDotted}});
}

}  // namespace

Figure gait_figure(const GaitSummary& gait) {
  auto g = std::make_shared<const GaitSummary>(gait);
  return {"report_gait", "Best agent's gait per generation", 900, 900, [g](draw::Canvas& c) { draw_gait(c, *g); }};
}

}  // namespace erl2d::report
