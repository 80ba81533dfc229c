#pragma once
// Exact text of floating-point values: the shortest decimal that reads back to the same value
// (for people) and the hex float (%a style, for exactness at a glance), and parsing both back.
#include <optional>
#include <string>
#include <string_view>

namespace erl2d::golden {

std::string decimal_text(float v);   // "0.1", "-inf": shortest round-trip decimal
std::string decimal_text(double v);
std::string hex_text(float v);       // "0x1.99999ap-4": exact; -0.0 keeps its sign
std::string hex_text(double v);
// "0x1.8p+0 (1.5)": both forms, for divergence messages.
std::string exact_text(float v);
std::string exact_text(double v);

// Parse decimal or hex text ("1.5", "-0x1.8p+0", "inf", "nan"); nullopt on anything else
// (trailing characters, empty text, out of range).
std::optional<float> parse_f32(std::string_view s);
std::optional<double> parse_f64(std::string_view s);

}  // namespace erl2d::golden
