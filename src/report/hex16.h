#pragma once
// The printed form of every erl2d hash and seed: exactly 16 hex digits.
#include <string_view>

namespace erl2d::report {

inline bool is_hex16(std::string_view s) {
  if (s.size() != 16) return false;
  for (const char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'))) return false;
  return true;
}

}  // namespace erl2d::report
