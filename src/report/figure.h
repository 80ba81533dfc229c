#pragma once
// A report figure as drawing code (draw::Canvas): the same code gives the SVG (here), and the
// PNG and PDF (raster's Cairo backend, in the cli).
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "draw/canvas.h"
#include "report/nice_ticks.h"
#include "report/sample_stats.h"

namespace erl2d::report {

struct Figure {
  std::string name;  // file stem: "report_fitness" -> report_fitness.svg, .png, .pdf
  std::string title;
  double width = 900, height = 540;  // px (PDF: pt)
  std::function<void(draw::Canvas&)> draw;
};

// The figure as a self-contained SVG document.
std::string figure_svg(const Figure& figure);

// What the plot figures share: a 900 x 540 picture, the plot area left, a legend column right.
struct PlotArea {
  double left = 90, right = 690, top = 70, bottom = 470, legend_x = 712;
};

// Data to pixels for a plot area and its two axes.
struct Axes {
  PlotArea area;
  Ticks x, y;
  double X(double v) const { return area.left + (v - x.lo) / (x.hi - x.lo) * (area.right - area.left); }
  double Y(double v) const { return area.bottom - (v - y.lo) / (y.hi - y.lo) * (area.bottom - area.top); }
};

struct AxesText {
  std::string title;     // bold, over the plot
  std::string subtitle;  // what a point is, under the title
  std::string x_label, y_label;
};

// Title and subtitle (42 and 20 px above the plot area), grid, zero line, axes with ticks and labels.
void draw_axes(draw::Canvas& c, const Axes& axes, const AxesText& text);

// A y axis over the data's range [lo, hi] (4 % of the span beyond each end, ticks inside), so a
// small value below 0 does not stretch the axis to the next round number.
Ticks data_ticks(double lo, double hi);

// A group's colour: erl blue and rl-only red wherever they appear; every other group (a method or
// a label) the colour of its place among the other groups (colour_index). Groups come in the
// report's order (erl, rl-only, then the rest alphabetically), so the same groups get the same
// colours in every report.
draw::Colour method_colour(const std::string& method, std::size_t colour_index);
// colour_index of names[i]: how many of the names before it are neither erl nor rl-only.
std::size_t colour_index(const std::vector<std::string>& names, std::size_t i);

// Legend rows in the column right of the plot, from y; returns the y after the last row.
struct LegendRow {
  std::string text;
  draw::Colour colour;
  enum Kind { kHeading, kLine, kDashed, kDotted, kBand, kBandLine, kDot, kText } kind = kLine;
};
double draw_legend(draw::Canvas& c, const PlotArea& area, double y, const std::vector<LegendRow>& rows);

// A group of trials as a figure shows it: its name (a label, or its trials' method), that method,
// and how many trials it has.
struct LegendGroup {
  std::string name;
  std::string method;
  std::size_t trials = 0;
};
// Whether a group is named by a label (erl2d report --label) rather than by its method.
bool any_labelled(const std::vector<LegendGroup>& groups);
// The legend's first block: the heading "Method (trials)" ("Label (trials)" when the groups are
// labels) and a swatch per group (its name and trial count), in method_colour order, at the top
// of the legend column; returns the y after it.
double draw_method_legend(draw::Canvas& c, const PlotArea& area, const std::vector<LegendGroup>& groups);

// The x axis label of a per-generation figure: "Generation", with what a generation is for RL
// only when one of the groups is rl-only.
std::string generation_label(const std::vector<LegendGroup>& groups);

// The box a text of `size` px takes when drawn at `at` (its baseline's left end), px, y down: from
// the font's ascent to below its baseline, as wide as DejaVu Sans' advances for digits and "#"
// (wider for other characters), so boxes that do not overlap here do not overlap drawn.
struct TextBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool overlaps(const TextBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};
TextBox text_box(draw::Point at, std::string_view text, double size);

// Where to draw each label (its baseline's left end) near its anchor point: the first of a few
// places around the point (right above, right below, left above, left below, then further up and
// down) whose box stays inside `area` and overlaps no label placed before it; none (nullopt)
// when every place is taken: the figure's legend names that one anyway.
std::vector<std::optional<draw::Point>> place_labels(std::span<const draw::Point> anchors,
                                                     std::span<const std::string> texts, double size,
                                                     const PlotArea& area);

// Clips what follows to the plot area with 4 px of slack, so markers on its edges stay whole
// (pop_clip() ends it).
void clip_to_plot(draw::Canvas& c, const PlotArea& area);

// A shaded band: `upper` left to right, then `lower` back, filled with `colour` at `alpha`.
void fill_band(draw::Canvas& c, const std::vector<draw::Point>& upper, const std::vector<draw::Point>& lower,
               draw::Colour colour, double alpha);

// One point of a mean ± 1 std curve: its generation and the statistic there.
struct CurvePoint {
  int generation = 0;
  MeanStd stat;
};
// One layer of one unbroken run of such a curve, so that a figure drawing layer 0 of every group,
// then 1, then 2, puts every band under every dotted edge and every edge under every mean:
// 0 the shaded band, 1 the dotted mean ± std edges, 2 the mean line (each point marked when
// mark_points: a single generation still shows).
void draw_curve_layer(draw::Canvas& c, const Axes& a, std::span<const CurvePoint> run, draw::Colour colour, int layer,
                      bool mark_points);

}  // namespace erl2d::report
