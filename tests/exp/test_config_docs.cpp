// docs/configuration.md documents every config key: under the section's heading ("## [sim]"),
// a row "| key | default | unit | meaning |" whose default is the key's default as the resolved
// config writes it and whose unit is the one its visit_fields line declares. A key added to a
// params struct without its row fails here.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <map>
#include <sstream>
#include <vector>

#include "exp/config.h"
#include "support/files.h"

namespace {

// section -> key -> the row's cells (key, default, unit, meaning)
std::map<std::string, std::map<std::string, std::vector<std::string>>> documented_rows(const std::string& text) {
  std::map<std::string, std::map<std::string, std::vector<std::string>>> out;
  std::istringstream in(text);
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.rfind("## [", 0) == 0) {
      section = line.substr(4, line.find(']') - 4);
      continue;
    }
    if (section.empty() || line.rfind("| ", 0) != 0) continue;
    std::vector<std::string> cells;
    std::size_t start = 1;
    for (std::size_t bar; (bar = line.find(" |", start)) != std::string::npos; start = bar + 2) {
      std::string cell = line.substr(start, bar - start);
      while (!cell.empty() && cell.front() == ' ') cell.erase(0, 1);
      cells.push_back(cell);
    }
    if (cells.size() >= 4) out[section][cells[0]] = cells;
  }
  return out;
}

}  // namespace

TEST_CASE("docs/configuration.md has a row for every key with its default and unit", "[exp][config][docs]") {
  const std::string doc = erl2d::test::slurp(ERL2D_SOURCE_DIR "/docs/configuration.md");
  REQUIRE(!doc.empty());
  const auto rows = documented_rows(doc);
  const erl2d::exp::Config defaults;
  int keys = 0;
  erl2d::exp::visit_sections(defaults, [&](const char* section, const auto& params) {
    visit_fields(params, [&](const erl2d::FieldInfo& f, const auto& value) {
      INFO(fmt::format("[{}] {}", section, f.key));
      ++keys;
      const auto s = rows.find(section);
      REQUIRE(s != rows.end());
      const auto r = s->second.find(f.key);
      REQUIRE(r != s->second.end());
      CHECK(r->second[1] == erl2d::exp::toml_value(value));
      CHECK(r->second[2] == f.unit);
    });
  });
  CHECK(keys >= 40);
  // Every row names a key that exists (no stale rows).
  for (const auto& [section, keyed] : rows)
    for (const auto& [key, cells] : keyed) {
      if (key == "key") continue;  // the header row
      bool found = false;
      erl2d::exp::visit_sections(defaults, [&](const char* s, const auto& params) {
        if (section != s) return;
        visit_fields(params, [&](const erl2d::FieldInfo& f, const auto&) { found = found || key == f.key; });
      });
      INFO(fmt::format("[{}] {}", section, key));
      CHECK(found);
    }
}
