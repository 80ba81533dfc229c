// The film strip of an episode (erl2d replay --strip) as drawing code, and the marks of the
// environment's resets in the animated SVG and the video frames.
#include <catch2/catch.hpp>

#include "support/files.h"

#include <string>

#include "draw/svg_canvas.h"
#include "morph/mjcf_reader.h"
#include "sim/model.h"
#include "sim/world.h"
#include "viz/episode_frame.h"
#include "viz/episode_strip.h"
#include "viz/episode_svg.h"

using namespace erl2d;
using Catch::Matchers::Contains;

using erl2d::test::count;

namespace {


// The baseline falling from rest for 120 steps, a frame every 10, and (with a reset) the rest
// pose again after step 60, as a rollout the env reset: steps keep counting.
struct Episode {
  sim::Model model;
  std::vector<std::vector<sim::LinkState>> frames;
  std::vector<int> steps;
};

Episode falling(bool reset) {
  const morph::Morphology morph = morph::read_morphology(ERL2D_SOURCE_DIR "/morphologies/antwalker.xml", {});
  Episode e{sim::compile(morph, sim::SimParams{}), {}, {}};
  auto world = std::make_unique<sim::World>(e.model);
  for (int k = 0; k <= 120; ++k) {
    if (reset && k == 61) world = std::make_unique<sim::World>(e.model);
    if (k % 10 == 0 || (reset && k == 61)) {
      e.frames.emplace_back();
      for (int i = 0; i < static_cast<int>(e.model.links.size()); ++i) e.frames.back().push_back(world->link_state(i));
      e.steps.push_back(k);
    }
    world->step();
  }
  return e;
}

}  // namespace

TEST_CASE("strip_seconds and strip_frames: the panels' times and frames", "[viz][strip]") {
  CHECK(viz::strip_seconds(0) == "0");
  CHECK(viz::strip_seconds(1.5) == "1.5");
  CHECK(viz::strip_seconds(2) == "2");
  CHECK(viz::strip_seconds(200.0 / 60 / 7 * 1) == "0.48");
  CHECK(viz::strip_seconds(-0.001) == "0");
  const std::vector<int> steps{0, 4, 8, 12, 12, 16};
  CHECK(viz::strip_frames(steps, std::vector<int>{0, 8, 9, 12, 16, 99}) == std::vector<std::size_t>{0, 2, 3, 3, 5, 5});
}

TEST_CASE("draw_episode_strip: one panel per frame on one scale, times, torso x, the x-t plot", "[viz][strip]") {
  const Episode e = falling(false);
  viz::StripOptions o;
  o.caption = {"strip caption", "gait line"};
  const std::vector<std::size_t> four{0, 4, 8, 12}, two{0, 12};
  const viz::StripSize s4 = viz::episode_strip_size(e.model, e.frames, four, o);
  const viz::StripSize s2 = viz::episode_strip_size(e.model, e.frames, two, o);
  CHECK(s4.width > s2.width);
  CHECK(s4.height == s2.height);  // one vertical range, whatever the count
  CHECK(s4.width > 1.5 * s4.height);
  draw::SvgCanvas c(s4.width, s4.height);
  viz::draw_episode_strip(c, e.model, e.frames, e.steps, four, o);
  const std::string svg = c.finish();
  CHECK(count(svg, ">t = ") == 4);
  CHECK(count(svg, ">x = ") == 4);
  CHECK_THAT(svg, Contains(">t = 0 s<") && Contains(">t = 0.67 s<") && Contains(">t = 2 s<"));
  CHECK_THAT(svg, Contains(">strip caption</text>") && Contains(">torso x (m)<") && Contains(">time (s)<"));
  CHECK(count(svg, "reset") == 0);
  std::size_t shapes = 0;
  for (const auto& l : e.model.links) shapes += l.shapes.size();
  CHECK(count(svg, "fill-opacity=\"0.900\"") == 4 * shapes);  // the body in every panel
  // A doubled scale doubles the panels' width.
  viz::StripOptions big = o;
  big.pixels_per_metre = 2 * o.pixels_per_metre;
  big.caption.clear();
  const viz::StripSize sb = viz::episode_strip_size(e.model, e.frames, two, big);
  viz::StripOptions small = big;
  small.pixels_per_metre = o.pixels_per_metre;
  const viz::StripSize ss = viz::episode_strip_size(e.model, e.frames, two, small);
  CHECK((sb.width - 24 - 8) == Approx(2 * (ss.width - 24 - 8)).margin(2));
}

TEST_CASE("a reset inside the rollout: the strip, the animated SVG and the video frames mark it", "[viz][strip][health]") {
  const Episode plain = falling(false), e = falling(true);
  REQUIRE(e.frames.size() == plain.frames.size() + 1);
  const std::size_t reset = 7;  // the frame after step 60's: the rest pose at step 61
  REQUIRE(e.steps[reset] == 61);
  viz::StripOptions o;
  o.resets = {reset};
  o.terminals = {reset - 1};
  const std::vector<std::size_t> picks{0, reset - 1, reset, e.frames.size() - 1};
  draw::SvgCanvas c(viz::episode_strip_size(e.model, e.frames, picks, o).width,
                    viz::episode_strip_size(e.model, e.frames, picks, o).height);
  viz::draw_episode_strip(c, e.model, e.frames, e.steps, picks, o);
  const std::string strip = c.finish();
  CHECK(count(strip, ">reset after fall<") == 1);
  CHECK(count(strip, ">fell: episode ends<") == 1);
  CHECK(count(strip, ">after reset 1<") == 2);  // the restart and the last frame
  // The restart is the start pose again.
  CHECK(e.frames[reset][0].x == e.frames[0][0].x);
  CHECK(e.frames[reset][0].y == e.frames[0][0].y);

  // The animated SVG: no reset, nothing new; with one, a broken path, a mark, the episode's label.
  viz::EpisodeSvgOptions so;
  const std::string before = viz::render_episode_svg(plain.model, plain.frames, plain.steps, so);
  CHECK(count(before, "reset") == 0);
  CHECK(count(before, "stroke-dasharray=\"3,3\"/>") == 1);
  so.resets = {reset};
  so.final_x = e.frames[reset - 1][0].x;
  const std::string after = viz::render_episode_svg(e.model, e.frames, e.steps, so);
  CHECK(count(after, "stroke-dasharray=\"3,3\"/>") == 2);
  CHECK(count(after, ">reset</text>") == 1);
  CHECK_THAT(after, Contains("episode 2 of 2: reset after a fall (the health rule ended episode 1)") &&
                        Contains("calcMode=\"discrete\""));
  CHECK(viz::episode_of_frame(so.resets, reset - 1) == 0);
  CHECK(viz::episode_of_frame(so.resets, reset) == 1);

  // The video frames: the label from the reset on, the mark on the bar in every frame.
  const viz::FrameSize size = viz::episode_frame_size(e.model, e.frames, so);
  std::vector<std::string> frames;
  for (const std::size_t i : {reset - 1, reset}) {
    draw::SvgCanvas f(size.width, size.height);
    viz::draw_episode_frame(f, e.model, e.frames, e.steps, i, so);
    frames.push_back(f.finish());
  }
  CHECK(count(frames[0], "reset after a fall") == 0);
  CHECK(count(frames[1], "reset after a fall") == 1);
  CHECK(count(frames[0], ">reset</text>") == 1);
  CHECK_THAT(frames[1], Contains("1.0 / 2.0 s, step 61"));
}
