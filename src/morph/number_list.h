#pragma once
// MJCF number lists ("0 0.5 -1e-3"), parsed with std::from_chars so that the result does not
// depend on the C locale and every printed shortest form reads back to the same bits.
#include <optional>
#include <string_view>
#include <vector>

namespace erl2d::morph {

// The finite numbers of a whitespace-separated list; nullopt when any token is not a finite
// decimal number (a leading '+' is allowed, as strtod allows it in MuJoCo).
std::optional<std::vector<double>> parse_number_list(std::string_view text);

}  // namespace erl2d::morph
