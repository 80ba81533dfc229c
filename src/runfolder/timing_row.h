#pragma once
// One row of timing.csv: how long a generation took on the wall clock. The one results file
// that is not reproducible (it differs between any two runs), so goldens and byte-identity
// checks leave it out; it goes through the same schema as the others all the same.
#include <concepts>
#include <string>
#include <type_traits>

#include "runfolder/column.h"

namespace erl2d::runfolder {

struct TimingRow {
  int generation = 0;        // the generation finished
  double seconds = 0;        // wall-clock seconds this invocation spent on it, rounded to milliseconds
  int resumed = 0;           // 1 when it began in an earlier invocation (seconds count from the resume)
  std::string finished_utc;  // when it finished, ISO 8601 UTC ("2026-12-25T03:46:54Z")
};

inline constexpr int kTimingRowVersion = 1;  // the highest `since` below

template <class Row, class Visit>
  requires std::same_as<std::remove_const_t<Row>, TimingRow>  // TimingRow or const TimingRow
void visit_columns(Row& r, Visit&& v) {
  v(Column{.name = "generation", .min = 0}, r.generation);
  v(Column{.name = "seconds"}, r.seconds);
  v(Column{.name = "resumed", .min = 0}, r.resumed);
  v(Column{.name = "finished_utc", .format = CellFormat::kText}, r.finished_utc);
}

}  // namespace erl2d::runfolder
