#include "golden/trial_golden.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "core/file_io.h"
#include "golden/golden_text.h"
#include "report/manifest.h"

namespace erl2d::golden {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxCsvBytes = 256u << 20;  // a thesis trial's episodes.csv is about 0.5 MB

// A column of a run's CSV: its header name, and where it goes in the golden section (-1: dropped).
struct CsvColumn {
  const char* name;
  int golden_column;
};

Section trials_section() {
  return {"trials", {{"trial", Kind::kInt, true}, {"method", Kind::kText}, {"seed", Kind::kHash},
                     {"config_hash", Kind::kHash}}, {}, {}};
}
Section generations_section() {
  return {"generations", {{"trial", Kind::kInt, true}, {"generation", Kind::kInt, true},
                          {"individual", Kind::kInt, true}, {"parent", Kind::kInt}, {"age", Kind::kInt},
                          {"segments", Kind::kInt}, {"motors", Kind::kInt}, {"fitness", Kind::kF32},
                          {"last_return", Kind::kF64}, {"morphology_hash", Kind::kHash}, {"learner_hash", Kind::kHash}},
          {}, {}};
}
Section episodes_section() {
  return {"episodes", {{"trial", Kind::kInt, true}, {"generation", Kind::kInt, true}, {"individual", Kind::kInt, true},
                       {"episode", Kind::kInt, true}, {"final_x", Kind::kF32}, {"episode_return", Kind::kF64},
                       {"learner_hash", Kind::kHash}},
          {}, {}};
}

// Appends the rows of one CSV file (header checked exactly) to `out`, each led by `trial`.
void read_csv(const std::string& path, const std::vector<CsvColumn>& cols, int trial, Section& out) {
  const std::string text = read_file(path, kMaxCsvBytes, "results file");
  std::string header;
  for (const CsvColumn& c : cols) header += (header.empty() ? "" : ",") + std::string(c.name);
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos)
      throw InputError(located(path, line_no + 1, "the last line has no line break (a file cut off while written?)"));
    const std::string_view line(text.data() + pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (line_no == 1) {
      if (line != header)
        throw InputError(located(path, 1, fmt::format("wrong columns: expected '{}', found '{}'", header, line)));
      continue;
    }
    std::vector<std::string_view> fields;
    for (std::size_t s = 0;;) {
      const std::size_t comma = line.find(',', s);
      fields.push_back(line.substr(s, comma == std::string_view::npos ? std::string_view::npos : comma - s));
      if (comma == std::string_view::npos) break;
      s = comma + 1;
    }
    if (fields.size() != cols.size())
      throw InputError(located(path, line_no, fmt::format("{} fields, expected {} ({})", fields.size(), cols.size(), header)));
    std::vector<Cell> row(out.columns.size());
    row[0] = int_cell(trial);
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (cols[c].golden_column < 0) continue;
      const Column& gc = out.columns[cols[c].golden_column];
      if (!parse_cell(fields[c], gc.kind, row[cols[c].golden_column]))
        throw InputError(located(path, line_no, fmt::format("column {}: '{}' is not {}", gc.name, fields[c],
                                                            gc.kind == Kind::kHash ? "16 hex digits"
                                                            : gc.kind == Kind::kInt ? "an integer"
                                                                                    : "a number")));
    }
    out.rows.push_back(std::move(row));
    out.lines.push_back(0);
  }
  if (line_no == 0) throw InputError(located(path, 0, "empty file (no header line)"));
}

// "compiler; flags" as io::build_fingerprint() writes it, from the manifest's fields.
std::string manifest_build(const report::Manifest& m) {
  return m.compiler.value_or("?") + "; " + m.flags.value_or("?");
}

void read_trial(const fs::path& dir, GoldenFile& g) {
  const std::string manifest_path = (dir / "manifest.json").string();
  const report::Manifest m = report::read_manifest(manifest_path);
  Cell seed, hash;
  std::string seed_text = m.seed;
  std::transform(seed_text.begin(), seed_text.end(), seed_text.begin(), [](unsigned char c) { return std::tolower(c); });
  parse_cell(seed_text, Kind::kHash, seed);
  if (!parse_cell(m.config_hash, Kind::kHash, hash))
    throw InputError(located(manifest_path, 0, "no config_hash of 16 lower-case hex digits"));
  g.section("trials").add({int_cell(m.trial), text_cell(m.method), seed, hash});
  if (g.meta_value("build").empty()) g.set_meta("build", manifest_build(m));
  read_csv((dir / "generations.csv").string(),
           {{"generation", 1}, {"individual", 2}, {"parent", 3}, {"age", 4}, {"segments", 5}, {"motors", 6},
            {"fitness", 7}, {"last_return", 8}, {"morphology_file", -1}, {"morphology_hash", 9}, {"learner_hash", 10}},
           m.trial, g.section("generations"));
  read_csv((dir / "episodes.csv").string(),
           {{"generation", 1}, {"individual", 2}, {"episode", 3}, {"final_x", 4}, {"episode_return", 5},
            {"learner_hash", 6}},
           m.trial, g.section("episodes"));
}

}  // namespace

GoldenFile trial_golden_shape() {
  GoldenFile g;
  g.name = "trial";
  g.sections = {trials_section(), generations_section(), episodes_section()};
  return g;
}

bool is_trial_folder(const std::string& run_dir) { return fs::exists(fs::path(run_dir) / "generations.csv"); }

GoldenFile read_run(const std::string& run_dir, const std::string& command) {
  GoldenFile g = trial_golden_shape();
  g.set_meta("what", "per trial its seed and config hash; per generation every individual's row of generations.csv; "
                     "per episode its row of episodes.csv (docs/experiments.md)");
  g.set_meta("command", command.empty() ? "(not recorded)" : command);
  std::vector<fs::path> trials;
  if (is_trial_folder(run_dir)) {
    trials.push_back(run_dir);
  } else {
    std::error_code ec;
    if (!fs::is_directory(run_dir, ec))
      throw InputError(fmt::format("{}: no such folder (expected a run folder or a trial folder)", run_dir));
    for (const auto& e : fs::directory_iterator(run_dir, ec))
      if (e.is_directory() && e.path().filename().string().rfind("trial_", 0) == 0) trials.push_back(e.path());
    std::sort(trials.begin(), trials.end());
    if (trials.empty())
      throw InputError(fmt::format("{}: neither a trial folder (no generations.csv) nor a run folder (no trial_* "
                                   "folders)", run_dir));
  }
  g.set_meta("build", "");
  for (const fs::path& t : trials) read_trial(t, g);
  return g;
}

}  // namespace erl2d::golden
