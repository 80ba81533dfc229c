#pragma once
// Byte offset -> 1-based line number, for "FILE:LINE:" messages about an XML text.
#include <cstddef>
#include <string_view>
#include <vector>

namespace erl2d::morph {

class LineIndex {
 public:
  // Scans the text once for line starts; the text itself is not kept.
  explicit LineIndex(std::string_view text);

  // 1-based line holding the byte at offset; 0 for a negative offset (pugixml's "unknown").
  int line_of(std::ptrdiff_t offset) const;

 private:
  std::vector<std::size_t> starts_;  // offset of the first byte of each line, ascending
};

}  // namespace erl2d::morph
