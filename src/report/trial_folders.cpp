#include "report/trial_folders.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "core/error.h"

namespace erl2d::report {

std::vector<std::string> find_trial_folders(const std::vector<std::string>& dirs) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  for (const std::string& d : dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) throw InputError(fmt::format("{}: no such folder", d));
    if (fs::exists(fs::path(d) / "manifest.json", ec)) {
      out.push_back(d);
      continue;
    }
    // Names sorted byte-wise, so the order never depends on the file system's listing order.
    std::vector<std::string> names;
    for (fs::directory_iterator it(d, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (name.rfind("trial_", 0) == 0 && it->is_directory(ec)) names.push_back(name);
    }
    if (ec) throw InputError(fmt::format("{}: cannot list the folder: {}", d, ec.message()));
    if (names.empty())
      throw InputError(
          fmt::format("{}: neither a trial folder (no manifest.json) nor a run folder (no trial_* subfolders)", d));
    std::sort(names.begin(), names.end());
    for (const std::string& n : names) out.push_back((fs::path(d) / n).string());
  }
  return out;
}

}  // namespace erl2d::report
