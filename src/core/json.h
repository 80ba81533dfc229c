#pragma once
// JSON in erl2d: nlohmann-json's ordered_json (keys stay in the order they were set or read), a
// reader that remembers the line of every value so bad input is reported as FILE:LINE, and one
// writer with the layouts erl2d prints (one line; one key per line; a list of objects one per
// line). Every JSON erl2d reads or writes goes through here.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace erl2d {

using Json = nlohmann::ordered_json;

// A parsed document and where each of its values stood in the text.
struct JsonDocument {
  Json value;
  std::string file;                  // named in messages
  std::map<std::string, int> lines;  // JSON pointer ("" the document, "/trial", "/runs/0") -> 1-based line

  // The line of the value at `pointer`, 0 when there is none.
  int line(const std::string& pointer) const;
  // "FILE:LINE: message" for the value at `pointer` ("FILE: message" when it has no line).
  std::string at(const std::string& pointer, const std::string& message) const;
};

// Parses `text`, the contents of `file` (named in messages). InputError "FILE:LINE: ..." on
// malformed JSON (nlohmann's reason), on a key repeated within one object, and on trailing text.
JsonDocument parse_json(std::string_view text, const std::string& file);

// How json_text lays a value out. Separators are ", " and ": " (a space after each), as people
// read them; strings are UTF-8 with invalid bytes replaced by U+FFFD.
struct JsonLayout {
  int expanded_levels = 0;          // objects and arrays this deep (0 = the top) get one entry per line, 2-space indent
  bool object_lists_by_line = false;  // a list of objects just below them too, one object per line
};

// The text of `v` (no trailing newline).
std::string json_text(const Json& v, const JsonLayout& layout = {});

// A float as JSON: the double nearest to its shortest decimal form (so it prints as that form,
// and reads back to the same float); null for NaN and infinities.
Json json_float(float v);

}  // namespace erl2d
