#pragma once
// A report figure's drawing code (report/figure.h) as the bytes of each format the report writes:
// SVG (draw), PNG and PDF (raster's Cairo backend). erl2d report writes them to files, the served
// page sends them.
#include <string>

#include "report/figure.h"

namespace erl2d::picture {

// PNG pixels per figure pixel: a 900 x 540 figure is an 1800 x 1080 PNG.
inline constexpr double kPngScale = 2;

enum class FigureFormat { kSvg, kPng, kPdf };

std::string figure_bytes(const report::Figure& figure, FigureFormat format);

// ".svg", ".png", ".pdf".
const char* figure_extension(FigureFormat format);

}  // namespace erl2d::picture
