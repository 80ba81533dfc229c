#pragma once
// Cells and lines of the CSV files erl2d writes. A float is written as its shortest round-trip
// decimal, so equal text is equal bits and reading it back gives the same value.
#include <fmt/format.h>

#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/hash.h"
#include "runfolder/column.h"

namespace erl2d::runfolder {

// The fields of one line, split at commas outside double quotes ("" inside quotes is one
// quote); a trailing '\r' is dropped. Quoted fields come back unquoted.
std::vector<std::string> split_csv_line(std::string_view line);

// Text in double quotes with quotes doubled.
std::string csv_quoted(std::string_view text);

// Appends one cell, as `column` says.
template <class T>
void append_cell(std::string& out, const Column& column, const T& v) {
  if constexpr (std::is_same_v<T, std::string>) {
    out += column.format == CellFormat::kQuoted ? csv_quoted(v) : v;
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    out += column.format == CellFormat::kHex64 ? hex64(v) : fmt::format("{}", v);
  } else {
    static_assert(std::is_arithmetic_v<T>);
    fmt::format_to(std::back_inserter(out), "{}", v);
  }
}

// Where a cell is read from, for messages ("FILE:LINE: column NAME: ...").
struct CellSource {
  const std::string& file;  // names the file
  int line = 0;             // 1-based line
  bool infinities = false;  // accept inf and -inf (text of builds that did not yet refuse them)
};

// Reads one cell into v; InputError "FILE:LINE: column NAME: 'TEXT' is not ..." when the text
// is not a valid value: integers in decimal within [column.min, the type's max]; floats in
// decimal or nan (either sign; infinities are refused: they would poison every mean without
// saying which evaluation failed); hashes as 16 hex digits; kText non-empty.
void parse_cell(std::string_view s, const Column& column, const CellSource& at, int& v);
void parse_cell(std::string_view s, const Column& column, const CellSource& at, std::int64_t& v);
void parse_cell(std::string_view s, const Column& column, const CellSource& at, std::uint64_t& v);
void parse_cell(std::string_view s, const Column& column, const CellSource& at, float& v);
void parse_cell(std::string_view s, const Column& column, const CellSource& at, double& v);
void parse_cell(std::string_view s, const Column& column, const CellSource& at, std::string& v);

// The double a reader of the file gets for float v: the one nearest its shortest decimal text
// (what `pandas.read_csv`, and erl2d's report before the row schema, compute with), not v widened.
double decimal_double(float v);

// True when s is exactly 16 hex digits (either case): the printed form of a hash or seed.
bool is_hex16(std::string_view s);

}  // namespace erl2d::runfolder
