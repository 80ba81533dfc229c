#pragma once
// A golden in memory: named sections of typed rows, plus "key: value" metadata (what made it).
// The same shape holds a golden read from a file and the values a build computes now, so one
// comparison serves every layer.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace erl2d::golden {

enum class Kind {
  kInt,   // a signed integer, written in decimal
  kText,  // a word without commas or line breaks
  kHash,  // a 64-bit hash, 16 hex digits
  kF32,   // a float: two columns in files, NAME (shortest decimal) and NAME_hex (hex float)
  kF64,   // a double: the same two columns
};

struct Column {
  std::string name;  // as in the file's header (a float's second column adds "_hex")
  Kind kind = Kind::kInt;
  bool key = false;  // identifies the row in messages (generation, individual, step ...)
};

// One value; the column's kind says which member holds it.
struct Cell {
  std::int64_t i = 0;  // kInt
  std::uint64_t u = 0; // kHash
  double f = 0;        // kF32 (exactly the float's value) and kF64
  std::string s;       // kText
};

Cell int_cell(std::int64_t v);
Cell text_cell(std::string v);
Cell hash_cell(std::uint64_t v);
Cell f32_cell(float v);
Cell f64_cell(double v);

// The cell as a person reads it: floats as "0x1.8p+0 (1.5)".
std::string cell_text(const Cell& c, Kind kind);
// Bit-exact equality for the kind (floats compare bit patterns; any NaN equals any NaN, since a
// NaN's payload is not written).
bool cells_equal(const Cell& a, const Cell& b, Kind kind);

struct Section {
  std::string name;                     // written as [name]
  std::vector<Column> columns;          // in file order
  std::vector<std::vector<Cell>> rows;  // each has columns.size() cells
  std::vector<int> lines;               // 1-based file line of each row; empty when computed

  int column(const std::string& name) const;  // index of the column, -1 when absent
  void add(std::vector<Cell> row);             // checks the width (std::logic_error)
};

struct GoldenFile {
  std::string name;                                       // the layer: "det_math", "trial", ...
  std::vector<std::pair<std::string, std::string>> meta;  // "# key: value" lines after the first
  std::vector<Section> sections;
  // Sections from this index on may be absent from a file (then read as empty) and are not
  // written while empty: sections added to a golden kind after goldens of it were published
  // (a trial golden's [controllers]), so those files still read and still write the same text.
  std::size_t optional_from = static_cast<std::size_t>(-1);

  std::string meta_value(const std::string& key) const;  // "" when absent
  void set_meta(const std::string& key, std::string value);
  Section& section(const std::string& name);  // std::logic_error when absent
  const Section* find_section(const std::string& name) const;
};

}  // namespace erl2d::golden
