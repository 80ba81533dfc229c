#pragma once
// A results table read from its file: the one reader of generations.csv, episodes.csv,
// failures.csv, controllers.csv and timing.csv, with the one size limit, for every module that
// reads a run folder (report, golden, io, exp, cli, python, replay), so a file that one command
// reads no other refuses.
#include <cstddef>
#include <string>

#include "core/file_io.h"
#include "runfolder/csv_table.h"

namespace erl2d::runfolder {

// The largest table file read, bytes: a thesis trial's episodes.csv is about 0.5 MB, a
// generations.csv about 60 kB; far above both, and below what a reader can hold many of.
inline constexpr std::size_t kMaxTableBytes = std::size_t{256} << 20;

// FILE's rows (parse_table's rules); InputError naming FILE when it is missing, larger than
// kMaxTableBytes or malformed. `infinities` and `comments` as parse_table's.
template <class Row>
ParsedTable<Row> read_table(const std::string& file, bool infinities = false, bool comments = false) {
  return parse_table<Row>(read_file(file, kMaxTableBytes, "results table"), file, infinities, comments);
}

}  // namespace erl2d::runfolder
