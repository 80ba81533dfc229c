#pragma once
// The text form of a golden file (docs/goldens.md): readable, diffable, exact.
//
//   # erl2d golden: NAME
//   # key: value                 (metadata: what made it; any number of lines)
//
//   [section]
//   col,col,x,x_hex,...          (a float column is two: shortest decimal, then hex float)
//   1,2,0.1,0x1.99999ap-4,...
//
// Reading needs the expected shape (a GoldenFile whose sections name their columns): a file
// with other sections or columns is refused, so a golden can never be compared half-read.
#include <string>
#include <string_view>

#include "golden/table.h"

namespace erl2d::golden {

std::string to_text(const GoldenFile& g);

// A section's header line (a float column is two: NAME,NAME_hex) and row r as the file writes
// them (no line break).
std::string header_line(const Section& s);
std::string row_text(const Section& s, std::size_t r);

// Parses `text` (named `file` in messages) against `shape` (its name, section names and
// columns; its rows are ignored). InputError "FILE:LINE: ..." on a wrong first line, a missing,
// repeated or unexpected section, wrong columns, a row of the wrong width, a bad number or hash,
// or a decimal that disagrees with its hex float.
GoldenFile parse_golden(std::string_view text, const std::string& file, const GoldenFile& shape);

// Reads FILE (at most 64 MiB) and parses it; InputError naming the file when it is missing.
GoldenFile read_golden(const std::string& path, const GoldenFile& shape);

// Writes the golden atomically (RuntimeError on failure).
void write_golden(const std::string& path, const GoldenFile& g);

// Parses one cell of `column` from its text (hex for floats); nullopt-like: returns false.
bool parse_cell(std::string_view text, Kind kind, Cell& out);

}  // namespace erl2d::golden
