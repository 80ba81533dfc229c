#pragma once
// Files for the tests that run erl2d: read one whole, write one whole, make an empty scratch
// folder, count a text's occurrences in what they wrote.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace erl2d::test {

// The whole file as bytes ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Writes `bytes` as the whole file (created or replaced).
inline void spit(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

// TMPDIR/erl2d_test_NAME, emptied and created.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / ("erl2d_test_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// How many times `what` occurs in `s` (overlapping occurrences each count).
inline std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

}  // namespace erl2d::test
