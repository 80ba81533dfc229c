#pragma once
// A results table as text and back, for any row type with a column list:
//
//   template <class Row, class Visit> void visit_columns(Row& r, Visit&& v);  // v(Column, field) per column
//
// found by argument-dependent lookup beside the row type. The header is the column names in
// order; each row is one line of cells (csv_cell.h); every line ends in '\n'.
#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "runfolder/csv_cell.h"

namespace erl2d::runfolder {

// The newest `since` of the row's columns: the version files are written in.
template <class Row>
int newest_version() {
  int v = 1;
  Row r{};
  visit_columns(r, [&](const Column& c, const auto&) { v = std::max(v, c.since); });
  return v;
}

// The header line (no line break) of files of `version` (the columns it had); the newest by default.
template <class Row>
std::string header_line(int version = std::numeric_limits<int>::max()) {
  std::string out;
  Row r{};
  visit_columns(r, [&](const Column& c, const auto&) {
    if (c.since > version) return;
    if (!out.empty()) out += ',';
    out += c.name;
  });
  return out;
}

// The version whose header `line` is (newest first), 0 when it is none: files written before a
// column was added stay readable, their rows get that column's default.
template <class Row>
int header_version(std::string_view line) {
  for (int v = newest_version<Row>(); v >= 1; --v)
    if (line == header_line<Row>(v)) return v;
  return 0;
}

// Appends one row's line, '\n' included.
template <class Row>
void append_line(std::string& out, const Row& r) {
  bool first = true;
  visit_columns(r, [&](const Column& c, const auto& v) {
    if (!first) out += ',';
    first = false;
    append_cell(out, c, v);
  });
  out += '\n';
}

// The whole file: header, then one line per row.
template <class Row>
std::string table_text(const std::vector<Row>& rows) {
  std::string out = header_line<Row>() + "\n";
  for (const Row& r : rows) append_line(out, r);
  return out;
}

// One line (without its '\n') of a file of `version` read back; InputError "FILE:LINE: ..." for
// a wrong number of fields or a bad cell.
template <class Row>
Row parse_line(std::string_view line, const std::string& file, int line_no,
               int version = std::numeric_limits<int>::max(), bool infinities = false) {
  const std::vector<std::string> fields = split_csv_line(line);
  Row r{};
  std::size_t n = 0;
  visit_columns(r, [&](const Column& c, auto&) { n += c.since <= version ? 1 : 0; });
  if (fields.size() != n)
    throw InputError(located(file, line_no, fmt::format("{} columns, expected {} (as the header)", fields.size(), n)));
  std::size_t i = 0;
  const CellSource at{file, line_no, infinities};
  visit_columns(r, [&](const Column& c, auto& v) {
    if (c.since <= version) parse_cell(fields[i++], c, at, v);
  });
  return r;
}

// The rows of a file and the 1-based line each came from.
template <class Row>
struct ParsedTable {
  std::vector<Row> rows;   // in file order
  std::vector<int> lines;  // lines[i] is the line of rows[i]
  int version = 0;         // the version the header says the file was written in
};

// A whole file (`file` names it in messages): the header of this or an older version exactly,
// then rows. CRLF line ends and blank lines at the end are accepted; InputError for an empty
// file, a wrong header, a blank line between rows, or a bad row.
// `infinities`: accept inf in float cells (CellSource). `comments`: lines starting with '#' are
// skipped wherever they are (counted for line numbers): data files written by hand or with a
// note on top (the course's rules); results files have none.
template <class Row>
ParsedTable<Row> parse_table(std::string_view text, const std::string& file, bool infinities = false,
                             bool comments = false) {
  ParsedTable<Row> t;
  const std::string header = header_line<Row>();
  int line_no = 0;
  bool header_seen = false;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (comments && !line.empty() && line.front() == '#') continue;
    if (!header_seen) {
      t.version = header_version<Row>(line);
      if (t.version == 0)
        throw InputError(located(file, line_no, fmt::format("header is '{}', expected '{}'", line, header)));
      header_seen = true;
      continue;
    }
    if (line.empty()) {
      if (text.find_first_not_of("\r\n") == std::string_view::npos) break;  // blank lines at the end
      throw InputError(located(file, line_no, "empty line"));
    }
    t.rows.push_back(parse_line<Row>(line, file, line_no, t.version, infinities));
    t.lines.push_back(line_no);
  }
  if (!header_seen) throw InputError(located(file, 1, fmt::format("empty file, expected the header '{}'", header)));
  return t;
}

}  // namespace erl2d::runfolder

namespace erl2d::runfolder {

// Every field's bytes (strings length-prefixed): equal for two rows exactly when each field is
// bit for bit the same (so NaN equals itself and -0 differs from 0).
template <class Row>
std::string row_bits(const Row& r) {
  std::string out;
  visit_columns(r, [&](const Column&, const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, std::string>) {
      const std::uint64_t n = v.size();
      out.append(reinterpret_cast<const char*>(&n), sizeof n).append(v);
    } else {
      out.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
  });
  return out;
}

// Whether two tables hold the same rows, bit for bit.
template <class Row>
bool same_rows(const std::vector<Row>& a, const std::vector<Row>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (row_bits(a[i]) != row_bits(b[i])) return false;
  return true;
}

}  // namespace erl2d::runfolder
