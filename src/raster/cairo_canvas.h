#pragma once
// The Cairo backend of draw::Canvas (Debian libcairo2-dev): the same drawing code as the SVGs,
// rendered to PNG, PDF or raw frames for a video. The only user of Cairo; drawing only, on no
// simulated or trained path.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "draw/canvas.h"

namespace erl2d::raster {

using Drawing = std::function<void(draw::Canvas&)>;

// A PNG file's bytes: the drawing on a width x height canvas, rendered at `scale` pixels per
// canvas pixel (the image is round(width * scale) x round(height * scale)), on white.
std::string render_png(double width, double height, const Drawing& drawing, double scale = 1);
// A one-page PDF file's bytes, the page width x height points (1 canvas pixel = 1 pt).
std::string render_pdf(double width, double height, const Drawing& drawing);

// Width and height of a PNG from its header; RuntimeError when `png` is not one.
struct Size {
  int width = 0, height = 0;
};
Size png_size(const std::string& png);

// Frames of a video, drawn one after another on one width x height image (both >= 1).
class FrameCanvas {
 public:
  FrameCanvas(int width, int height);
  ~FrameCanvas();
  FrameCanvas(const FrameCanvas&) = delete;
  FrameCanvas& operator=(const FrameCanvas&) = delete;
  // Clears to white, draws, and returns the pixels: width * height * 4 bytes, row after row,
  // each pixel B, G, R, A (ffmpeg's "bgra"; opaque, so premultiplication changes nothing).
  const std::vector<std::uint8_t>& render(const Drawing& drawing);
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  void* surface_;  // cairo_surface_t*
  std::vector<std::uint8_t> pixels_;
};

}  // namespace erl2d::raster
