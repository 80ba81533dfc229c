// raster in a build without Cairo (-DERL2D_CAIRO=OFF; the aarch64 cross build, docs/building.md):
// every PNG, PDF and video frame is a RuntimeError that says so. SVG figures, which need no
// Cairo (draw/), and everything simulated or trained are unaffected.
#include "core/error.h"
#include "raster/cairo_canvas.h"

namespace erl2d::raster {
namespace {

[[noreturn]] void no_cairo(const char* what) {
  throw RuntimeError(std::string("this erl2d was built without Cairo (-DERL2D_CAIRO=OFF), so it cannot write ") +
                     what + "; SVG figures still work (docs/building.md)");
}

}  // namespace

std::string render_png(double, double, const Drawing&, double) { no_cairo("PNG images"); }
std::string render_pdf(double, double, const Drawing&) { no_cairo("PDF files"); }

FrameCanvas::FrameCanvas(int width, int height) : width_(width), height_(height), surface_(nullptr) {
  no_cairo("video frames");
}
FrameCanvas::~FrameCanvas() = default;
const std::vector<std::uint8_t>& FrameCanvas::render(const Drawing&) { no_cairo("video frames"); }

}  // namespace erl2d::raster
