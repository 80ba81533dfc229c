#include "viz/contact_sheet.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/xml_text.h"
#include "viz/ground.h"
#include "viz/link_shapes.h"

namespace erl2d::viz {
namespace {

constexpr float kCellW = 280;        // cell width, px
constexpr float kBodyH = 190;        // body area height, px
constexpr float kLineH = 17;         // caption line height, px
constexpr float kPad = 12;           // padding inside a cell, px
constexpr float kTitleH = 44;        // title band, px
constexpr float kMaxScale = 220;     // px per metre at most (small bodies are not blown up)

}  // namespace

std::string render_contact_sheet(std::span<const SheetCell> cells, const std::string& title, int columns) {
  columns = std::max(1, std::min<int>(columns, static_cast<int>(std::max<std::size_t>(cells.size(), 1))));
  // One scale for every body, so that sizes compare at a glance.
  std::vector<Bounds> bounds;
  float k = kMaxScale;
  std::size_t lines = 0;
  for (const SheetCell& c : cells) {
    const std::vector<sim::LinkState> pose = rest_pose(*c.model);
    Bounds b = body_bounds(*c.model, pose);
    b.grow(b.x0, 0, 0);  // the ground is in the picture
    bounds.push_back(b);
    k = std::min({k, (kCellW - 2 * kPad) / (b.x1 - b.x0), (kBodyH - 2 * kPad) / (b.y1 - std::min(b.y0, 0.0f))});
    lines = std::max(lines, c.lines.size());
  }
  const float cell_h = kBodyH + kLineH * static_cast<float>(lines) + kPad;
  const int rows = (static_cast<int>(cells.size()) + columns - 1) / columns;
  const float w = kCellW * static_cast<float>(columns), h = kTitleH + cell_h * static_cast<float>(rows);
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
      "<text x=\"12\" y=\"28\" font-size=\"18\" font-weight=\"bold\" fill=\"#000\">{2}</text>\n",
      w, h, xml_escape(title));
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const SheetCell& c = cells[i];
    const float cx = kCellW * static_cast<float>(i % columns);
    const float cy = kTitleH + cell_h * static_cast<float>(i / columns);
    const Bounds& b = bounds[i];
    // Centred horizontally, standing on the ground line near the bottom of the body area.
    const float body_w = (b.x1 - b.x0) * k;
    PixelMap m{b.x0 - ((kCellW - body_w) / 2) / k, 0, k};
    m.y1 = (kBodyH - kPad) / k;
    out += fmt::format("<g transform=\"translate({:.1f},{:.1f})\">\n", cx, cy);
    out += fmt::format("<rect x=\"3\" y=\"3\" width=\"{:.1f}\" height=\"{:.1f}\" rx=\"6\" fill=\"{}\" stroke=\"{}\" "
                       "stroke-width=\"{}\"/>\n",
                       kCellW - 6, cell_h - 6, c.highlight ? "#fff8e6" : "#f7f7f7",
                       c.highlight ? "#e69500" : "#cccccc", c.highlight ? 3 : 1);
    if (c.model->ground.terrain == sim::Terrain::kFlat) {
      out += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#777\" stroke-width=\"2\"/>\n",
                         kPad, m.Y(0), kCellW - kPad, m.Y(0));
    } else {  // the terrain under the cell's width (level near the start, where bodies rest)
      std::string line;
      const float wx0 = m.x0 + kPad / k, wx1 = m.x0 + (kCellW - kPad) / k;
      for (const GroundPoint& p : ground_profile(c.model->ground, wx0, wx1)) {
        const float py = std::clamp(m.Y(p.y), 3.0f, cell_h - 3.0f);  // inside the cell's frame
        line += fmt::format("{:.1f},{:.1f} ", m.X(p.x), py);
      }
      line.pop_back();
      out += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"#777\" stroke-width=\"2\"/>\n", line);
    }
    const std::vector<sim::LinkState> pose = rest_pose(*c.model);
    for (std::size_t l = 0; l < c.model->links.size(); ++l)
      out += fmt::format("<g fill=\"{}\" fill-opacity=\"0.85\">\n{}</g>\n", link_colour(l),
                         link_shapes_svg(*c.model, l, pose[l], m));
    for (std::size_t l = 0; l < c.model->links.size(); ++l)
      out += link_hinges_svg(*c.model, l, pose[l], m, std::max(2.5f, 0.025f * k));
    for (std::size_t t = 0; t < c.lines.size(); ++t)
      out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"14\" fill=\"#000\"{}>{}</text>\n", kPad,
                         kBodyH + kLineH * static_cast<float>(t) + 4, t == 0 ? " font-weight=\"bold\"" : "",
                         xml_escape(c.lines[t]));
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace erl2d::viz
