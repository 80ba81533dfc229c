// The pictures: the baseline at rest has a shape per link, a dot per hinge and a label per
// motor; the same body gives the same bytes twice; a pose moves it; a contact sheet holds
// every caption and frames the highlighted cell.
#include <catch2/catch.hpp>

#include "support/files.h"

#include <string>

#include "morph/mjcf_reader.h"
#include "sim/model.h"
#include "sim/world.h"
#include "viz/body_svg.h"
#include "viz/contact_sheet.h"

using namespace erl2d;

using erl2d::test::count;

namespace {

sim::Model baseline() {
  const morph::Morphology m = morph::read_morphology(ERL2D_SOURCE_DIR "/morphologies/antwalker.xml", {});
  return sim::compile(m, sim::SimParams{});
}


}  // namespace

TEST_CASE("render_rest_svg: the baseline's links, hinges and motors, the same bytes every time", "[viz]") {
  const sim::Model model = baseline();
  viz::SvgOptions options;
  options.title = "baseline";
  const std::string svg = viz::render_rest_svg(model, options);
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK(svg.find("baseline") != std::string::npos);
  for (const sim::LinkModel& link : model.links) {  // each link a group titled with its name
    INFO(link.name);
    CHECK(svg.find("<title>link " + link.name + "</title>") != std::string::npos);
  }
  CHECK(count(svg, "<title>link ") == model.links.size());
  CHECK(count(svg, "r=\"6\" fill=\"#fff\"") == model.joints.size());  // a dot per hinge
  CHECK(count(svg, ", max 150 N m)") == model.motors.size());          // the legend: each motor's torque
  CHECK(model.motors.size() == 8);
  CHECK(viz::render_rest_svg(model, options) == svg);
  options.labels = false;
  const std::string bare = viz::render_rest_svg(model, options);
  CHECK(count(bare, ", max 150 N m)") == 0);
  CHECK(count(bare, "<title>link ") == model.links.size());
}

TEST_CASE("render_pose_svg draws the pose a world is in", "[viz]") {
  const sim::Model model = baseline();
  sim::World world(model);
  std::vector<sim::LinkState> rest;
  for (int i = 0; i < static_cast<int>(model.links.size()); ++i) rest.push_back(world.link_state(i));
  const std::string at_start = viz::render_pose_svg(model, rest, {});
  for (int k = 0; k < 120; ++k) world.step();  // two seconds of falling and settling, motors off
  std::vector<sim::LinkState> later;
  for (int i = 0; i < static_cast<int>(model.links.size()); ++i) later.push_back(world.link_state(i));
  CHECK(viz::render_pose_svg(model, later, {}) != at_start);
}

TEST_CASE("render_contact_sheet: every caption, the highlighted cell framed", "[viz]") {
  const sim::Model model = baseline();
  const viz::SheetCell cells[] = {{&model, {"individual 3", "fitness 1.5"}, false},
                                  {&model, {"individual 7", "fitness 2.5"}, true}};
  const std::string sheet = viz::render_contact_sheet(cells, "generation 4", 2);
  CHECK(sheet.find("generation 4") != std::string::npos);
  for (const char* caption : {"individual 3", "fitness 1.5", "individual 7", "fitness 2.5"}) {
    INFO(caption);
    CHECK(sheet.find(caption) != std::string::npos);
  }
  const viz::SheetCell plain[] = {{&model, {"individual 3"}, false}, {&model, {"individual 7"}, false}};
  CHECK(viz::render_contact_sheet(plain, "generation 4", 2) != sheet);  // the frame is the difference
}
