#include "golden/divergence.h"

#include <fmt/format.h>

#include <stdexcept>

namespace erl2d::golden {
namespace {

std::string described_row(const Section& s, std::size_t r) {
  std::string t;
  for (std::size_t c = 0; c < s.columns.size(); ++c)
    t += (c ? ", " : "") + s.columns[c].name + " " + cell_text(s.rows[r][c], s.columns[c].kind);
  return t;
}

std::vector<std::pair<std::string, std::string>> keys_of(const Section& s, std::size_t r) {
  std::vector<std::pair<std::string, std::string>> k;
  for (std::size_t c = 0; c < s.columns.size(); ++c)
    if (s.columns[c].key) k.emplace_back(s.columns[c].name, cell_text(s.rows[r][c], s.columns[c].kind));
  return k;
}

}  // namespace

std::optional<Divergence> first_divergence(const Section& golden, const Section& actual) {
  if (golden.columns.size() != actual.columns.size())
    throw std::logic_error("golden: sections [" + golden.name + "] differ in columns");
  const std::size_t n = std::min(golden.rows.size(), actual.rows.size());
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t c = 0; c < golden.columns.size(); ++c) {
      const Kind kind = golden.columns[c].kind;
      if (cells_equal(golden.rows[r][c], actual.rows[r][c], kind)) continue;
      Divergence d;
      d.section = golden.name;
      d.row = r;
      d.golden_line = r < golden.lines.size() ? golden.lines[r] : 0;
      d.where = keys_of(golden, r);
      d.quantity = golden.columns[c].name;
      d.golden = cell_text(golden.rows[r][c], kind);
      d.actual = cell_text(actual.rows[r][c], kind);
      return d;
    }
  }
  if (golden.rows.size() == actual.rows.size()) return std::nullopt;
  Divergence d;
  d.section = golden.name;
  d.row = n;
  d.quantity = "row";
  if (golden.rows.size() > n) {
    d.golden_line = n < golden.lines.size() ? golden.lines[n] : 0;
    d.where = keys_of(golden, n);
    d.golden = described_row(golden, n);
    d.actual = fmt::format("missing (ends after {} rows of {})", n, golden.rows.size());
  } else {
    d.where = keys_of(actual, n);
    d.golden = fmt::format("missing (the golden ends after {} rows)", n);
    d.actual = described_row(actual, n);
  }
  return d;
}

std::optional<Divergence> first_divergence(const GoldenFile& golden, const GoldenFile& actual) {
  for (const Section& g : golden.sections) {
    const Section* a = actual.find_section(g.name);
    if (!a) throw std::logic_error("golden: no section [" + g.name + "] computed");
    if (auto d = first_divergence(g, *a)) return d;
  }
  return std::nullopt;
}

std::string describe(const Divergence& d, const std::string& actual_name) {
  std::string where;
  for (const auto& [k, v] : d.where) where += (where.empty() ? "" : ", ") + k + " " + v;
  // The golden's line locates the row exactly; computed rows only have their index.
  return fmt::format("{}{}{}: {} {}, golden {} ([{}] {})", where, where.empty() ? "" : ": ", d.quantity, actual_name,
                     d.actual, d.golden, d.section,
                     d.golden_line ? fmt::format("golden line {}", d.golden_line) : fmt::format("row {}", d.row + 1));
}

long long where_value(const Divergence& d, const std::string& name) {
  for (const auto& [k, v] : d.where)
    if (k == name) return std::stoll(v);
  return -1;
}

}  // namespace erl2d::golden
