#include "picture/figure_bytes.h"

#include "raster/cairo_canvas.h"

namespace erl2d::picture {

std::string figure_bytes(const report::Figure& f, FigureFormat format) {
  switch (format) {
    case FigureFormat::kSvg: return report::figure_svg(f);
    case FigureFormat::kPng: return raster::render_png(f.width, f.height, f.draw, kPngScale);
    case FigureFormat::kPdf: return raster::render_pdf(f.width, f.height, f.draw);
  }
  return {};
}

const char* figure_extension(FigureFormat format) {
  switch (format) {
    case FigureFormat::kSvg: return ".svg";
    case FigureFormat::kPng: return ".png";
    case FigureFormat::kPdf: return ".pdf";
  }
  return "";
}

}  // namespace erl2d::picture
