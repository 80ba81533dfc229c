#include "golden/golden_text.h"

#include <fmt/format.h>

#include <charconv>
#include <stdexcept>

#include "core/error.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "golden/exact_text.h"

namespace erl2d::golden {
namespace {

constexpr std::size_t kMaxGoldenBytes = 64u << 20;  // a thesis-size trial golden is a few MB
constexpr std::string_view kFirstLine = "# erl2d golden: ";

bool is_float(Kind k) { return k == Kind::kF32 || k == Kind::kF64; }

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

void check_text(const std::string& s, const std::string& where) {
  if (s.empty() || s.find_first_of(",\n\r") != std::string::npos || s.front() == '#' || s.front() == '[')
    throw std::logic_error("golden: text value '" + s + "' in " + where + " cannot be written (empty, comma, line break, or a leading # or [)");
}

// The hex column holds a hex float (or inf/nan, which have no hex form).
bool looks_hex(std::string_view s) {
  if (!s.empty() && s.front() == '-') s.remove_prefix(1);
  return s.substr(0, 2) == "0x" || s == "inf" || s == "nan";
}

}  // namespace

std::string header_line(const Section& s) {
  std::string h;
  for (const Column& c : s.columns) {
    if (!h.empty()) h += ',';
    h += c.name;
    if (is_float(c.kind)) h += "," + c.name + "_hex";
  }
  return h;
}

std::string row_text(const Section& s, std::size_t r) {
  std::string line;
  for (std::size_t c = 0; c < s.columns.size(); ++c) {
    if (c) line += ',';
    const Column& col = s.columns[c];
    const Cell& cell = s.rows[r][c];
    switch (col.kind) {
      case Kind::kInt: line += std::to_string(cell.i); break;
      case Kind::kText: check_text(cell.s, "[" + s.name + "] " + col.name); line += cell.s; break;
      case Kind::kHash: line += hex64(cell.u); break;
      case Kind::kF32: {
        const float v = static_cast<float>(cell.f);
        line += decimal_text(v) + "," + hex_text(v);
        break;
      }
      case Kind::kF64: line += decimal_text(cell.f) + "," + hex_text(cell.f); break;
    }
  }
  return line;
}

bool parse_cell(std::string_view text, Kind kind, Cell& out) {
  switch (kind) {
    case Kind::kInt: {
      const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), out.i);
      return ec == std::errc() && p == text.data() + text.size() && !text.empty();
    }
    case Kind::kText:
      out.s = std::string(text);
      return !text.empty();
    case Kind::kHash: {
      if (text.size() != 16) return false;
      for (char c : text)
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
      const auto [p, ec] = std::from_chars(text.data(), text.data() + 16, out.u, 16);
      return ec == std::errc() && p == text.data() + 16;
    }
    case Kind::kF32: {
      const auto v = parse_f32(text);
      if (!v) return false;
      out.f = *v;
      return true;
    }
    case Kind::kF64: {
      const auto v = parse_f64(text);
      if (!v) return false;
      out.f = *v;
      return true;
    }
  }
  return false;
}

std::string to_text(const GoldenFile& g) {
  std::string out = std::string(kFirstLine) + g.name + "\n";
  for (const auto& [k, v] : g.meta) {
    if (k.find(':') != std::string::npos || v.find('\n') != std::string::npos)
      throw std::logic_error("golden: metadata '" + k + "' cannot be written");
    out += "# " + k + ": " + v + "\n";
  }
  for (std::size_t i = 0; i < g.sections.size(); ++i) {
    const Section& s = g.sections[i];
    if (i >= g.optional_from && s.rows.empty()) continue;
    out += "\n[" + s.name + "]\n" + header_line(s) + "\n";
    for (std::size_t r = 0; r < s.rows.size(); ++r) out += row_text(s, r) + "\n";
  }
  return out;
}

GoldenFile parse_golden(std::string_view text, const std::string& file, const GoldenFile& shape) {
  GoldenFile g;
  g.name = shape.name;
  g.optional_from = shape.optional_from;
  auto fail = [&](int line, const std::string& what) { throw InputError(located(file, line, what)); };
  int line_no = 0;
  std::size_t pos = 0;
  Section* current = nullptr;
  const Section* expected = nullptr;
  bool want_header = false;
  std::size_t next_section = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    std::string_view line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() : nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no == 1) {
      if (line.substr(0, kFirstLine.size()) != kFirstLine)
        fail(1, fmt::format("not an erl2d golden (the first line must be '{}{}')", kFirstLine, shape.name));
      if (line.substr(kFirstLine.size()) != shape.name)
        fail(1, fmt::format("a golden of '{}', expected one of '{}'", line.substr(kFirstLine.size()), shape.name));
      continue;
    }
    if (line.empty()) continue;
    if (line.front() == '#') {
      if (current) continue;  // a comment inside the tables
      // The key ends at the first ':' (a key holds none: to_text could not write it back).
      const std::size_t colon = line.find(':');
      if (line.size() < 3 || line[1] != ' ' || colon == std::string_view::npos || colon + 1 >= line.size() ||
          line[colon + 1] != ' ')
        fail(line_no, "metadata lines read '# key: value' (a key without ':')");
      g.meta.emplace_back(std::string(line.substr(2, colon - 2)), std::string(line.substr(colon + 2)));
      continue;
    }
    if (line.front() == '[') {
      if (want_header) fail(line_no, fmt::format("section [{}] has no header line", current->name));
      if (line.back() != ']') fail(line_no, "a section line reads [name]");
      const std::string name(line.substr(1, line.size() - 2));
      // Optional sections the file leaves out (empty ones are not written) read as empty.
      std::size_t skip = next_section;
      while (skip < shape.sections.size() && skip >= shape.optional_from && shape.sections[skip].name != name) ++skip;
      if (skip < shape.sections.size() && shape.sections[skip].name == name)
        for (; next_section < skip; ++next_section)
          g.sections.push_back(Section{shape.sections[next_section].name, shape.sections[next_section].columns, {}, {}});
      if (next_section >= shape.sections.size() || shape.sections[next_section].name != name) {
        std::string names;
        for (const Section& s : shape.sections) names += (names.empty() ? "[" : ", [") + s.name + "]";
        fail(line_no, fmt::format("unexpected section [{}]: a '{}' golden has {} in that order", name, shape.name, names));
      }
      expected = &shape.sections[next_section++];
      g.sections.push_back(Section{expected->name, expected->columns, {}, {}});
      current = &g.sections.back();
      want_header = true;
      continue;
    }
    if (!current) fail(line_no, "a table row before any [section]");
    if (want_header) {
      const std::string want = header_line(*expected);
      if (line != want)
        fail(line_no, fmt::format("wrong columns in [{}]: expected '{}', found '{}'", current->name, want, line));
      want_header = false;
      continue;
    }
    const auto fields = split(line);
    const std::size_t width = split(header_line(*expected)).size();
    if (fields.size() != width)
      fail(line_no, fmt::format("{} fields in a row of [{}], expected {}", fields.size(), current->name, width));
    std::vector<Cell> row(current->columns.size());
    std::size_t f = 0;
    for (std::size_t c = 0; c < current->columns.size(); ++c) {
      const Column& col = current->columns[c];
      if (is_float(col.kind)) {
        Cell dec;
        if (!parse_cell(fields[f], col.kind, dec))
          fail(line_no, fmt::format("column {}: '{}' is not a number", col.name, fields[f]));
        if (!looks_hex(fields[f + 1]) || !parse_cell(fields[f + 1], col.kind, row[c]))
          fail(line_no, fmt::format("column {}_hex: '{}' is not a hex float", col.name, fields[f + 1]));
        if (!cells_equal(dec, row[c], col.kind))
          fail(line_no, fmt::format("column {}: the decimal {} and the hex float {} differ (edited by hand?)", col.name,
                                    fields[f], fields[f + 1]));
        f += 2;
      } else {
        if (!parse_cell(fields[f], col.kind, row[c]))
          fail(line_no, fmt::format("column {}: '{}' is not {}", col.name, fields[f],
                                    col.kind == Kind::kHash ? "16 lower-case hex digits"
                                    : col.kind == Kind::kInt ? "an integer"
                                                             : "a word"));
        ++f;
      }
    }
    current->rows.push_back(std::move(row));
    current->lines.push_back(line_no);
  }
  if (line_no == 0) fail(0, "empty file, not an erl2d golden");
  if (want_header) fail(line_no, fmt::format("section [{}] has no header line", current->name));
  for (; next_section < shape.sections.size() && next_section >= shape.optional_from; ++next_section)
    g.sections.push_back(Section{shape.sections[next_section].name, shape.sections[next_section].columns, {}, {}});
  if (next_section < shape.sections.size())
    fail(line_no, fmt::format("no section [{}] (a '{}' golden has it)", shape.sections[next_section].name, shape.name));
  return g;
}

GoldenFile read_golden(const std::string& path, const GoldenFile& shape) {
  return parse_golden(read_file(path, kMaxGoldenBytes, "golden"), path, shape);
}

void write_golden(const std::string& path, const GoldenFile& g) { write_file_atomically(path, to_text(g)); }

}  // namespace erl2d::golden
