#pragma once
// The one whitespace trim of descriptions, shared by reader and writer so that they agree and
// writing a description back is byte-stable.
#include <string_view>

namespace erl2d::morph {

inline std::string_view trim_space(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace erl2d::morph
