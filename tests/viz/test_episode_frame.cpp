// An episode's video frames as drawing code: every frame the same even size, a shape per link,
// the camera on the torso, the time bar filling up.
#include <catch2/catch.hpp>

#include <string>

#include "draw/svg_canvas.h"
#include "morph/mjcf_reader.h"
#include "sim/model.h"
#include "sim/world.h"
#include "viz/episode_frame.h"

using namespace erl2d;
using Catch::Matchers::Contains;

TEST_CASE("draw_episode_frame: even frame size, the body at each pose, the elapsed time", "[viz]") {
  const morph::Morphology morph = morph::read_morphology(ERL2D_SOURCE_DIR "/morphologies/antwalker.xml", {});
  const sim::Model model = sim::compile(morph, sim::SimParams{});
  sim::World world(model);
  std::vector<std::vector<sim::LinkState>> frames;
  std::vector<int> steps;
  for (int k = 0; k <= 60; ++k) {
    if (k % 20 == 0) {
      frames.emplace_back();
      for (int i = 0; i < static_cast<int>(model.links.size()); ++i) frames.back().push_back(world.link_state(i));
      steps.push_back(k);
    }
    world.step();
  }
  viz::EpisodeSvgOptions o;
  o.width = 641;  // rounded up to even
  o.caption = {"caption line", "second"};
  const viz::FrameSize size = viz::episode_frame_size(model, frames, o);
  CHECK(size.width == 642);
  CHECK(size.height % 2 == 0);
  CHECK(size.height > 200);
  std::vector<std::string> svgs;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    draw::SvgCanvas c(size.width, size.height);
    viz::draw_episode_frame(c, model, frames, steps, i, o);
    svgs.push_back(c.finish());
  }
  CHECK_THAT(svgs[0], Contains(">caption line</text>") && Contains("0.0 / 1.0 s, step 0"));
  CHECK_THAT(svgs[3], Contains("1.0 / 1.0 s, step 60"));
  CHECK(svgs[1] != svgs[0]);  // the body fell
  std::size_t shapes = 0;
  for (const auto& l : model.links) shapes += l.shapes.size();
  std::size_t drawn = 0;
  for (std::size_t at = svgs[0].find("fill-opacity=\"0.900\""); at != std::string::npos;
       at = svgs[0].find("fill-opacity=\"0.900\"", at + 1))
    ++drawn;
  CHECK(drawn == shapes);
}
