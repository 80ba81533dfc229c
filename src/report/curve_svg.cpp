#include "report/curve_svg.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/xml_text.h"
#include "report/nice_ticks.h"

namespace erl2d::report {
namespace {

// Picture geometry, pixels: the plot area sits left, the legend in a column on its right.
constexpr double kWidth = 900, kHeight = 540;
constexpr double kLeft = 90, kRight = 690, kTop = 70, kBottom = 470;
constexpr double kLegendX = 712;

// erl blue and rl-only red as in most ERL-vs-RL plots; further methods take the next colours.
const char* colour_of(const std::string& method, std::size_t index) {
  if (method == "erl") return "#1f77b4";
  if (method == "rl-only") return "#d62728";
  static const char* const kOthers[] = {"#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  return kOthers[index % std::size(kOthers)];
}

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

}  // namespace

std::string curve_svg(const Summary& summary, Quantity q) {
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
  const Ticks xt = nice_ticks(0, std::max(last_gen, 1), 8, 1, false);
  const Ticks yt = nice_ticks(y_lo, y_hi, 6, 0, true);
  auto X = [&](double g) { return kLeft + (g - xt.lo) / (xt.hi - xt.lo) * (kRight - kLeft); };
  auto Y = [&](double v) { return kBottom - (v - yt.lo) / (yt.hi - yt.lo) * (kBottom - kTop); };

  std::string o = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"DejaVu Sans, Arial, sans-serif\">\n"
      "<title>{2}</title>\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
      "<defs><clipPath id=\"plot\"><rect x=\"{3:.2f}\" y=\"{4:.2f}\" width=\"{5:.2f}\" "
      "height=\"{6:.2f}\"/></clipPath></defs>\n",
      kWidth, kHeight, fitness ? "Best agent's fitness per generation" : "Figure 2.3: best agent's last-episode return",
      kLeft - 4, kTop - 4, kRight - kLeft + 8, kBottom - kTop + 8);  // 4 px slack: edge markers stay whole
  // Title and the one line that says what a point is.
  o += fmt::format(
      "<text x=\"{:.2f}\" y=\"28\" font-size=\"17\" font-weight=\"bold\" text-anchor=\"middle\">{}</text>\n",
      (kLeft + kRight) / 2,
      fitness ? "Best agent's fitness per generation" : "Figure 2.3: best agent's last-episode return");
  o += fmt::format(
      "<text x=\"{:.2f}\" y=\"50\" font-size=\"12\" fill=\"#444\" text-anchor=\"middle\">Best agent = highest fitness "
      "in its generation. Solid: mean over trials; dotted and shaded: mean ± 1 sample std</text>\n",
      (kLeft + kRight) / 2);

  // Grid, zero line, axes, ticks and their labels.
  o += "<g stroke=\"#e4e4e4\" stroke-width=\"1\">\n";
  for (const double v : yt.values)
    o += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\"/>\n", kLeft, Y(v), kRight, Y(v));
  for (const double g : xt.values)
    o += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\"/>\n", X(g), kTop, X(g), kBottom);
  o += "</g>\n";
  if (yt.lo < 0 && yt.hi > 0)
    o += fmt::format(
        "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"#999\" stroke-width=\"1\"/>\n", kLeft,
        Y(0), kRight, Y(0));
  o += fmt::format("<path d=\"M{:.2f},{:.2f} V{:.2f} H{:.2f}\" fill=\"none\" stroke=\"#222\" stroke-width=\"1.2\"/>\n",
                   kLeft, kTop, kBottom, kRight);
  o += "<g font-size=\"12\" fill=\"#222\">\n";
  for (const double v : yt.values)
    o += fmt::format(
        "<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\" stroke=\"#222\"/>"
        "<text x=\"{3:.2f}\" y=\"{4:.2f}\" text-anchor=\"end\">{5:.{6}f}</text>\n",
        kLeft - 5, Y(v), kLeft, kLeft - 8, Y(v) + 4, v, yt.decimals);
  for (const double g : xt.values)
    o += fmt::format(
        "<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"#222\"/>"
        "<text x=\"{0:.2f}\" y=\"{3:.2f}\" text-anchor=\"middle\">{4:.0f}</text>\n",
        X(g), kBottom, kBottom + 5, kBottom + 20, g);
  o += "</g>\n";
  o += fmt::format(
      "<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"13\" text-anchor=\"middle\">Generation (rl-only: one block of "
      "PPO episodes, as many as an ERL generation)</text>\n",
      (kLeft + kRight) / 2, kBottom + 45);
  o += fmt::format(
      "<text transform=\"translate({:.2f},{:.2f}) rotate(-90)\" font-size=\"13\" text-anchor=\"middle\">{}</text>\n",
      24.0, (kTop + kBottom) / 2,
      fitness ? "Best agent's fitness: final torso x (m)" : "Best agent's last-episode return (cumulative reward)");

  // Curves: band first (under every line), then the dotted edges, then the mean on top.
  std::string bands, edges, means;
  for (std::size_t mi = 0; mi < summary.methods.size(); ++mi) {
    const MethodSummary& m = summary.methods[mi];
    const char* c = colour_of(m.method, mi);
    for (const auto& run : runs_of(m, q)) {
      std::string upper, lower, mean, band;
      for (const GenerationStats* g : run) {
        const MeanStd& s = value_of(*g, q);
        upper += fmt::format("{:.2f},{:.2f} ", X(g->generation), Y(s.mean + s.std));
        lower += fmt::format("{:.2f},{:.2f} ", X(g->generation), Y(s.mean - s.std));
        mean += fmt::format("{:.2f},{:.2f} ", X(g->generation), Y(s.mean));
      }
      band = upper;
      for (auto it = run.rbegin(); it != run.rend(); ++it) {
        const MeanStd& s = value_of(**it, q);
        band += fmt::format("{:.2f},{:.2f} ", X((*it)->generation), Y(s.mean - s.std));
      }
      bands += fmt::format("<polygon points=\"{}\" fill=\"{}\" fill-opacity=\"0.13\" stroke=\"none\"/>\n", band, c);
      edges += fmt::format(
          "<polyline points=\"{0}\" fill=\"none\" stroke=\"{2}\" stroke-width=\"1.3\" stroke-dasharray=\"2,3\"/>\n"
          "<polyline points=\"{1}\" fill=\"none\" stroke=\"{2}\" stroke-width=\"1.3\" stroke-dasharray=\"2,3\"/>\n",
          upper, lower, c);
      means += fmt::format(
          "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2.2\" "
          "stroke-linejoin=\"round\"/>\n",
          mean, c);
      if (m.curve.size() <= 60)  // few points: mark each, so a single generation still shows
        for (const GenerationStats* g : run)
          means += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"2.6\" fill=\"{}\"/>\n", X(g->generation),
                               Y(value_of(*g, q).mean), c);
    }
  }
  o += "<g clip-path=\"url(#plot)\">\n" + bands + edges + means + "</g>\n";

  // Legend: a swatch per method (mean line over its band), then what solid and dotted mean.
  double ly = kTop + 8;
  o += fmt::format(
      "<g font-size=\"12\" fill=\"#222\">\n<text x=\"{:.2f}\" y=\"{:.2f}\" font-weight=\"bold\">Method "
      "(trials)</text>\n",
      kLegendX, ly);
  ly += 22;
  for (std::size_t mi = 0; mi < summary.methods.size(); ++mi) {
    const MethodSummary& m = summary.methods[mi];
    const char* c = colour_of(m.method, mi);
    o += fmt::format(
        "<rect x=\"{0:.2f}\" y=\"{1:.2f}\" width=\"30\" height=\"12\" fill=\"{2}\" fill-opacity=\"0.13\"/>"
        "<line x1=\"{0:.2f}\" y1=\"{3:.2f}\" x2=\"{4:.2f}\" y2=\"{3:.2f}\" stroke=\"{2}\" stroke-width=\"2.2\"/>"
        "<text x=\"{5:.2f}\" y=\"{6:.2f}\">{7} ({8})</text>\n",
        kLegendX, ly - 10, c, ly - 4, kLegendX + 30, kLegendX + 38, ly, xml_escape(m.method), m.trials.size());
    ly += 20;
  }
  ly += 10;
  o += fmt::format(
      "<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\" stroke=\"#444\" stroke-width=\"2.2\"/>"
      "<text x=\"{3:.2f}\" y=\"{4:.2f}\">mean</text>\n"
      "<line x1=\"{0:.2f}\" y1=\"{5:.2f}\" x2=\"{2:.2f}\" y2=\"{5:.2f}\" stroke=\"#444\" stroke-width=\"1.3\" "
      "stroke-dasharray=\"2,3\"/><text x=\"{3:.2f}\" y=\"{6:.2f}\">mean ± 1 std</text>\n",
      kLegendX, ly - 4, kLegendX + 30, kLegendX + 38, ly, ly + 16, ly + 20);
  o += "</g>\n</svg>\n";
  return o;
}

}  // namespace erl2d::report
