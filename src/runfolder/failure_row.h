#pragma once
// One row of failures.csv: an evaluation that failed (a NaN or an infinity), where and why.
#include <concepts>
#include <cstdint>
#include <string>
#include <type_traits>

#include "runfolder/column.h"

namespace erl2d::runfolder {

struct FailureRow {
  int generation = 0;            // generation of the failed evaluation
  std::uint64_t individual = 0;  // individual id
  std::uint64_t episode = 0;     // the episode that failed (index in the learner's life)
  std::string reason;            // what was not finite, and where ("physics: the torso x is not finite ...")
};

inline constexpr int kFailureRowVersion = 1;  // the highest `since` below

template <class Row, class Visit>
  requires std::same_as<std::remove_const_t<Row>, FailureRow>  // FailureRow or const FailureRow
void visit_columns(Row& r, Visit&& v) {
  v(Column{.name = "generation", .min = 0}, r.generation);
  v(Column{.name = "individual"}, r.individual);
  v(Column{.name = "episode"}, r.episode);
  v(Column{.name = "reason", .format = CellFormat::kQuoted}, r.reason);
}

}  // namespace erl2d::runfolder
