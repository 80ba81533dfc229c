#include "runfolder/csv_cell.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace erl2d::runfolder {
namespace {

[[noreturn]] void fail(const Column& column, const CellSource& at, std::string_view s, const char* expected) {
  throw InputError(located(at.file, at.line, fmt::format("column {}: '{}' is not {}", column.name, s, expected)));
}

template <class T>
void parse_integer(std::string_view s, const Column& column, const CellSource& at, T& v) {
  T x{};
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (s.empty() || ec != std::errc() || p != s.data() + s.size()) fail(column, at, s, "an integer");
  if constexpr (std::is_signed_v<T>) {
    if (static_cast<std::int64_t>(x) < column.min)
      throw InputError(located(at.file, at.line, fmt::format("column {}: {} is below {}", column.name, x, column.min)));
  }
  v = x;
}

// "nan" in any case with an optional sign (the sign is kept: the text erl2d wrote says it).
template <class T>
void parse_real(std::string_view s, const Column& column, const CellSource& at, T& v) {
  std::string_view body = s;
  const bool negative = !body.empty() && body[0] == '-';
  if (!body.empty() && (body[0] == '-' || body[0] == '+')) body.remove_prefix(1);
  if (body.size() == 3 && (body[0] | 0x20) == 'n' && (body[1] | 0x20) == 'a' && (body[2] | 0x20) == 'n') {
    v = negative ? -std::numeric_limits<T>::quiet_NaN() : std::numeric_limits<T>::quiet_NaN();
    return;
  }
  T x{};
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x, std::chars_format::general);
  if (s.empty() || ec != std::errc() || p != s.data() + s.size() || (!std::isfinite(x) && !at.infinities))
    fail(column, at, s, "a number (a decimal number, or nan for a failed individual)");
  v = x;
}

}  // namespace

std::vector<std::string> split_csv_line(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  std::vector<std::string> out(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c != '"') out.back() += c;
      else if (i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
      else in_quotes = false;
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::string csv_quoted(std::string_view text) {
  std::string out = "\"";
  for (char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

double decimal_double(float v) {
  if (std::isnan(v)) return std::signbit(v) ? -std::numeric_limits<double>::quiet_NaN()
                                            : std::numeric_limits<double>::quiet_NaN();
  const std::string text = fmt::format("{}", v);
  double d = 0;
  std::from_chars(text.data(), text.data() + text.size(), d, std::chars_format::general);
  return d;
}

bool is_hex16(std::string_view s) {
  if (s.size() != 16) return false;
  for (const char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'))) return false;
  return true;
}

void parse_cell(std::string_view s, const Column& column, const CellSource& at, int& v) {
  parse_integer(s, column, at, v);
}
void parse_cell(std::string_view s, const Column& column, const CellSource& at, std::int64_t& v) {
  parse_integer(s, column, at, v);
}
void parse_cell(std::string_view s, const Column& column, const CellSource& at, std::uint64_t& v) {
  if (column.format != CellFormat::kHex64) return parse_integer(s, column, at, v);
  if (!is_hex16(s)) fail(column, at, s, "16 hex digits");
  std::from_chars(s.data(), s.data() + s.size(), v, 16);
}
void parse_cell(std::string_view s, const Column& column, const CellSource& at, float& v) {
  parse_real(s, column, at, v);
}
void parse_cell(std::string_view s, const Column& column, const CellSource& at, double& v) {
  parse_real(s, column, at, v);
}
void parse_cell(std::string_view s, const Column& column, const CellSource& at, std::string& v) {
  if (column.format == CellFormat::kText && s.empty())
    throw InputError(located(at.file, at.line, fmt::format("column {} is empty", column.name)));
  // A plain text cell is written as it is: one with a comma, a quote or a line break in it could
  // not be written back the same (such text is a quoted column's).
  if (column.format == CellFormat::kText && s.find_first_of(",\"\r\n") != std::string_view::npos)
    throw InputError(located(at.file, at.line,
                             fmt::format("column {}: '{}' holds a comma, a quote or a line break", column.name, s)));
  v = std::string(s);
}

}  // namespace erl2d::runfolder
