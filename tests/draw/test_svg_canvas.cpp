// draw::SvgCanvas: the SVG backend of the one drawing interface.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "draw/svg_canvas.h"

using namespace erl2d;
using Catch::Matchers::Contains;

TEST_CASE("Colour::hex reads #rrggbb and #rgb and refuses anything else", "[draw]") {
  const draw::Colour c = draw::Colour::hex("#1f77b4", 0.5);
  CHECK(c.r == 0x1f);
  CHECK(c.g == 0x77);
  CHECK(c.b == 0xb4);
  CHECK(c.alpha == 0.5);
  CHECK(c.svg() == "#1f77b4");
  CHECK(draw::Colour::hex("#fff").svg() == "#ffffff");
  CHECK_THROWS_AS(draw::Colour::hex("1f77b4"), InputError);
  CHECK_THROWS_AS(draw::Colour::hex("#1f77bz"), InputError);
}

TEST_CASE("SvgCanvas writes one element per call, escapes text, closes open clips", "[draw]") {
  auto draw_it = [](draw::SvgCanvas& c) {
    c.line({1, 2}, {3, 4}, {draw::Colour::hex("#123456"), 1.5, {2, 3}});
    const draw::Point pts[] = {{0, 0}, {10, 0}, {10, 10}};
    c.polyline(pts, {draw::Colour::hex("#000"), 2, {}, true});
    c.push_clip(0, 0, 50, 50);
    c.polygon(pts, {.fill = draw::Colour::hex("#ff0000", 0.25), .stroke = {}});
    c.circle({5, 5}, 2, {.fill = {}, .stroke = draw::Stroke{draw::Colour::hex("#00ff00"), 1}});
    c.text({7, 8}, "a < b & \"c\"", {.size = 12, .bold = true, .anchor = draw::Anchor::kMiddle, .colour = {}});
    c.text({9, 9}, "up", {.size = 13, .colour = {}, .rotate = -90});
  };
  draw::SvgCanvas c(200, 100, "T & t");
  draw_it(c);
  const std::string svg = c.finish();
  CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"200\" height=\"100\" viewBox=\"0 0 200 100\"", 0) == 0);
  CHECK_THAT(svg, Contains("<title>T &amp; t</title>"));
  CHECK_THAT(svg, Contains("<line x1=\"1.00\" y1=\"2.00\" x2=\"3.00\" y2=\"4.00\" stroke=\"#123456\" stroke-width=\"1.50\" "
                           "stroke-dasharray=\"2.00,3.00\"/>"));
  CHECK_THAT(svg, Contains("stroke-linejoin=\"round\""));
  CHECK_THAT(svg, Contains("<clipPath id=\"clip1\">"));
  CHECK_THAT(svg, Contains("fill=\"#ff0000\" fill-opacity=\"0.250\" stroke=\"none\""));
  CHECK_THAT(svg, Contains("fill=\"none\" stroke=\"#00ff00\""));
  CHECK_THAT(svg, Contains(">a &lt; b &amp; &quot;c&quot;</text>"));
  CHECK_THAT(svg, Contains("text-anchor=\"middle\""));
  CHECK_THAT(svg, Contains("transform=\"translate(9.00,9.00) rotate(-90.0)\""));
  CHECK(svg.substr(svg.size() - 12) == "</g>\n</svg>\n");  // the open clip closed
  draw::SvgCanvas again(200, 100, "T & t");
  draw_it(again);
  CHECK(again.finish() == svg);  // the same drawing, the same bytes
}
