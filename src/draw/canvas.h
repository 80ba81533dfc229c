#pragma once
// The one drawing interface of erl2d's pictures: what a figure or a frame is drawn with, written
// once and rendered by any backend (draw::SvgCanvas here; raster::CairoCanvas for PNG, PDF and
// video frames). Coordinates are picture pixels, y down, origin top left. Drawing only: nothing
// drawn feeds back into a run.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace erl2d::draw {

struct Colour {
  std::uint8_t r = 0, g = 0, b = 0;
  double alpha = 1;  // 0 transparent .. 1 opaque
  // "#rrggbb" or "#rgb"; InputError on anything else (figure code passes literals).
  static Colour hex(std::string_view text, double alpha = 1);
  std::string svg() const;  // "#rrggbb" (alpha goes in an *-opacity attribute)
};

struct Point {
  double x = 0, y = 0;
};

struct Stroke {
  Colour colour;
  double width = 1;
  std::vector<double> dash;  // on, off, ... lengths in pixels; empty = solid
  bool round_join = false;
  Stroke(Colour c = {}, double w = 1, std::vector<double> d = {}, bool round = false)
      : colour(c), width(w), dash(std::move(d)), round_join(round) {}
};

// How a closed shape is painted: a fill, an outline, or both.
struct Paint {
  std::optional<Colour> fill;
  std::optional<Stroke> stroke;
};

enum class Anchor { kStart, kMiddle, kEnd };

struct TextStyle {
  double size = 12;  // font size, px
  bool bold = false;
  Anchor anchor = Anchor::kStart;  // where the point is on the baseline
  Colour colour;
  double rotate = 0;  // degrees clockwise about the point (-90: reads upwards)
};

class Canvas {
 public:
  virtual ~Canvas() = default;
  virtual void line(Point a, Point b, const Stroke& s) = 0;
  virtual void polyline(std::span<const Point> points, const Stroke& s) = 0;
  virtual void polygon(std::span<const Point> points, const Paint& p) = 0;
  virtual void rect(double x, double y, double w, double h, const Paint& p) = 0;
  virtual void circle(Point centre, double radius, const Paint& p) = 0;
  virtual void text(Point at, std::string_view utf8, const TextStyle& t) = 0;
  // Everything drawn until the matching pop_clip is cut to the rectangle (nestable).
  virtual void push_clip(double x, double y, double w, double h) = 0;
  virtual void pop_clip() = 0;
};

// The font every backend asks for (DejaVu Sans: Debian's fonts-dejavu-core; browsers fall back).
inline constexpr const char* kFontFamily = "DejaVu Sans, Arial, sans-serif";

}  // namespace erl2d::draw
