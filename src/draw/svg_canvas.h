#pragma once
// The SVG backend of draw::Canvas: a self-contained SVG document (white background, one <title>),
// numbers at fixed precision, so the same drawing gives the same bytes.
#include <string>

#include "draw/canvas.h"

namespace erl2d::draw {

class SvgCanvas final : public Canvas {
 public:
  // width x height pixels; `title` becomes the document's <title> (empty: none).
  SvgCanvas(double width, double height, const std::string& title = "");
  void line(Point a, Point b, const Stroke& s) override;
  void polyline(std::span<const Point> points, const Stroke& s) override;
  void polygon(std::span<const Point> points, const Paint& p) override;
  void rect(double x, double y, double w, double h, const Paint& p) override;
  void circle(Point centre, double radius, const Paint& p) override;
  void text(Point at, std::string_view utf8, const TextStyle& t) override;
  void push_clip(double x, double y, double w, double h) override;
  void pop_clip() override;
  // The document so far, closed (open clips are closed too).
  std::string finish() const;

 private:
  std::string body_;
  int clips_ = 0;        // clip paths defined (their ids)
  int open_clips_ = 0;   // groups still open
};

}  // namespace erl2d::draw
