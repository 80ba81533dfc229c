#include "raster/cairo_canvas.h"

#include <cairo-pdf.h>
#include <cairo.h>
#include <fmt/format.h>

#include <cmath>
#include <cstring>

#include "core/error.h"

namespace erl2d::raster {
namespace {

constexpr double kPi = 3.14159265358979323846;

class CairoCanvas final : public draw::Canvas {
 public:
  explicit CairoCanvas(cairo_t* cr) : cr_(cr) {
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_BUTT);
  }
  void line(draw::Point a, draw::Point b, const draw::Stroke& s) override {
    cairo_new_path(cr_);
    cairo_move_to(cr_, a.x, a.y);
    cairo_line_to(cr_, b.x, b.y);
    stroke(s);
  }
  void polyline(std::span<const draw::Point> pts, const draw::Stroke& s) override {
    if (pts.empty()) return;
    path(pts, false);
    stroke(s);
  }
  void polygon(std::span<const draw::Point> pts, const draw::Paint& p) override {
    if (pts.empty()) return;
    path(pts, true);
    paint(p);
  }
  void rect(double x, double y, double w, double h, const draw::Paint& p) override {
    cairo_new_path(cr_);
    cairo_rectangle(cr_, x, y, w, h);
    paint(p);
  }
  void circle(draw::Point c, double r, const draw::Paint& p) override {
    cairo_new_path(cr_);
    cairo_arc(cr_, c.x, c.y, r, 0, 2 * kPi);
    cairo_close_path(cr_);
    paint(p);
  }
  void text(draw::Point at, std::string_view utf8, const draw::TextStyle& t) override {
    const std::string s(utf8);
    cairo_save(cr_);
    cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                           t.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, t.size);
    cairo_translate(cr_, at.x, at.y);
    if (t.rotate != 0) cairo_rotate(cr_, t.rotate * kPi / 180);
    double dx = 0;
    if (t.anchor != draw::Anchor::kStart) {
      cairo_text_extents_t e;
      cairo_text_extents(cr_, s.c_str(), &e);
      dx = t.anchor == draw::Anchor::kMiddle ? -e.x_advance / 2 : -e.x_advance;
    }
    cairo_move_to(cr_, dx, 0);
    source(t.colour);
    cairo_show_text(cr_, s.c_str());
    cairo_restore(cr_);
  }
  void push_clip(double x, double y, double w, double h) override {
    cairo_save(cr_);
    cairo_new_path(cr_);
    cairo_rectangle(cr_, x, y, w, h);
    cairo_clip(cr_);
    ++clips_;
  }
  void pop_clip() override {
    if (clips_ == 0) return;
    --clips_;
    cairo_restore(cr_);
  }

 private:
  void source(const draw::Colour& c) { cairo_set_source_rgba(cr_, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.alpha); }
  void path(std::span<const draw::Point> pts, bool close) {
    cairo_new_path(cr_);
    cairo_move_to(cr_, pts[0].x, pts[0].y);
    for (std::size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr_, pts[i].x, pts[i].y);
    if (close) cairo_close_path(cr_);
  }
  void stroke(const draw::Stroke& s) {
    source(s.colour);
    cairo_set_line_width(cr_, s.width);
    cairo_set_dash(cr_, s.dash.empty() ? nullptr : s.dash.data(), static_cast<int>(s.dash.size()), 0);
    cairo_set_line_join(cr_, s.round_join ? CAIRO_LINE_JOIN_ROUND : CAIRO_LINE_JOIN_MITER);
    cairo_stroke(cr_);
  }
  void paint(const draw::Paint& p) {
    if (p.fill) {
      source(*p.fill);
      if (p.stroke) cairo_fill_preserve(cr_);
      else cairo_fill(cr_);
    }
    if (p.stroke) stroke(*p.stroke);
    cairo_new_path(cr_);
  }

  cairo_t* cr_;
  int clips_ = 0;
};

void draw_on(cairo_surface_t* surface, double scale, const Drawing& drawing) {
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, scale, scale);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  {
    CairoCanvas canvas(cr);
    drawing(canvas);
  }
  const cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  if (st != CAIRO_STATUS_SUCCESS) throw RuntimeError(fmt::format("cairo: drawing failed: {}", cairo_status_to_string(st)));
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check_surface(cairo_surface_t* s, const char* what) {
  const cairo_status_t st = cairo_surface_status(s);
  if (st != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    throw RuntimeError(fmt::format("cairo: cannot create the {} surface: {}", what, cairo_status_to_string(st)));
  }
}

}  // namespace

std::string render_png(double width, double height, const Drawing& drawing, double scale) {
  const int w = static_cast<int>(std::lround(width * scale)), h = static_cast<int>(std::lround(height * scale));
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  check_surface(s, "image");
  std::string png;
  try {
    draw_on(s, scale, drawing);
  } catch (...) {
    cairo_surface_destroy(s);
    throw;
  }
  const cairo_status_t st = cairo_surface_write_to_png_stream(s, append, &png);
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) throw RuntimeError(fmt::format("cairo: cannot encode the PNG: {}", cairo_status_to_string(st)));
  return png;
}

std::string render_pdf(double width, double height, const Drawing& drawing) {
  std::string pdf;
  cairo_surface_t* s = cairo_pdf_surface_create_for_stream(append, &pdf, width, height);
  check_surface(s, "PDF");
  // Fixed metadata: the same drawing gives the same bytes (no creation date).
  cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "erl2d");
  cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, "");
  try {
    draw_on(s, 1, drawing);
  } catch (...) {
    cairo_surface_destroy(s);
    throw;
  }
  cairo_surface_finish(s);
  const cairo_status_t st = cairo_surface_status(s);
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) throw RuntimeError(fmt::format("cairo: cannot write the PDF: {}", cairo_status_to_string(st)));
  return pdf;
}

FrameCanvas::FrameCanvas(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1) throw RuntimeError(fmt::format("frame size {}x{}: not a picture", width, height));
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  check_surface(s, "frame");
  surface_ = s;
  pixels_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
}

FrameCanvas::~FrameCanvas() { cairo_surface_destroy(static_cast<cairo_surface_t*>(surface_)); }

const std::vector<std::uint8_t>& FrameCanvas::render(const Drawing& drawing) {
  auto* s = static_cast<cairo_surface_t*>(surface_);
  draw_on(s, 1, drawing);
  cairo_surface_flush(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  // Cairo's ARGB32 is a native-endian 32-bit word per pixel: B, G, R, A in memory on x86-64.
  for (int y = 0; y < height_; ++y)
    std::memcpy(pixels_.data() + row * static_cast<std::size_t>(y), data + static_cast<std::ptrdiff_t>(stride) * y, row);
  return pixels_;
}

}  // namespace erl2d::raster
