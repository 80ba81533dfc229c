#include "course/golden.h"

#include <fmt/format.h>

#include <filesystem>
#include <vector>

#include "core/error.h"
#include "core/file_io.h"
#include "golden/exact_text.h"
#include "golden/golden_text.h"
#include "golden/trial_golden.h"
#include "runfolder/manifest.h"
#include "runfolder/trial_files.h"

namespace erl2d::course {

// The course golden is the golden module's trial golden in a layout of its own: its sections,
// cells, parser and comparison throughout.
using namespace erl2d::golden;

namespace {

constexpr std::size_t kMaxGoldenBytes = 64u << 20;
constexpr const char* kConfigHashLine = "# config_hash ";

// The trial golden's [generations] section without its first column (the trial index).
Section without_trial_column(const Section& s) {
  Section out{s.name, {s.columns.begin() + 1, s.columns.end()}, {}, s.lines};
  for (const auto& row : s.rows) out.rows.emplace_back(row.begin() + 1, row.end());
  return out;
}

Section course_shape() { return without_trial_column(trial_golden_shape().sections[1]); }

// A trial folder as the course golden sees it: its config hash and its generation rows (lines:
// those of generations.csv).
struct CourseRun {
  std::string config_hash;
  Section rows;
};

// A trial folder (exactly one trial): its manifest's config hash and generations.csv, as the
// grader always read them (episodes.csv is not needed).
CourseRun read_course_run(const std::string& dir) {
  if (!runfolder::is_trial_folder(dir))
    throw InputError(fmt::format("{}: not a trial folder (no {}); grade one trial_KK folder", dir,
                                 runfolder::kManifestFile));
  const std::filesystem::path d(dir);
  const runfolder::Manifest m = runfolder::read_manifest((d / runfolder::kManifestFile).string());
  Section gens = trial_golden_shape().sections[1];
  add_generation_rows(gens, 0, read_generations_table((d / runfolder::kGenerationsFile).string()));
  return {m.config_hash, without_trial_column(gens)};
}

// A course golden file: note line, config hash line, then the section's header and rows. Read
// by the one golden parser, with the first two lines standing in for a golden's first line and
// section line (so line numbers in messages stay those of the file).
CourseRun read_course_golden(const std::string& path) {
  std::string text = read_file(path, kMaxGoldenBytes, "golden file");
  const std::size_t first = text.find('\n');
  const std::size_t second = first == std::string::npos ? first : text.find('\n', first + 1);
  if (text.rfind("# ", 0) != 0 || second == std::string::npos ||
      text.compare(first + 1, std::string_view(kConfigHashLine).size(), kConfigHashLine) != 0)
    throw InputError(located(path, 1, "not a course golden file (docs/course/assignment.md)"));
  CourseRun r;
  r.config_hash = text.substr(first + 1 + std::string_view(kConfigHashLine).size(),
                              second - first - 1 - std::string_view(kConfigHashLine).size());
  text = "# erl2d golden: course\n[generations]" + text.substr(second);
  GoldenFile shape;
  shape.name = "course";
  shape.sections = {course_shape()};
  r.rows = std::move(parse_golden(text, path, shape).sections[0]);
  return r;
}

std::string ordinal(int n) {
  const int t = n % 100, u = n % 10;
  const char* s = (t >= 11 && t <= 13) ? "th" : u == 1 ? "st" : u == 2 ? "nd" : u == 3 ? "rd" : "th";
  return fmt::format("{}{}", n, s);
}

// What a difference in column c (of course_shape()) means, for someone who changed one operator;
// `same_survivors`: the generation's survivors (age > 0) are the golden's.
std::string meaning(const std::string& column, bool same_survivors) {
  if ((column == "individual" || column == "parent" || column == "age") && same_survivors)
    return "Your survivors are the golden's, but the new mutants' parents differ: erl2d draws the parents from the "
           "selection stream after your draws, so your survivors() drew a different number of values from rng, or "
           "with other arguments. Check: exactly 3 calls of rng.below(remaining.size()) per tournament (not "
           "pop.size(), not fewer because a contestant was drawn already: draws are with replacement), and no other "
           "draw before, between or after the tournaments.";
  if (column == "generation" || column == "individual" || column == "parent" || column == "age")
    return "Who survived differs: the population was selected differently. tools/grade --rules-only names the "
           "rule (tournament size, draws with replacement, removal keeping order, ties, NaN) that your survivors() "
           "breaks.";
  if (column == "segments" || column == "motors" || column == "morphology_hash")
    return "The same individual has a different body: its parent or its mutation stream differs, so selection "
           "consumed the selection stream differently (parents are drawn from the same stream after your draws).";
  return "The same individual with the same body trained to a different result: the controller it kept differs, "
         "or (if you changed nothing but the selection) the number of draws from the selection stream does.";
}

std::string column_words(const std::string& column) {
  if (column == "individual") return "individual id";
  if (column == "parent") return "parent id";
  if (column == "fitness") return "fitness (m)";
  if (column == "last_return") return "last-episode return";
  if (column == "morphology_hash") return "morphology hash";
  if (column == "learner_hash") return "learner hash";
  return column;
}

// "4 5 7 | 10 11": the ids of generation `gen` in `s`, survivors (age > 0) before the bar.
std::string population_words(const Section& s, std::int64_t gen) {
  const int c_gen = s.column("generation"), c_ind = s.column("individual"), c_age = s.column("age");
  std::string old, fresh;
  for (const auto& r : s.rows) {
    if (r[c_gen].i != gen) continue;
    std::string& to = r[c_age].i == 0 ? fresh : old;
    if (!to.empty()) to += ' ';
    to += std::to_string(r[c_ind].i);
  }
  return old.empty() ? fresh : fresh.empty() ? old : old + " | " + fresh;
}

// The ids of generation `gen`'s survivors (age > 0) in `s`.
std::string survivor_words(const Section& s, std::int64_t gen) {
  const int c_gen = s.column("generation"), c_ind = s.column("individual"), c_age = s.column("age");
  std::string out;
  for (const auto& r : s.rows) {
    if (r[c_gen].i != gen || r[c_age].i == 0) continue;
    if (!out.empty()) out += ' ';
    out += std::to_string(r[c_ind].i);
  }
  return out;
}

// A cell as the golden writes it: floats "decimal (hex)".
std::string value_words(const Section& s, std::size_t r, std::size_t c) {
  const Cell& cell = s.rows[r][c];
  switch (s.columns[c].kind) {
    case Kind::kF32: return fmt::format("{} ({})", decimal_text(static_cast<float>(cell.f)),
                                        hex_text(static_cast<float>(cell.f)));
    case Kind::kF64: return fmt::format("{} ({})", decimal_text(cell.f), hex_text(cell.f));
    default: return cell_text(cell, s.columns[c].kind);
  }
}

}  // namespace

std::string course_golden_text(const std::string& dir, const std::string& note) {
  const CourseRun run = read_course_run(dir);
  std::string out = fmt::format("# {}\n{}{}\n{}\n", note, kConfigHashLine, run.config_hash, header_line(run.rows));
  for (std::size_t r = 0; r < run.rows.rows.size(); ++r) out += row_text(run.rows, r) + "\n";
  return out;
}

GradeResult grade_against_course_golden(const std::string& dir, const std::string& golden_path, int generations) {
  CourseRun golden = read_course_golden(golden_path);
  const int c_gen = golden.rows.column("generation");
  if (generations > 0) {
    std::size_t keep = 0;
    while (keep < golden.rows.rows.size() && golden.rows.rows[keep][c_gen].i < generations) ++keep;
    golden.rows.rows.resize(keep);
    golden.rows.lines.resize(keep);
  }
  const CourseRun mine = read_course_run(dir);
  GradeResult g;
  if (mine.config_hash != golden.config_hash) {
    g.message = fmt::format(
        "FAIL: {} was run with another config (config_hash {}) than the golden (config_hash {}). Grade the "
        "assignment with configs/course-assignment.toml as it was handed out.",
        dir, mine.config_hash, golden.config_hash);
    return g;
  }
  const Section& want = golden.rows;
  const Section& have = mine.rows;
  const std::int64_t golden_generations = want.rows.empty() ? 0 : want.rows.back()[c_gen].i + 1;
  g.generations = static_cast<int>(golden_generations);
  for (std::size_t i = 0; i < want.rows.size(); ++i) {
    if (i >= have.rows.size()) {
      g.message = fmt::format("FAIL: your run has {} rows; the golden has {} (generations 0-{}). Did the run stop "
                              "early? Run it to the end and grade again.",
                              have.rows.size(), want.rows.size(), golden_generations - 1);
      g.matched = static_cast<int>(want.rows[i][c_gen].i);
      return g;
    }
    for (std::size_t c = 0; c < want.columns.size(); ++c) {
      if (cells_equal(want.rows[i][c], have.rows[i][c], want.columns[c].kind)) continue;
      const std::int64_t gen = want.rows[i][c_gen].i;
      g.matched = static_cast<int>(gen);
      std::size_t first_of_gen = i;
      while (first_of_gen > 0 && want.rows[first_of_gen - 1][c_gen].i == gen) --first_of_gen;
      const int position = static_cast<int>(i - first_of_gen);
      const std::string& column = want.columns[c].name;
      g.message = fmt::format(
          "FAIL: first difference in generation {}, at the {} individual of the population (row {} of "
          "generations.csv):\n"
          "  {}: your run {}, the golden {}.\n"
          "  {}\n"
          "  {}\n"
          "  generation {} by id (survivors | new mutants): your run {}; the golden {}\n"
          "  your row:   {}\n"
          "  golden row: {}",
          gen, ordinal(position + 1), i < have.lines.size() ? have.lines[i] : 0, column_words(column),
          value_words(have, i, c), value_words(want, i, c),
          meaning(column, survivor_words(have, gen) == survivor_words(want, gen)),
          gen == 0 ? "Generation 0 is the same for every selection (selection first acts after it): check that "
                     "erl2d was built from this checkout and the run used configs/course-assignment.toml."
                   : gen == 1 ? std::string("Generation 0 matches the golden exactly.")
                              : fmt::format("Generations 0-{} match the golden exactly.", gen - 1),
          gen, population_words(have, gen), population_words(want, gen), row_text(have, i), row_text(want, i));
      return g;
    }
  }
  g.pass = true;
  g.matched = g.generations;
  g.message = fmt::format("PASS: generations 0-{} ({} rows) equal the golden {} bit for bit.", golden_generations - 1,
                          want.rows.size(), golden_path);
  return g;
}

}  // namespace erl2d::course
