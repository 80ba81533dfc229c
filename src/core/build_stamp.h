#pragma once
// The commit this binary was built from, stamped at build time (cmake/BuildStamp.cmake), unlike
// core/build_info.h, which is fixed when the build folder is configured. Manifests and trial
// goldens record it; tools/run-thesis refuses to publish from a binary whose tree was dirty.
#include <string>

namespace erl2d::build {

// The checkout's HEAD, 12 hex digits; "unknown" outside a git checkout.
const char* git_commit();

// Whether the tree differed from that commit (changed or untracked files) when it was built.
bool tree_dirty();

// git_commit(), with "-dirty" appended when tree_dirty() (as `git describe --dirty` marks it).
inline std::string source_stamp() { return std::string(git_commit()) + (tree_dirty() ? "-dirty" : ""); }

}  // namespace erl2d::build
