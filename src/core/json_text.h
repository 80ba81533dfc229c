#pragma once
// A JSON string literal (quoted, with ", \ and control characters escaped) for the JSON that
// erl2d prints and writes: paths and compiler flags may contain any of them.
#include <string>
#include <string_view>

namespace erl2d {

std::string json_string(std::string_view s);

}  // namespace erl2d
