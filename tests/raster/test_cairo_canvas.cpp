// raster: the Cairo backend (PNG, PDF, frames) and videos through ffmpeg.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "raster/cairo_canvas.h"
#include "raster/video.h"
#include "support/files.h"
#include "support/run_cli.h"
#include "support/skip.h"

using namespace erl2d;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

void draw_sample(draw::Canvas& c) {
  c.rect(10, 10, 80, 40, {.fill = draw::Colour::hex("#1f77b4"), .stroke = {}});
  const draw::Point pts[] = {{0, 0}, {50, 50}, {100, 0}};
  c.polyline(pts, {draw::Colour::hex("#d62728"), 3, {4, 2}});
  c.circle({50, 30}, 8, {.fill = draw::Colour::hex("#ffffff"), .stroke = draw::Stroke{draw::Colour{}, 2}});
  c.push_clip(0, 0, 60, 60);
  c.text({50, 45}, "erl ± 1 std", {.size = 12, .anchor = draw::Anchor::kMiddle, .colour = {}});
  c.pop_clip();
}

// "WxH frames" of a video, from ffprobe; empty when ffprobe is absent.
std::string probe(const fs::path& video) {
  if (test::run_shell("command -v ffprobe >/dev/null 2>&1").code != 0) return "";
  return test::run_shell("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                         "stream=width,height,nb_read_frames -of csv=p=0:s=x '" + video.string() + "' 2>&1")
      .output;
}

class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) { setenv(name, value, 1); }
  ~ScopedEnv() { unsetenv(name_); }

 private:
  const char* name_;
};

}  // namespace

TEST_CASE("render_png: a PNG of the drawing at the asked scale, png_size reads its header", "[raster]") {
  const std::string png = raster::render_png(100, 60, draw_sample, 2);
  CHECK(png.size() > 500);
  const raster::Size s = raster::png_size(png);
  CHECK(s.width == 200);
  CHECK(s.height == 120);
  CHECK(raster::png_size(raster::render_png(100, 60, draw_sample)).width == 100);
  CHECK(raster::render_png(100, 60, draw_sample, 2) == png);  // the same drawing, the same bytes
  CHECK_THROWS_AS(raster::png_size("%PDF-1.5 not a png at all"), RuntimeError);
}

TEST_CASE("render_pdf: a one-page PDF of the drawing's size in points", "[raster]") {
  const std::string pdf = raster::render_pdf(900, 540, draw_sample);
  REQUIRE(pdf.size() > 500);
  CHECK(pdf.rfind("%PDF-", 0) == 0);
  CHECK_THAT(pdf, Contains("/MediaBox [ 0 0 900 540 ]"));
  CHECK_THAT(pdf, Contains("%%EOF"));
}

TEST_CASE("FrameCanvas: BGRA pixels, white where nothing is drawn", "[raster]") {
  raster::FrameCanvas f(64, 32);
  const std::vector<std::uint8_t>& px = f.render([](draw::Canvas& c) {
    c.rect(0, 0, 10, 10, {.fill = draw::Colour::hex("#ff0000"), .stroke = {}});
  });
  REQUIRE(px.size() == 64u * 32 * 4);
  CHECK((px[0] == 0 && px[1] == 0 && px[2] == 255 && px[3] == 255));  // B G R A of red
  const std::size_t far = (31 * 64 + 63) * 4;
  CHECK((px[far] == 255 && px[far + 1] == 255 && px[far + 2] == 255 && px[far + 3] == 255));
}

TEST_CASE("encode_video: MP4 and GIF through ffmpeg, the size and frame count asked, no temporary left",
          "[raster][video]") {
  if (raster::find_ffmpeg().empty()) ERL2D_SKIP("ffmpeg not installed (apt-get install ffmpeg)");
  const fs::path d = test::fresh_dir("raster_video");
  raster::FrameCanvas canvas(96, 64);
  auto frame = [&](int i) -> std::span<const std::uint8_t> {
    return canvas.render([i](draw::Canvas& c) {
      c.circle({10.0 + 4 * i, 32}, 8, {.fill = draw::Colour::hex("#1f77b4"), .stroke = {}});
    });
  };
  for (const char* name : {"clip.mp4", "clip.gif"}) {
    raster::VideoFormat format{};
    REQUIRE(raster::video_format_of(name, format));
    raster::encode_video({(d / name).string(), format, 96, 64, 15}, 20, frame);
    REQUIRE(fs::exists(d / name));
    CHECK(fs::file_size(d / name) > 0);
    const std::string p = probe(d / name);
    if (p.empty()) {
      WARN("SKIPPED: ffprobe not installed: size and frame count of " << name << " not checked");
    } else {
      INFO(p);
      CHECK(p.rfind("96x64x20", 0) == 0);
    }
  }
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(d)) files += e.is_regular_file() ? 1 : 0;
  CHECK(files == 2);  // the two videos, no .part left
  raster::VideoFormat f{};
  CHECK_FALSE(raster::video_format_of("walk.svg", f));
  CHECK(raster::video_format_of("WALK.MP4", f));
  fs::remove_all(d);
}

TEST_CASE("encode_video: no ffmpeg is an InputError saying what to install, a failing one a RuntimeError",
          "[raster][video]") {
  const fs::path d = test::fresh_dir("raster_video_errors");
  raster::FrameCanvas canvas(16, 16);
  auto frame = [&](int) -> std::span<const std::uint8_t> { return canvas.render([](draw::Canvas&) {}); };
  const std::string out = (d / "x.mp4").string();
  {
    ScopedEnv env("ERL2D_FFMPEG", "/nonexistent/ffmpeg");
    CHECK(raster::find_ffmpeg().empty());
    CHECK_THROWS_WITH(raster::encode_video({out, raster::VideoFormat::kMp4, 16, 16, 10}, 3, frame),
                      Contains("-o " + out + ": a video needs ffmpeg") && Contains("apt-get install ffmpeg"));
    CHECK_THROWS_AS(raster::encode_video({out, raster::VideoFormat::kMp4, 16, 16, 10}, 3, frame), InputError);
  }
  {
    ScopedEnv env("ERL2D_FFMPEG", "false");  // found in PATH, exits 1 at once
    CHECK_THROWS_AS(raster::encode_video({out, raster::VideoFormat::kMp4, 16, 16, 10}, 50, frame), RuntimeError);
    CHECK_THROWS_WITH(raster::encode_video({out, raster::VideoFormat::kMp4, 16, 16, 10}, 50, frame),
                      Contains(out) && Contains("exited 1"));
  }
  CHECK(fs::is_empty(d));  // neither a video nor a temporary
  fs::remove_all(d);
}
