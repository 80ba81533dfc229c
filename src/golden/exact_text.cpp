#include "golden/exact_text.h"

#include <fmt/format.h>

#include <charconv>
#include <system_error>

namespace erl2d::golden {
namespace {

// std::from_chars reads hex floats without their "0x" prefix, and decimals and inf/nan as given.
template <class T>
std::optional<T> parse(std::string_view s) {
  if (s.empty()) return std::nullopt;
  std::string text(s);
  bool negative = false;
  std::size_t at = 0;
  if (text[0] == '-' || text[0] == '+') {
    negative = text[0] == '-';
    at = 1;
  }
  auto format = std::chars_format::general;
  if (text.compare(at, 2, "0x") == 0 || text.compare(at, 2, "0X") == 0) {
    format = std::chars_format::hex;
    at += 2;
  }
  if (at >= text.size() || text[at] == '-' || text[at] == '+') return std::nullopt;
  T v{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data() + at, end, v, format);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return negative ? -v : v;
}

}  // namespace

std::string decimal_text(float v) { return fmt::format("{}", v); }
std::string decimal_text(double v) { return fmt::format("{}", v); }
std::string hex_text(float v) { return fmt::format("{:a}", v); }
std::string hex_text(double v) { return fmt::format("{:a}", v); }
std::string exact_text(float v) { return hex_text(v) + " (" + decimal_text(v) + ")"; }
std::string exact_text(double v) { return hex_text(v) + " (" + decimal_text(v) + ")"; }
std::optional<float> parse_f32(std::string_view s) { return parse<float>(s); }
std::optional<double> parse_f64(std::string_view s) { return parse<double>(s); }

}  // namespace erl2d::golden
