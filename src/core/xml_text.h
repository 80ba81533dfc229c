#pragma once
// Text for XML and SVG attributes and elements: & < > " become entities. The one escape used by
// every XML erl2d writes (morphology files, SVG pictures, report figures).
#include <string>
#include <string_view>

namespace erl2d {

std::string xml_escape(std::string_view s);

}  // namespace erl2d
