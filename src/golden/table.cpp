#include "golden/table.h"

#include <bit>
#include <cmath>
#include <stdexcept>

#include "core/hash.h"
#include "golden/exact_text.h"

namespace erl2d::golden {

Cell int_cell(std::int64_t v) {
  Cell c;
  c.i = v;
  return c;
}
Cell text_cell(std::string v) {
  Cell c;
  c.s = std::move(v);
  return c;
}
Cell hash_cell(std::uint64_t v) {
  Cell c;
  c.u = v;
  return c;
}
Cell f32_cell(float v) {
  Cell c;
  c.f = v;
  return c;
}
Cell f64_cell(double v) {
  Cell c;
  c.f = v;
  return c;
}

std::string cell_text(const Cell& c, Kind kind) {
  switch (kind) {
    case Kind::kInt: return std::to_string(c.i);
    case Kind::kText: return c.s;
    case Kind::kHash: return hex64(c.u);
    case Kind::kF32: return exact_text(static_cast<float>(c.f));
    case Kind::kF64: return exact_text(c.f);
  }
  return "";
}

bool cells_equal(const Cell& a, const Cell& b, Kind kind) {
  switch (kind) {
    case Kind::kInt: return a.i == b.i;
    case Kind::kText: return a.s == b.s;
    case Kind::kHash: return a.u == b.u;
    case Kind::kF32: {
      const float x = static_cast<float>(a.f), y = static_cast<float>(b.f);
      if (std::isnan(x) || std::isnan(y)) return std::isnan(x) && std::isnan(y);
      return std::bit_cast<std::uint32_t>(x) == std::bit_cast<std::uint32_t>(y);
    }
    case Kind::kF64:
      if (std::isnan(a.f) || std::isnan(b.f)) return std::isnan(a.f) && std::isnan(b.f);
      return std::bit_cast<std::uint64_t>(a.f) == std::bit_cast<std::uint64_t>(b.f);
  }
  return false;
}

int Section::column(const std::string& n) const {
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].name == n) return static_cast<int>(c);
  return -1;
}

void Section::add(std::vector<Cell> row) {
  if (row.size() != columns.size())
    throw std::logic_error("golden: a row of [" + name + "] has " + std::to_string(row.size()) + " cells, expected " +
                           std::to_string(columns.size()));
  rows.push_back(std::move(row));
}

std::string GoldenFile::meta_value(const std::string& key) const {
  for (const auto& [k, v] : meta)
    if (k == key) return v;
  return "";
}

void GoldenFile::set_meta(const std::string& key, std::string value) {
  for (auto& [k, v] : meta)
    if (k == key) {
      v = std::move(value);
      return;
    }
  meta.emplace_back(key, std::move(value));
}

Section& GoldenFile::section(const std::string& n) {
  for (Section& s : sections)
    if (s.name == n) return s;
  throw std::logic_error("golden: no section [" + n + "] in " + name);
}

const Section* GoldenFile::find_section(const std::string& n) const {
  for (const Section& s : sections)
    if (s.name == n) return &s;
  return nullptr;
}

}  // namespace erl2d::golden
