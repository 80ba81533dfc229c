// Pictures from one drawing code: report's figures as SVG, PNG and PDF; replay's episode as MP4 or GIF.
#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>

#include "raster/cairo_canvas.h"
#include "support/files.h"
#include "support/run_cli.h"
#include "support/skip.h"

using erl2d::test::fresh_dir;
using erl2d::test::run_cli;
using erl2d::test::run_shell;
using erl2d::test::slurp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

bool have(const char* tool) { return run_shell(std::string("command -v ") + tool + " >/dev/null 2>&1").code == 0; }

bool leftovers(const fs::path& d) {
  for (const auto& e : fs::directory_iterator(d)) {
    const std::string n = e.path().filename().string();
    if (n.ends_with(".tmp") || n.ends_with(".part")) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("erl2d report writes every figure as SVG, PNG (2x) and PDF, with the new population figures",
          "[report][cli][pictures]") {
  const fs::path out = fresh_dir("report_pictures");
  const auto r = run_cli("report tests/data/report/run_erl tests/data/report/run_rl -o " + out.string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.output, Contains("wrote 13 pictures: "));
  for (const char* name : {"report_return", "report_fitness", "report_population", "report_body_size", "report_lineage"}) {
    INFO(name);
    const std::string svg = slurp(out / (std::string(name) + ".svg"));
    CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"900\" height=\"540\"", 0) == 0);
    const std::string png = slurp(out / (std::string(name) + ".png"));
    REQUIRE(png.size() > 10000);  // a drawing, not a blank page
    const erl2d::raster::Size s = erl2d::raster::png_size(png);
    CHECK(s.width == 1800);
    CHECK(s.height == 1080);
    const std::string pdf = slurp(out / (std::string(name) + ".pdf"));
    CHECK(pdf.size() > 1000);
    CHECK(pdf.rfind("%PDF-", 0) == 0);
    CHECK_THAT(pdf, Contains("/MediaBox [ 0 0 900 540 ]"));
  }
  CHECK_FALSE(leftovers(out));
  fs::remove_all(out);
}

TEST_CASE("erl2d replay -o walk.mp4 / walk.gif renders the episode's frames and encodes them with ffmpeg",
          "[cli][replay][video]") {
  const fs::path d = fresh_dir("replay_video");
  const auto run = run_cli("run configs/smoke.toml --trials 0 --threads 2 --stop-after 2 --out " + (d / "run").string());
  INFO(run.output);
  REQUIRE(run.code == 75);
  const std::string trial = (d / "run" / "trial_00").string();

  // No ffmpeg: exit 2 before the replay, naming the option and what to install; nothing written.
  const auto missing = run_cli("replay " + trial + " --generation 1 -o " + (d / "walk.mp4").string(),
                               "ERL2D_FFMPEG=/nonexistent/ffmpeg");
  CHECK(missing.code == 2);
  CHECK_THAT(missing.output, Contains("walk.mp4: a video needs ffmpeg") && Contains("apt-get install ffmpeg"));
  CHECK_FALSE(fs::exists(d / "walk.mp4"));
  // An ffmpeg that fails: exit 1, nothing written, no temporary left.
  const auto failing = run_cli("replay " + trial + " --generation 1 -o " + (d / "walk.mp4").string(), "ERL2D_FFMPEG=false");
  CHECK(failing.code == 1);
  CHECK_THAT(failing.output, Contains("exited 1"));
  CHECK_FALSE(fs::exists(d / "walk.mp4"));
  CHECK_FALSE(leftovers(d));

  if (!have("ffmpeg")) ERL2D_SKIP("ffmpeg not installed (apt-get install ffmpeg): no video encoded");
  for (const char* name : {"walk.mp4", "walk.gif"}) {
    const fs::path video = d / name;
    const auto r = run_cli("replay " + trial + " --generation 1 --every 8 -o " + video.string());
    INFO(r.output);
    REQUIRE(r.code == 0);
    CHECK_THAT(r.output, Contains("bit-identical"));
    std::smatch m;
    const std::regex what(R"(video, (\d+)x(\d+), (\d+) frames at)");
    REQUIRE(std::regex_search(r.output, m, what));
    REQUIRE(fs::exists(video));
    CHECK(fs::file_size(video) > 1000);
    if (!have("ffprobe")) {
      WARN("SKIPPED: ffprobe not installed: the size and frame count of " << name << " not checked");
      continue;
    }
    const auto p = run_shell("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                             "stream=width,height,nb_read_frames -of csv=p=0:s=x '" + video.string() + "' 2>&1");
    INFO(p.output);
    CHECK(p.output.rfind(m[1].str() + "x" + m[2].str() + "x" + m[3].str(), 0) == 0);
  }
  CHECK_FALSE(leftovers(d));
  fs::remove_all(d);
}
