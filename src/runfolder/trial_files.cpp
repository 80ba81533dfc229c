#include "runfolder/trial_files.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <filesystem>

#include "core/error.h"

namespace erl2d::runfolder {

namespace fs = std::filesystem;

std::string trial_folder_name(int k) { return fmt::format("trial_{:02}", k); }

std::optional<int> trial_index_of(std::string_view name) {
  constexpr std::string_view kPrefix = "trial_";
  if (name.substr(0, kPrefix.size()) != kPrefix) return std::nullopt;
  const std::string_view digits = name.substr(kPrefix.size());
  int k = 0;
  const auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), k);
  if (ec != std::errc() || p != digits.data() + digits.size() || k < 0) return std::nullopt;
  if (name != trial_folder_name(k)) return std::nullopt;  // one name per trial: not trial_007 beside trial_07
  return k;
}

std::optional<int> trial_index_of_folder(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // a trailing slash
  return trial_index_of(p.filename().string());
}

std::string morphology_file(std::uint64_t id) { return fmt::format("{}/ind_{:04}.xml", kMorphologiesFolder, id); }

std::string best_body_file(int g) { return fmt::format("{}/gen_{:03}.xml", kBestFolder, g); }

std::string history_snapshot_file(int g) { return fmt::format("{}/gen_{:03}.bin", kSnapshotHistoryFolder, g); }

bool is_trial_folder(const std::string& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(dir) / kManifestFile, ec);
}

std::vector<std::string> trial_folders_in(const std::string& run_dir) {
  std::vector<std::pair<int, std::string>> found;
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec)) return {};
  for (auto it = fs::directory_iterator(run_dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::optional<int> k = trial_index_of(it->path().filename().string());
    std::error_code type_ec;  // one unreadable entry must not end the listing
    if (k && it->is_directory(type_ec)) found.emplace_back(*k, it->path().string());
  }
  if (ec) throw InputError(fmt::format("{}: cannot list the folder: {}", run_dir, ec.message()));
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  for (auto& [k, path] : found) out.push_back(std::move(path));
  return out;
}

}  // namespace erl2d::runfolder
