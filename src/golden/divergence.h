#pragma once
// The first place where computed values leave a golden, said so a person can act on it:
// where (the row's key columns: generation, individual, episode ...), which quantity, and both
// values exactly (hex float and shortest decimal).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "golden/table.h"

namespace erl2d::golden {

struct Divergence {
  std::string section;                                     // the golden's section ("episodes")
  std::size_t row = 0;                                     // 0-based row in the section
  int golden_line = 0;                                     // the row's line in the golden file, 0 if none
  std::vector<std::pair<std::string, std::string>> where;  // key columns of the golden row: name, value
  std::string quantity;                                    // the column that differs, or "row" (missing / extra)
  std::string golden;                                      // the golden's value as text
  std::string actual;                                      // the computed / run value as text
};

// Row by row, column by column (key columns first compared like any other). A missing row
// (computed ends early) or an extra one is a divergence of quantity "row".
std::optional<Divergence> first_divergence(const Section& golden, const Section& actual);

// Across sections in file order (the sections must have the same names and columns).
std::optional<Divergence> first_divergence(const GoldenFile& golden, const GoldenFile& actual);

// "generation 0, individual 2, episode 1: episode_return: run 0x1.2p+4 (18), golden 0x1.3p+4 (19)
// ([episodes] golden line 40)" (or "row N" when the golden was computed, not read). `actual_name` names the computed side ("run", "now").
std::string describe(const Divergence& d, const std::string& actual_name = "now");

// Value of key column `name` in d.where as an integer (for ordering divergences); -1 if absent.
long long where_value(const Divergence& d, const std::string& name);

}  // namespace erl2d::golden
