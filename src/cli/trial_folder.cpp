#include "cli/trial_folder.h"

#include "report/csv_fields.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/file_io.h"

namespace erl2d::cli {
namespace {

namespace fs = std::filesystem;
constexpr std::size_t kMaxCsvBytes = 64u << 20;  // a thesis-size generations.csv is about 60 kB
constexpr std::size_t kMaxConfigBytes = 1u << 20;

}  // namespace

std::string resolve_trial_folder(const std::string& dir, int trial) {
  if (fs::exists(fs::path(dir) / "generations.csv")) return dir;
  const fs::path t = fs::path(dir) / fmt::format("trial_{:02}", trial);
  if (fs::exists(t / "generations.csv")) return t.string();
  throw InputError(fmt::format("{}: not a trial folder (no generations.csv), nor a run folder with {}", dir,
                               t.filename().string()));
}

exp::Config trial_config(const std::string& trial_dir) {
  const std::string path = (fs::path(trial_dir) / "config.toml").string();
  return exp::parse_config(read_file(path, kMaxConfigBytes, "config file"), path);
}

std::vector<CsvRow> generation_rows(const std::string& trial_dir, int g) {
  const std::string file = (fs::path(trial_dir) / "generations.csv").string();
  const std::string text = read_file(file, kMaxCsvBytes, "generations.csv");
  std::vector<CsvRow> rows;
  std::size_t start = text.find('\n');  // after the header
  int line = 1;
  int last_generation = -1;
  while (start != std::string::npos && start + 1 < text.size()) {
    ++line;
    const std::size_t end = text.find('\n', start + 1);
    const std::vector<std::string> c =
        report::split_csv_fields(text.substr(start + 1, (end == std::string::npos ? text.size() : end) - start - 1));
    start = end;
    if (c.size() != 11) throw InputError(located(file, line, fmt::format("{} columns, expected 11", c.size())));
    int gen = -1;
    std::from_chars(c[0].data(), c[0].data() + c[0].size(), gen);
    last_generation = std::max(last_generation, gen);
    if (gen != g) continue;
    CsvRow r;
    std::from_chars(c[1].data(), c[1].data() + c[1].size(), r.individual);
    r.parent = c[2];
    r.age = c[3];
    r.segments = c[4];
    r.motors = c[5];
    r.fitness = c[6];
    r.last_return = c[7];
    r.morphology_file = c[8];
    r.learner_hash = c[10];
    const auto [p, ec] = std::from_chars(c[6].data(), c[6].data() + c[6].size(), r.fitness_value);
    if (ec != std::errc() || p != c[6].data() + c[6].size()) r.fitness_value = NAN;  // "nan" from a failed one
    rows.push_back(std::move(r));
  }
  if (rows.empty())
    throw InputError(last_generation < 0 ? fmt::format("{}: the trial has no finished generation yet", file)
                                         : fmt::format("{}: no generation {} (the trial has generations 0-{})", file, g,
                                                       last_generation));
  return rows;
}

std::size_t best_row(const std::vector<CsvRow>& rows) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const float f = rows[i].fitness_value, b = rows[best].fitness_value;
    if (std::isnan(b) ? !std::isnan(f) : (f > b || (f == b && rows[i].individual < rows[best].individual))) best = i;
  }
  return best;
}

}  // namespace erl2d::cli
