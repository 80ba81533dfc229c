// erl2d replay --strip (a film strip as PNG, PDF or SVG), the gait measures recomputed and
// checked against generations.csv, the bad option combinations, and a replay of a rollout that a
// terminating health rule resets (the frames after a reset, the marks in every picture).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>

#include "raster/cairo_canvas.h"
#include "support/files.h"
#include "support/run_cli.h"

using erl2d::test::fresh_dir;
using erl2d::test::run_cli;
using erl2d::test::run_shell;
using erl2d::test::slurp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

using erl2d::test::count;

namespace {


// Whether python3's XML parser reads the file (true when there is no python3 to ask).
bool parses_as_xml(const fs::path& file) {
  if (run_shell("command -v python3 >/dev/null 2>&1").code != 0) {
    WARN("SKIPPED: no python3: " << file << " not parsed");
    return true;
  }
  const auto r = run_shell("python3 -c 'import sys, xml.etree.ElementTree as E; "
                           "r = E.parse(sys.argv[1]).getroot(); sys.exit(0 if r.tag.endswith(\"svg\") else 1)' '" +
                           file.string() + "' 2>&1");
  INFO(r.output);
  return r.code == 0;
}

// configs/smoke.toml with [env] lines added, its paths made absolute, written to `file`.
void smoke_config_with(const fs::path& file, const std::string& env_lines) {
  std::string text = slurp(ERL2D_SOURCE_DIR "/configs/smoke.toml");
  for (const std::string from : {"\"../morphologies/", "\"../seeds/"}) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), "\"" ERL2D_SOURCE_DIR "/" + from.substr(4));
  }
  const auto env = text.find("[env]\n");
  REQUIRE(env != std::string::npos);
  text.insert(env + 6, env_lines);
  std::ofstream(file, std::ios::binary) << text;
}

}  // namespace

TEST_CASE("erl2d replay --strip draws the episode's frames side by side as PNG, PDF and SVG, with the gait checked",
          "[cli][replay][strip]") {
  const fs::path d = fresh_dir("replay_strip");
  const auto run = run_cli("run configs/smoke.toml --trials 0 --threads 2 --stop-after 2 --out " + (d / "run").string());
  INFO(run.output);
  REQUIRE(run.code == 75);
  const std::string trial = (d / "run" / "trial_00").string();

  // PNG: the size printed is the PNG's (2 pixels per picture pixel), 8 frames by default.
  const auto png = run_cli("replay " + trial + " --generation 1 --strip -o " + (d / "strip.png").string());
  INFO(png.output);
  REQUIRE(png.code == 0);
  CHECK_THAT(png.output, Contains("bit-identical"));
  // The gait, recomputed and checked against generations.csv (version 2: it has the columns).
  CHECK_THAT(png.output, Contains("  gait         torso height ") && Contains(" torso contact ") &&
                             Contains(" upright ") && Contains(" falls ") && Contains(" terminations "));
  CHECK_THAT(png.output, Contains("equal to generations.csv bit for bit (torso_height "));
  std::smatch m;
  REQUIRE(std::regex_search(png.output, m, std::regex(R"(film strip, PNG (\d+)x(\d+), (\d+) frames at t = ([^\n]*) s)")));
  CHECK(m[3].str() == "8");
  // smoke: 200 steps of 1/60 s: 3.33 s, 8 frames at even times.
  CHECK(m[4].str() == "0, 0.48, 0.95, 1.43, 1.9, 2.38, 2.85, 3.33");
  const std::string png_bytes = slurp(d / "strip.png");
  REQUIRE(png_bytes.size() > 10000);
  const erl2d::raster::Size size = erl2d::raster::png_size(png_bytes);
  CHECK(size.width == std::stoi(m[1].str()));
  CHECK(size.height == std::stoi(m[2].str()));
  CHECK(size.width > 2 * size.height);  // a strip: wide, not tall

  // SVG: the same drawing, one time label per frame, well-formed; --frames N sets the count.
  const auto svg = run_cli("replay " + trial + " --generation 1 --strip --frames 5 -o " + (d / "strip.svg").string());
  INFO(svg.output);
  REQUIRE(svg.code == 0);
  CHECK_THAT(svg.output, Contains("5 frames at t = 0, 0.83, 1.67, 2.5, 3.33 s"));
  const std::string text = slurp(d / "strip.svg");
  CHECK(text.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
  CHECK(count(text, ">t = ") == 5);
  CHECK(count(text, ">x = ") == 5);
  CHECK_THAT(text, Contains(">t = 1.67 s<") && Contains(">torso x (m)<") && Contains(">time (s)<"));
  CHECK_THAT(text, Contains("gait: torso height ") && Contains("equal to generations.csv bit for bit"));
  CHECK(count(text, "<animate") == 0);  // a still picture
  CHECK(parses_as_xml(d / "strip.svg"));

  // PDF, with --interval: a frame every second from 0.
  const auto pdf = run_cli("replay " + trial + " --generation 1 --strip --interval 1 -o " + (d / "strip.pdf").string());
  INFO(pdf.output);
  REQUIRE(pdf.code == 0);
  CHECK_THAT(pdf.output, Contains("4 frames at t = 0, 1, 2, 3 s"));
  // --from: a steady-state window, here three panels half a second apart from 1 s.
  const auto window = run_cli("replay " + trial + " --generation 1 --strip --from 1 --interval 0.5 --frames 3 -o " +
                              (d / "window.png").string());
  INFO(window.output);
  REQUIRE(window.code == 0);
  CHECK_THAT(window.output, Contains("3 frames at t = 1, 1.5, 2 s"));
  const std::string pdf_bytes = slurp(d / "strip.pdf");
  CHECK(pdf_bytes.rfind("%PDF-", 0) == 0);
  CHECK(pdf_bytes.size() > 1000);

  // The animated SVG has the gait in its caption too.
  const auto anim = run_cli("replay " + trial + " --generation 1 -o " + (d / "walk.svg").string());
  REQUIRE(anim.code == 0);
  CHECK_THAT(slurp(d / "walk.svg"), Contains("gait: torso height ") && Contains("<animateTransform"));

  // A gait that differs from generations.csv's is a mismatch: exit 1, saying which measure.
  const fs::path csv = d / "run" / "trial_00" / "generations.csv";
  const std::string original = slurp(csv);
  std::string edited = original;
  {
    // The torso_height cell of every row of generation 1: the 12th column.
    std::istringstream in(original);
    std::string line, out;
    for (int n = 0; std::getline(in, line); ++n) {
      if (n > 0 && line.rfind("1,", 0) == 0) {
        std::size_t at = 0;
        for (int c = 0; c < 11; ++c) at = line.find(',', at) + 1;
        line = line.substr(0, at) + "9.5" + line.substr(line.find(',', at));
      }
      out += line + "\n";
    }
    edited = out;
  }
  REQUIRE(edited != original);
  std::ofstream(csv, std::ios::binary) << edited;
  const auto differs = run_cli("replay " + trial + " --generation 1 --strip -o " + (d / "bad.png").string());
  INFO(differs.output);
  CHECK(differs.code == 1);
  CHECK_THAT(differs.output, Contains("DIFFERENT from generations.csv: torso_height ") &&
                                 Contains("(generations.csv 9.5)") && Contains("MISMATCH"));
  std::ofstream(csv, std::ios::binary) << original;
  fs::remove_all(d);
}

TEST_CASE("erl2d replay: a film strip's bad options exit 2 naming the option, before the replay", "[cli][replay][strip]") {
  const fs::path d = fresh_dir("replay_strip_errors");
  const auto run = run_cli("run configs/smoke.toml --trials 0 --threads 2 --stop-after 2 --out " + (d / "run").string());
  REQUIRE(run.code == 75);
  const std::string replay = "replay " + (d / "run" / "trial_00").string() + " --generation 1 ";
  struct Case {
    std::string args, says;
  };
  for (const Case& c : std::initializer_list<Case>{
           {"--strip -o " + (d / "x.webm").string(), "x.webm: --strip writes a picture: .png, .pdf or .svg"},
           {"--strip -o " + (d / "x.mp4").string(), "x.mp4: --strip writes a picture"},
           {"--strip --frames 0 -o " + (d / "x.png").string(), "--frames"},
           {"--strip --frames 51 -o " + (d / "x.png").string(), "--frames"},
           {"--strip --interval 0 -o " + (d / "x.png").string(), "--interval 0: must be a number of seconds > 0"},
           {"--strip --interval=-1 -o " + (d / "x.png").string(), "--interval -1: must be a number of seconds > 0"},
           {"--strip --interval 2 --frames 3 -o " + (d / "x.png").string(),
            "--interval 2 --frames 3: the last panel at 4 s is past the episode's end"},
           {"--strip --interval 0.001 -o " + (d / "x.png").string(), "--interval 0.001: shorter than one step"},
           {"--strip --every 2 -o " + (d / "x.png").string(), "--every: sets the animated SVG's"},
           {"--strip --from 4 -o " + (d / "x.png").string(), "--from 4: at or past the episode's end (3.33 s)"},
           {"--strip --from=-1 -o " + (d / "x.png").string(), "--from -1: must be a number of seconds >= 0"},
           {"--from 1 -o " + (d / "x.svg").string(), "--from: sets a film strip's panels; add --strip"},
           {"--frames 4 -o " + (d / "x.svg").string(), "--frames: sets a film strip's panels; add --strip"},
           {"--interval 1 -o " + (d / "x.svg").string(), "--interval: sets a film strip's panels; add --strip"},
           {"-o " + (d / "x.png").string(), "x.png: a PNG or PDF of the episode is a film strip: add --strip"},
           {"-o " + (d / "x.pdf").string(), "add --strip"},
           {"-o " + (d / "x.webm").string(), "x.webm: replay writes an animated .svg, a video .mp4 or .gif"}}) {
    const auto r = run_cli(replay + c.args);
    INFO(c.args << "\n" << r.output);
    CHECK(r.code == 2);
    CHECK_THAT(r.output, Contains(c.says));
    CHECK_THAT(r.output, !Contains("replayed generation"));  // refused before the replay
  }
  for (const char* name : {"x.webm", "x.mp4", "x.png", "x.svg", "x.pdf"}) CHECK_FALSE(fs::exists(d / name));
  // render draws SVG only: another ending is refused, not written as SVG under that name.
  for (const std::string& args : {"render morphologies/antwalker.xml -o " + (d / "body.png").string(),
                                  "render " + (d / "run" / "trial_00").string() + " --generation 1 -o " +
                                      (d / "sheet.png").string()}) {
    const auto r = run_cli(args);
    INFO(args << "\n" << r.output);
    CHECK(r.code == 2);
    CHECK_THAT(r.output, Contains(".png: render writes SVG"));
  }
  CHECK_FALSE(fs::exists(d / "body.png"));
  CHECK_FALSE(fs::exists(d / "sheet.png"));
  fs::remove_all(d);
}

TEST_CASE("erl2d replay of a rollout a terminating health rule resets: frames restart, every picture marks the reset",
          "[cli][replay][strip][health]") {
  const fs::path d = fresh_dir("replay_health");
  smoke_config_with(d / "falls.toml", "terminate_when_unhealthy = true\nhealthy_angle_range = [-0.3, 0.3]\n");
  const auto run = run_cli("run " + (d / "falls.toml").string() + " --trials 0 --threads 2 --out " + (d / "run").string());
  INFO(run.output);
  REQUIRE(run.code == 0);
  const std::string trial = (d / "run" / "trial_00").string();
  // Every frame (--every 1): more than episode_steps + 1 of them, with the terminal poses and restarts.
  const auto anim = run_cli("replay " + trial + " --generation 2 --every 1 -o " + (d / "walk.svg").string());
  INFO(anim.output);
  REQUIRE(anim.code == 0);
  CHECK_THAT(anim.output, Contains("bit-identical"));
  CHECK_THAT(anim.output, Contains("equal to generations.csv bit for bit (torso_height "));
  std::smatch m;
  REQUIRE(std::regex_search(anim.output, m, std::regex(R"(terminations (\d+)\n)")));
  const int terminations = std::stoi(m[1].str());
  REQUIRE(terminations > 0);  // the AntWalker tilts past 0.3 rad: this config must terminate
  REQUIRE(std::regex_search(anim.output, m, std::regex(R"(\((\d+) frames\))")));
  CHECK(std::stoi(m[1].str()) > 201);
  CHECK_THAT(anim.output, Contains("  resets       the rollout of 200 steps held ") &&
                              Contains("the health rule ended " + std::to_string(terminations)));
  REQUIRE(std::regex_search(anim.output, m, std::regex(R"(held (\d+) environment episode)")));
  const int episodes = std::stoi(m[1].str());
  CHECK(episodes >= terminations);
  const int resets = episodes - 1;
  const std::string svg = slurp(d / "walk.svg");
  // The time bar: a mark per reset, labelled where the labels do not overlap.
  CHECK(count(svg, "stroke=\"#c33\" stroke-width=\"2\"/>") == static_cast<std::size_t>(resets));
  CHECK(count(svg, ">reset</text>") <= static_cast<std::size_t>(resets));
  if (resets > 0) {
    CHECK(count(svg, ">reset</text>") >= 1);
    // Frames off the `every` grid: every animation is timed by its frames' steps.
    CHECK(count(svg, "keyTimes=\"0.00000;") == count(svg, "<animateTransform"));
  }
  CHECK(count(svg, "reset after a fall (the health rule ended episode ") == static_cast<std::size_t>(resets));
  CHECK(count(svg, "stroke-dasharray=\"3,3\"/>") == static_cast<std::size_t>(episodes));  // the path, broken at resets
  CHECK(parses_as_xml(d / "walk.svg"));

  // The strip: PNG and SVG, every reset on the x-t plot, panels after a reset labelled.
  const auto strip = run_cli("replay " + trial + " --generation 2 --strip --frames 12 -o " + (d / "strip.svg").string());
  INFO(strip.output);
  REQUIRE(strip.code == 0);
  CHECK_THAT(strip.output, Contains("12 frames at t = 0, "));
  const std::string text = slurp(d / "strip.svg");
  CHECK(count(text, ">t = ") == 12);
  // Every reset its dashed line on the plot; labels where they do not overlap (at least the first).
  CHECK(count(text, "stroke-dasharray=\"5.00,3.00\"") == static_cast<std::size_t>(resets));
  CHECK(count(text, ">reset after fall<") <= static_cast<std::size_t>(resets));
  if (resets > 0) CHECK(count(text, ">reset after fall<") >= 1);
  if (resets > 0) CHECK_THAT(text, Contains(">after reset 1<"));
  CHECK(parses_as_xml(d / "strip.svg"));
  const auto png = run_cli("replay " + trial + " --generation 2 --strip --frames 12 -o " + (d / "strip.png").string());
  REQUIRE(png.code == 0);
  REQUIRE(std::regex_search(png.output, m, std::regex(R"(PNG (\d+)x(\d+))")));
  const erl2d::raster::Size size = erl2d::raster::png_size(slurp(d / "strip.png"));
  CHECK(size.width == std::stoi(m[1].str()));
  CHECK(size.height == std::stoi(m[2].str()));
  // The video keeps the simulated clock: one frame per 4 steps, 200 / 4 + 1 of them, resets or not.
  const auto video = run_cli("replay " + trial + " --generation 2 --every 4 -o " + (d / "walk.gif").string());
  INFO(video.output);
  if (video.code == 2 && video.output.find("needs ffmpeg") != std::string::npos) {
    WARN("SKIPPED: ffmpeg not installed: the video's frame count not checked");
  } else {
    REQUIRE(video.code == 0);
    CHECK_THAT(video.output, Contains(", 51 frames at 15.00 fps"));
  }
  fs::remove_all(d);
}
