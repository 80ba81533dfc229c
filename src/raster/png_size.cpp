#include <cstdint>
#include <cstring>

#include "core/error.h"
#include "raster/cairo_canvas.h"

namespace erl2d::raster {

Size png_size(const std::string& png) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png.size() < 24 || std::memcmp(png.data(), kSignature, 8) != 0 || png.compare(12, 4, "IHDR") != 0)
    throw RuntimeError("not a PNG (no PNG signature and IHDR chunk)");
  auto be32 = [&](std::size_t at) {
    const auto* u = reinterpret_cast<const unsigned char*>(png.data() + at);
    return static_cast<int>((std::uint32_t{u[0]} << 24) | (std::uint32_t{u[1]} << 16) | (std::uint32_t{u[2]} << 8) | u[3]);
  };
  return {be32(16), be32(20)};
}

}  // namespace erl2d::raster
