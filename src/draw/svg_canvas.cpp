#include "draw/svg_canvas.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/xml_text.h"

namespace erl2d::draw {
namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string points_text(std::span<const Point> points) {
  std::string out;
  for (const Point& p : points) out += fmt::format("{}{:.2f},{:.2f}", out.empty() ? "" : " ", p.x, p.y);
  return out;
}

std::string stroke_attributes(const Stroke& s) {
  std::string out = fmt::format(" stroke=\"{}\" stroke-width=\"{:.2f}\"", s.colour.svg(), s.width);
  if (s.colour.alpha < 1) out += fmt::format(" stroke-opacity=\"{:.3f}\"", s.colour.alpha);
  if (!s.dash.empty()) {
    std::string d;
    for (const double v : s.dash) d += fmt::format("{}{:.2f}", d.empty() ? "" : ",", v);
    out += fmt::format(" stroke-dasharray=\"{}\"", d);
  }
  if (s.round_join) out += " stroke-linejoin=\"round\"";
  return out;
}

std::string paint_attributes(const Paint& p) {
  std::string out;
  if (p.fill) {
    out += fmt::format(" fill=\"{}\"", p.fill->svg());
    if (p.fill->alpha < 1) out += fmt::format(" fill-opacity=\"{:.3f}\"", p.fill->alpha);
  } else {
    out += " fill=\"none\"";
  }
  out += p.stroke ? stroke_attributes(*p.stroke) : std::string(" stroke=\"none\"");
  return out;
}

}  // namespace

Colour Colour::hex(std::string_view t, double alpha) {
  const bool short_form = t.size() == 4;
  if ((t.size() != 7 && !short_form) || t[0] != '#') throw InputError(fmt::format("colour '{}': not #rrggbb", t));
  int v[6];
  for (std::size_t i = 1; i < t.size(); ++i)
    if ((v[i - 1] = hex_digit(t[i])) < 0) throw InputError(fmt::format("colour '{}': not #rrggbb", t));
  Colour c;
  c.alpha = alpha;
  if (short_form) {
    c.r = static_cast<std::uint8_t>(v[0] * 17);
    c.g = static_cast<std::uint8_t>(v[1] * 17);
    c.b = static_cast<std::uint8_t>(v[2] * 17);
  } else {
    c.r = static_cast<std::uint8_t>(v[0] * 16 + v[1]);
    c.g = static_cast<std::uint8_t>(v[2] * 16 + v[3]);
    c.b = static_cast<std::uint8_t>(v[4] * 16 + v[5]);
  }
  return c;
}

std::string Colour::svg() const { return fmt::format("#{:02x}{:02x}{:02x}", r, g, b); }

SvgCanvas::SvgCanvas(double width, double height, const std::string& title) {
  body_ = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"{2}\">\n",
      width, height, kFontFamily);
  if (!title.empty()) body_ += fmt::format("<title>{}</title>\n", xml_escape(title));
  body_ += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
}

void SvgCanvas::line(Point a, Point b, const Stroke& s) {
  body_ += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\"{}/>\n", a.x, a.y, b.x, b.y,
                       stroke_attributes(s));
}

void SvgCanvas::polyline(std::span<const Point> points, const Stroke& s) {
  if (points.empty()) return;
  body_ += fmt::format("<polyline points=\"{}\" fill=\"none\"{}/>\n", points_text(points), stroke_attributes(s));
}

void SvgCanvas::polygon(std::span<const Point> points, const Paint& p) {
  if (points.empty()) return;
  body_ += fmt::format("<polygon points=\"{}\"{}/>\n", points_text(points), paint_attributes(p));
}

void SvgCanvas::rect(double x, double y, double w, double h, const Paint& p) {
  body_ += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\"{}/>\n", x, y, w, h,
                       paint_attributes(p));
}

void SvgCanvas::circle(Point c, double r, const Paint& p) {
  body_ += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\"{}/>\n", c.x, c.y, r, paint_attributes(p));
}

void SvgCanvas::text(Point at, std::string_view utf8, const TextStyle& t) {
  std::string attrs = fmt::format(" font-size=\"{:.1f}\"", t.size);
  if (t.bold) attrs += " font-weight=\"bold\"";
  if (t.anchor != Anchor::kStart) attrs += t.anchor == Anchor::kMiddle ? " text-anchor=\"middle\"" : " text-anchor=\"end\"";
  attrs += fmt::format(" fill=\"{}\"", t.colour.svg());
  if (t.colour.alpha < 1) attrs += fmt::format(" fill-opacity=\"{:.3f}\"", t.colour.alpha);
  if (t.rotate != 0)
    body_ += fmt::format("<text transform=\"translate({:.2f},{:.2f}) rotate({:.1f})\"{}>{}</text>\n", at.x, at.y, t.rotate,
                         attrs, xml_escape(std::string(utf8)));
  else
    body_ += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\"{}>{}</text>\n", at.x, at.y, attrs, xml_escape(std::string(utf8)));
}

void SvgCanvas::push_clip(double x, double y, double w, double h) {
  ++clips_;
  ++open_clips_;
  body_ += fmt::format(
      "<clipPath id=\"clip{0}\"><rect x=\"{1:.2f}\" y=\"{2:.2f}\" width=\"{3:.2f}\" height=\"{4:.2f}\"/></clipPath>\n"
      "<g clip-path=\"url(#clip{0})\">\n",
      clips_, x, y, w, h);
}

void SvgCanvas::pop_clip() {
  if (open_clips_ == 0) return;
  --open_clips_;
  body_ += "</g>\n";
}

std::string SvgCanvas::finish() const {
  std::string out = body_;
  for (int i = 0; i < open_clips_; ++i) out += "</g>\n";
  out += "</svg>\n";
  return out;
}

}  // namespace erl2d::draw
