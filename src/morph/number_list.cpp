#include "morph/number_list.h"

#include <charconv>
#include <cmath>

namespace erl2d::morph {

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
}  // namespace

std::optional<std::vector<double>> parse_number_list(std::string_view text) {
  std::vector<double> out;
  std::size_t i = 0;
  while (i < text.size()) {
    if (is_space(text[i])) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < text.size() && !is_space(text[end])) ++end;
    std::string_view token = text.substr(i, end - i);
    // from_chars rejects '+', strtod accepts it; "+-1" stays an error.
    if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') token.remove_prefix(1);
    double v = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v,
                                           std::chars_format::general);
    if (ec != std::errc() || ptr != token.data() + token.size() || !std::isfinite(v))
      return std::nullopt;
    out.push_back(v);
    i = end;
  }
  return out;
}

}  // namespace erl2d::morph
