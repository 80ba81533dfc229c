#include "report/trial_table.h"

#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "core/error.h"
#include "runfolder/table_file.h"
#include "runfolder/trial_files.h"

namespace erl2d::report {

TrialTable trial_table(std::vector<TrialRow> rows, std::vector<int> lines, const std::string& file,
                       const Manifest& manifest) {
  TrialTable t;
  t.manifest = manifest;
  t.rows = std::move(rows);
  t.lines = std::move(lines);
  t.lines.resize(t.rows.size(), 0);
  const int population = manifest.population;
  auto at = [&](std::size_t i, const std::string& message) { return InputError(located(file, t.lines[i], message)); };
  int in_generation = 0;          // rows read so far of the current generation
  std::set<std::uint64_t> ids;    // individual ids of the current generation
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const TrialRow& r = t.rows[i];
    if (i == 0) {
      if (r.generation != 0) throw at(i, fmt::format("first row is of generation {}, expected 0", r.generation));
    } else if (const int g = t.rows[i - 1].generation; r.generation != g) {
      if (r.generation != g + 1) throw at(i, fmt::format("generation {} after {} (expected {})", r.generation, g, g + 1));
      if (in_generation != population)
        throw at(i, fmt::format("generation {} has {} rows, expected {} (population in manifest.json)", g,
                                in_generation, population));
      in_generation = 0;
      ids.clear();
    }
    if (in_generation == population)
      throw at(i, fmt::format("generation {} has more than {} rows (population in manifest.json)", r.generation,
                              population));
    if (!ids.insert(r.individual).second)
      throw at(i, fmt::format("individual {} appears twice in generation {}", r.individual, r.generation));
    ++in_generation;
  }
  if (!t.rows.empty() && in_generation != population) {
    const int g = t.rows.back().generation;
    if (manifest.complete)
      throw at(t.rows.size() - 1, fmt::format("last generation {} has {} rows, expected {} (population in "
                                              "manifest.json; the trial says it is complete)",
                                              g, in_generation, population));
    t.notes.push_back(fmt::format("{}: generation {} has {} of {} rows (the trial is still running); left out", file, g,
                                  in_generation, population));
    t.rows.resize(t.rows.size() - static_cast<std::size_t>(in_generation));
    t.lines.resize(t.rows.size());
  }
  t.generations = t.rows.empty() ? 0 : t.rows.back().generation + 1;
  return t;
}

TrialTable parse_generations_csv(const std::string& text, const std::string& file, const Manifest& manifest) {
  runfolder::ParsedTable<TrialRow> parsed = runfolder::parse_table<TrialRow>(text, file);
  return trial_table(std::move(parsed.rows), std::move(parsed.lines), file, manifest);
}

TrialTable read_trial(const std::string& folder) {
  const std::filesystem::path dir(folder);
  const Manifest m = runfolder::read_manifest((dir / runfolder::kManifestFile).string());
  const std::string csv = (dir / runfolder::kGenerationsFile).string();
  runfolder::ParsedTable<TrialRow> parsed = runfolder::read_table<TrialRow>(csv);
  TrialTable t = trial_table(std::move(parsed.rows), std::move(parsed.lines), csv, m);
  t.folder = folder;
  return t;
}

}  // namespace erl2d::report
