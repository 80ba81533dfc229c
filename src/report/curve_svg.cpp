#include "report/curve_svg.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "report/nice_ticks.h"

namespace erl2d::report {
namespace {

const MeanStd& value_of(const GenerationStats& g, Quantity q) {
  return q == Quantity::kFitness ? g.fitness : g.last_return;
}

bool drawable(const MeanStd& s) { return std::isfinite(s.mean) && std::isfinite(s.std); }

// Runs of consecutive drawable points: a missing (NaN) point breaks the line, never bridges it.
std::vector<std::vector<const GenerationStats*>> runs_of(const MethodSummary& m, Quantity q) {
  std::vector<std::vector<const GenerationStats*>> runs(1);
  for (const GenerationStats& g : m.curve) {
    if (drawable(value_of(g, q))) {
      runs.back().push_back(&g);
    } else if (!runs.back().empty()) {
      runs.emplace_back();
    }
  }
  if (runs.back().empty()) runs.pop_back();
  return runs;
}

// The thesis' Figure 2.3 plots the best agent's return per generation; the fitness beside it is
// the same figure's other quantity (the thesis gives only the return).
std::string figure_title(Quantity q) {
  return q == Quantity::kFitness ? "Figure 2.3b: best agent's fitness per generation"
                                 : "Figure 2.3a: best agent's last-episode return";
}

void draw_curves(draw::Canvas& c, const Summary& summary, Quantity q) {
  const bool fitness = q == Quantity::kFitness;
  // Data ranges: every generation any method has, and every mean ± std drawn.
  int last_gen = 0;
  double y_lo = std::numeric_limits<double>::infinity(), y_hi = -y_lo;
  for (const MethodSummary& m : summary.methods) {
    last_gen = std::max(last_gen, m.longest_generations - 1);
    for (const GenerationStats& g : m.curve) {
      const MeanStd& s = value_of(g, q);
      if (!drawable(s)) continue;
      y_lo = std::min(y_lo, s.mean - s.std);
      y_hi = std::max(y_hi, s.mean + s.std);
    }
  }
  std::vector<LegendGroup> groups;
  std::vector<std::string> names;
  for (const MethodSummary& m : summary.methods) {
    groups.push_back({m.method, m.kind, m.trials.size()});
    names.push_back(m.method);
  }
  Axes a;
  a.x = nice_ticks(0, std::max(last_gen, 1), 8, 1, false);
  a.y = data_ticks(y_lo, y_hi);
  draw_axes(c, a,
            {figure_title(q),
             "Best agent = highest fitness in its generation. Solid: mean over trials; dotted and shaded: mean ± 1 "
             "sample std",
             generation_label(groups),
             fitness ? "Best agent's fitness: final torso x (m)" : "Best agent's last-episode return (cumulative reward)"});

  // Curves: bands first (under every line), then the dotted edges, then the means on top.
  const PlotArea& p = a.area;
  clip_to_plot(c, p);
  for (int layer = 0; layer < 3; ++layer)
    for (std::size_t mi = 0; mi < summary.methods.size(); ++mi) {
      const MethodSummary& m = summary.methods[mi];
      const draw::Colour colour = method_colour(m.method, colour_index(names, mi));
      for (const auto& run : runs_of(m, q)) {
        std::vector<CurvePoint> points;
        for (const GenerationStats* g : run) points.push_back({g->generation, value_of(*g, q)});
        draw_curve_layer(c, a, points, colour, layer, m.curve.size() <= 60);  // few points: mark each
      }
    }
  c.pop_clip();

  // Legend: a swatch per method (mean line over its band), then what solid and dotted mean.
  const double y = draw_method_legend(c, p, groups);
  const draw::Colour grey = draw::Colour::hex("#444444");
  draw_legend(c, p, y + 10, {{"mean", grey, LegendRow::kLine}, {"mean ± 1 std", grey, LegendRow::kDotted}});
}

}  // namespace

Figure curve_figure(const Summary& summary, Quantity q) {
  const bool fitness = q == Quantity::kFitness;
  auto s = std::make_shared<const Summary>(summary);
  return {fitness ? "report_fitness" : "report_return", figure_title(q), 900, 540,
          [s, q](draw::Canvas& c) { draw_curves(c, *s, q); }};
}

std::string curve_svg(const Summary& summary, Quantity q) { return figure_svg(curve_figure(summary, q)); }

}  // namespace erl2d::report
