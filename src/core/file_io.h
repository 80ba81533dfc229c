#pragma once
// Whole-file reads with a size cap, and crash-safe whole-file writes.
#include <cstddef>
#include <string>

namespace erl2d {

// Reads a file of at most max_bytes; InputError naming the file when it is missing, unreadable
// or larger. The size is checked before anything is read or allocated; the message names the
// limit and ends with `raise`, which says how to raise it (or that it is fixed).
std::string read_file(const std::string& path, std::size_t max_bytes, const char* what = "file",
                      const char* raise = "the limit is fixed");

// Writes `content` to path + ".tmp", flushes and fsyncs it, renames it over `path` and fsyncs
// the folder, so a crash leaves either the old file or the new one, never a partial file.
// RuntimeError naming the path on failure (the old file is then untouched).
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace erl2d
