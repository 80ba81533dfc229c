#include "report/trial_folders.h"

#include <fmt/format.h>

#include <filesystem>

#include "core/error.h"
#include "runfolder/trial_files.h"

namespace erl2d::report {

std::vector<std::string> find_trial_folders(const std::vector<std::string>& dirs) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  for (const std::string& d : dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) throw InputError(fmt::format("{}: no such folder", d));
    if (runfolder::is_trial_folder(d)) {
      out.push_back(d);
      continue;
    }
    // In trial-index order, so the order never depends on the file system's listing order.
    const std::vector<std::string> trials = runfolder::trial_folders_in(d);
    if (trials.empty())
      throw InputError(
          fmt::format("{}: neither a trial folder (no manifest.json) nor a run folder (no trial_KK subfolders)", d));
    out.insert(out.end(), trials.begin(), trials.end());
  }
  return out;
}

}  // namespace erl2d::report
