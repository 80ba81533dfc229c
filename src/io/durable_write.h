#pragma once
// The steps of a crash-safe file replacement, each failing with an erl2d::RuntimeError that
// names the path, the step and the OS error.
#include <string>
#include <string_view>

namespace erl2d::io {

// Creates or truncates path, writes bytes, fsyncs and closes it. On failure the partial file is
// removed.
void write_and_sync(const std::string& path, std::string_view bytes);

// rename(2) from -> to (atomic within one file system).
void rename_file(const std::string& from, const std::string& to);

// fsyncs a folder so renames inside it survive a power cut (best effort: some file systems
// refuse fsync on folders; that is not an error).
void sync_folder(const std::string& dir);

}  // namespace erl2d::io
