// What every report figure keeps to: axes over the data's range, colours fixed per group across
// reports, notes and legend headings only for the groups present, and the lineage's labels apart
// from each other in distinct colours (checked on what the figure draws, through a canvas that
// records it).
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <set>
#include <string>
#include <vector>

#include "draw/canvas.h"
#include "golden/golden_set.h"
#include "report/aggregate.h"
#include "report/curve_svg.h"
#include "report/figure.h"
#include "report/population.h"
#include "report/report_fixtures.h"
#include "report/trial_folders.h"

using namespace erl2d;

namespace {

// Records the texts a figure draws and the colours of its circles.
struct RecordingCanvas final : draw::Canvas {
  struct Text {
    draw::Point at;
    std::string text;
    draw::TextStyle style;
  };
  std::vector<Text> texts;
  std::vector<std::string> circle_fills;
  void line(draw::Point, draw::Point, const draw::Stroke&) override {}
  void polyline(std::span<const draw::Point>, const draw::Stroke&) override {}
  void polygon(std::span<const draw::Point>, const draw::Paint&) override {}
  void rect(double, double, double, double, const draw::Paint&) override {}
  void circle(draw::Point, double, const draw::Paint& p) override {
    if (p.fill) circle_fills.push_back(p.fill->svg());
  }
  void text(draw::Point at, std::string_view t, const draw::TextStyle& s) override { texts.push_back({at, std::string(t), s}); }
  void push_clip(double, double, double, double) override {}
  void pop_clip() override {}
};

RecordingCanvas drawn(const report::Figure& f) {
  RecordingCanvas c;
  f.draw(c);
  return c;
}

using erl2d::test::fixture_trials;

bool has_text(const RecordingCanvas& c, const std::string& t) {
  for (const auto& x : c.texts)
    if (x.text == t) return true;
  return false;
}

}  // namespace

TEST_CASE("data_ticks: the axis spans the data with a small margin, not the next round number", "[report][figure]") {
  const report::Ticks t = report::data_ticks(-1.7, 180.3);  // nice_ticks with snap would start at -50
  CHECK(t.lo > -10);
  CHECK(t.lo < -1.7);
  CHECK(t.hi > 180.3);
  CHECK(t.hi < 190);
  for (const double v : t.values) CHECK((v >= t.lo && v <= t.hi));
  CHECK(t.values.size() >= 3);
}

TEST_CASE("colours: erl and rl-only fixed, other groups by their place among the others", "[report][figure]") {
  const std::vector<std::string> with = {"erl", "rl-only", "grow-limb", "reshape"};
  const std::vector<std::string> without = {"grow-limb", "reshape"};
  CHECK(report::method_colour("erl", report::colour_index(with, 0)).svg() == "#1f77b4");
  CHECK(report::method_colour("rl-only", report::colour_index(with, 1)).svg() == "#d62728");
  // A label keeps its colour whether or not erl and rl-only are in the same report.
  CHECK(report::method_colour("grow-limb", report::colour_index(with, 2)).svg() ==
        report::method_colour("grow-limb", report::colour_index(without, 0)).svg());
  CHECK(report::method_colour("reshape", report::colour_index(with, 3)).svg() ==
        report::method_colour("reshape", report::colour_index(without, 1)).svg());
  CHECK(report::method_colour("grow-limb", 0).svg() != report::method_colour("reshape", 1).svg());
}

TEST_CASE("axis notes and legend headings only for the groups present", "[report][figure]") {
  CHECK(report::generation_label({{"erl", "erl", 2}}) == "Generation");
  CHECK(report::generation_label({{"erl", "erl", 2}, {"rl-only", "rl-only", 2}}).find("rl-only: one block") !=
        std::string::npos);
  CHECK_FALSE(report::any_labelled({{"erl", "erl", 2}, {"rl-only", "rl-only", 2}}));
  CHECK(report::any_labelled({{"grow-limb", "erl", 2}}));

  const report::Summary erl_only = report::aggregate(fixture_trials({test::report_data("run_erl")}));
  const RecordingCanvas fitness = drawn(report::curve_figure(erl_only, report::Quantity::kFitness));
  CHECK(has_text(fitness, "Generation"));
  CHECK(has_text(fitness, "Method (trials)"));
  CHECK(has_text(fitness, "Figure 2.3b: best agent's fitness per generation"));
  const RecordingCanvas both = drawn(report::curve_figure(
      report::aggregate(fixture_trials({test::report_data("run_erl"), test::report_data("run_rl")})),
      report::Quantity::kLastReturn));
  CHECK(has_text(both, "Figure 2.3a: best agent's last-episode return"));
  CHECK_FALSE(has_text(both, "Generation"));  // the rl-only note is there instead
}

TEST_CASE("place_labels: crowded anchors get boxes that never overlap, inside the plot, or none", "[report][figure]") {
  const report::PlotArea area;
  std::vector<draw::Point> anchors;
  std::vector<std::string> texts;
  for (int i = 0; i < 40; ++i) {
    anchors.push_back({area.left + 100 + 3.0 * i, area.top + 200 + (i % 3)});  // nearly on top of each other
    texts.push_back(fmt::format("#{}", 100 + i));
  }
  const auto places = report::place_labels(anchors, texts, 10, area);
  std::vector<report::TextBox> boxes;
  for (std::size_t i = 0; i < places.size(); ++i)
    if (places[i]) boxes.push_back(report::text_box(*places[i], texts[i], 10));
  CHECK(boxes.size() >= 8);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    CHECK(boxes[i].x0 >= area.left);
    CHECK(boxes[i].x1 <= area.right);
    for (std::size_t j = i + 1; j < boxes.size(); ++j) CHECK_FALSE(boxes[i].overlaps(boxes[j]));
  }
}

TEST_CASE("the thesis lineage: distinct colours, and labels that never overlap", "[report][figure][published]") {
  const report::PopulationSummary p =
      report::population_summary(golden::golden_trial_tables(ERL2D_SOURCE_DIR "/golden/thesis"));
  REQUIRE(p.lineage);
  const RecordingCanvas c = drawn(report::lineage_figure(p));
  std::vector<report::TextBox> labels;
  std::set<std::string> label_colours;
  for (const auto& t : c.texts)
    if (!t.text.empty() && t.text[0] == '#' && t.style.size == 10) {
      labels.push_back(report::text_box(t.at, t.text, t.style.size));
      CHECK(label_colours.insert(t.style.colour.svg()).second);  // one colour per labelled ancestor
    }
  CHECK(labels.size() >= 5);
  for (std::size_t i = 0; i < labels.size(); ++i)
    for (std::size_t j = i + 1; j < labels.size(); ++j) {
      INFO(i << " " << j);
      CHECK_FALSE(labels[i].overlaps(labels[j]));
    }
}
