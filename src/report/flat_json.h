#pragma once
// A reader for one flat JSON object of strings, numbers, booleans and null: what a trial's
// manifest.json is. Nested objects and arrays are skipped (kept as raw text), not interpreted.
#include <map>
#include <string>
#include <string_view>

namespace erl2d::report {

struct JsonValue {
  enum class Kind { kString, kNumber, kBool, kNull, kNested };
  Kind kind = Kind::kNull;  // what the value was in the file
  std::string text;         // the decoded string, or the number / true / false / nested text as written
  int line = 0;             // 1-based line of the value in the file (for messages)
};

// Parses `text` (the contents of `file`, named in messages); InputError "FILE:LINE: ..." on
// malformed JSON, a top level other than an object, or a repeated key.
std::map<std::string, JsonValue> parse_flat_json(std::string_view text, const std::string& file);

}  // namespace erl2d::report
