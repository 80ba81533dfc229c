#pragma once
// Whole-file reads with a size cap, crash-safe whole-file writes, and a path's extension.
#include <cstddef>
#include <string>
#include <string_view>

namespace erl2d {

// Reads a file of at most max_bytes; InputError naming the file when it is missing, unreadable
// or larger. The size is checked before anything is read or allocated; the message names the
// limit and ends with `raise`, which says how to raise it (or that it is fixed).
std::string read_file(const std::string& path, std::size_t max_bytes, const char* what = "file",
                      const char* raise = "the limit is fixed");

// How write_file_atomically replaces a file.
struct ReplaceOptions {
  std::string temp;           // where the new content is written first; "" = path + ".tmp"
  std::string keep_previous;  // when set, an existing `path` is first renamed to this (replacing it)
  std::string intact = "any earlier version of the file is intact";  // what a failure message ends with
};

// Writes `content` to the temporary, flushes and fsyncs it, renames it over `path` and fsyncs
// the folder, so a crash leaves either the old file or the new one, never a partial file. With
// keep_previous, the old file is renamed aside first (folder fsynced), so a crash between the
// two renames leaves the previous version under keep_previous. On failure the temporary is
// removed, an old file moved aside is put back (best effort), and RuntimeError says
// "PATH: cannot write (STEP failed: OS ERROR); INTACT". The one crash-safe write of erl2d.
void write_file_atomically(const std::string& path, std::string_view content, const ReplaceOptions& how = {});

// The path's extension in lower case, with its dot (".png" for "out/Strip.PNG"; "" for none): an
// output's format is chosen by it, in any case.
std::string lowercase_extension(const std::string& path);

}  // namespace erl2d
