#pragma once
// One column of a results table (generations.csv, episodes.csv, failures.csv): its header name,
// how its cell is written, what a valid value is, and which row version added it. A row type
// lists its columns once, in a visit_columns function; writing, reading, the snapshot payload
// and the docs test all walk that list.
#include <cstdint>
#include <limits>

namespace erl2d::runfolder {

enum class CellFormat {
  kDecimal,  // integers in decimal; floats as their shortest round-trip decimal ("nan" when failed)
  kHex64,    // a 64-bit hash or seed as exactly 16 lower-case hex digits
  kQuoted,   // text in double quotes, quotes doubled (it may hold commas)
  kText,     // text without commas or line breaks, as it is
};

struct Column {
  const char* name = "";                                        // header name, e.g. "fitness"
  CellFormat format = CellFormat::kDecimal;                     // how the cell is written
  std::int64_t min = std::numeric_limits<std::int64_t>::min();  // integers: the smallest valid value
  int since = 1;  // the row's class version that added the column: older snapshots lack it
};

}  // namespace erl2d::runfolder
