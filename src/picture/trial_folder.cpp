#include "picture/trial_folder.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "runfolder/table_file.h"
#include "runfolder/trial_files.h"

namespace erl2d::picture {

namespace fs = std::filesystem;

std::string resolve_trial_folder(const std::string& dir, int trial) {
  if (runfolder::is_trial_folder(dir)) return dir;
  const fs::path t = fs::path(dir) / runfolder::trial_folder_name(trial);
  if (runfolder::is_trial_folder(t.string())) return t.string();
  throw InputError(fmt::format("{}: not a trial folder (no {}), nor a run folder with {}", dir,
                               runfolder::kManifestFile, t.filename().string()));
}

exp::Config trial_config(const std::string& trial_dir) {
  return exp::load_config((fs::path(trial_dir) / runfolder::kConfigFile).string());
}

std::vector<runfolder::GenerationRow> generation_rows(const std::string& trial_dir, int g) {
  const std::string file = (fs::path(trial_dir) / runfolder::kGenerationsFile).string();
  const runfolder::ParsedTable<runfolder::GenerationRow> all =
      runfolder::read_table<runfolder::GenerationRow>(file);
  std::vector<runfolder::GenerationRow> rows;
  int last_generation = -1;
  for (const runfolder::GenerationRow& r : all.rows) {
    last_generation = std::max(last_generation, r.generation);
    if (r.generation == g) rows.push_back(r);
  }
  if (rows.empty())
    throw InputError(last_generation < 0 ? fmt::format("{}: the trial has no finished generation yet", file)
                                         : fmt::format("{}: no generation {} (the trial has generations 0-{})", file, g,
                                                       last_generation));
  return rows;
}

}  // namespace erl2d::picture
