#include "report/course_golden.h"

#include "report/csv_fields.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <bit>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/error.h"
#include "core/file_io.h"
#include "report/manifest.h"
#include "report/trial_table.h"

namespace erl2d::report {
namespace {

constexpr std::size_t kMaxCsvBytes = 64u << 20;  // a thesis-size generations.csv is about 60 kB
constexpr const char* kGoldenHeader =
    "generation,individual,parent,age,segments,motors,fitness,fitness_hex,last_return,last_return_hex,"
    "morphology_hash,learner_hash";

// One row in the golden's columns, as text (decimal floats are shortest round-trip text, so equal
// text is equal bits; the hex columns say the same for people and other tools).
struct Row {
  std::vector<std::string> f;  // the 12 golden columns
  int line = 0;                // 1-based line in its file
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

template <class T>
std::string hex_of(const std::string& text, const std::string& file, int line) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size())
    throw InputError(located(file, line, fmt::format("'{}' is not a number", text)));
  return fmt::format("{:a}", v);
}

// generations.csv of `dir` in the golden's columns.
std::vector<Row> trial_rows(const std::string& dir) {
  const std::string file = (std::filesystem::path(dir) / "generations.csv").string();
  const std::vector<std::string> lines = lines_of(read_file(file, kMaxCsvBytes, "generations.csv"));
  if (lines.empty() || lines[0] != kGenerationsHeader)
    throw InputError(located(file, 1, "not an erl2d generations.csv (its header differs)"));
  std::vector<Row> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const int line = static_cast<int>(i) + 1;
    const std::vector<std::string> c = split_csv_fields(lines[i]);
    if (c.size() != 11) throw InputError(located(file, line, fmt::format("{} columns, expected 11", c.size())));
    // fitness is written from a float, last_return from a double: read each as its own type.
    rows.push_back({{c[0], c[1], c[2], c[3], c[4], c[5], c[6], hex_of<float>(c[6], file, line), c[7],
                     hex_of<double>(c[7], file, line), c[9], c[10]},
                    line});
  }
  return rows;
}

std::string config_hash_of(const std::string& dir) {
  return read_manifest((std::filesystem::path(dir) / "manifest.json").string()).config_hash;
}

std::string ordinal(int n) {
  const int t = n % 100, u = n % 10;
  const char* s = (t >= 11 && t <= 13) ? "th" : u == 1 ? "st" : u == 2 ? "nd" : u == 3 ? "rd" : "th";
  return fmt::format("{}{}", n, s);
}

// What a difference in column c means, for someone who changed one operator.
std::string meaning(std::size_t c) {
  if (c <= 3)
    return "Who survived or who became a parent differs: the population was selected differently. Check the "
           "tournament size, the order and number of rng.below() draws, and the tie rules.";
  if (c == 4 || c == 5 || c == 10)
    return "The same individual has a different body: its parent or its mutation stream differs, so selection "
           "consumed the selection stream differently (parents are drawn from the same stream after your draws).";
  return "The same individual with the same body trained to a different result: the controller it kept differs, "
         "or (if you changed nothing but the selection) the number of draws from the selection stream does.";
}

const char* kColumnWords[] = {"generation", "individual id", "parent id", "age", "segments", "motors",
                              "fitness (m)", "fitness (hex)", "last-episode return", "last-episode return (hex)",
                              "morphology hash", "learner hash"};

// "4 5 7 | 10 11": the ids of generation `gen` in `rows`, survivors (age > 0) before the bar.
std::string population_words(const std::vector<Row>& rows, const std::string& gen) {
  std::string old, fresh;
  for (const Row& r : rows)
    if (r.f[0] == gen) (r.f[3] == "0" ? fresh : old) += (r.f[3] == "0" ? fresh : old).empty() ? r.f[1] : " " + r.f[1];
  return old.empty() ? fresh : fresh.empty() ? old : old + " | " + fresh;
}

std::string value_words(const Row& r, std::size_t c) {
  if (c == 6 || c == 8) return fmt::format("{} ({})", r.f[c], r.f[c + 1]);
  return r.f[c];
}

}  // namespace

std::string course_golden_text(const std::string& dir, const std::string& note) {
  std::string out = fmt::format("# {}\n# config_hash {}\n{}\n", note, config_hash_of(dir), kGoldenHeader);
  for (const Row& r : trial_rows(dir)) {
    for (std::size_t c = 0; c < r.f.size(); ++c) out += (c ? "," : "") + r.f[c];
    out += '\n';
  }
  return out;
}

GradeResult grade_against_course_golden(const std::string& dir, const std::string& golden_path, int generations) {
  const std::vector<std::string> lines = lines_of(read_file(golden_path, kMaxCsvBytes, "golden file"));
  if (lines.size() < 3 || lines[1].rfind("# config_hash ", 0) != 0 || lines[2] != kGoldenHeader)
    throw InputError(located(golden_path, 1, "not a course golden file (docs/course/assignment.md)"));
  const std::string golden_hash = lines[1].substr(14);
  std::vector<Row> golden;
  for (std::size_t i = 3; i < lines.size(); ++i) {
    Row r{split_csv_fields(lines[i]), static_cast<int>(i) + 1};
    if (r.f.size() != 12) throw InputError(located(golden_path, r.line, "12 columns expected"));
    if (generations > 0 && std::stoi(r.f[0]) >= generations) break;
    golden.push_back(std::move(r));
  }
  const std::vector<Row> mine = trial_rows(dir);
  GradeResult g;
  const std::string my_hash = config_hash_of(dir);
  if (my_hash != golden_hash) {
    g.message = fmt::format(
        "FAIL: {} was run with another config (config_hash {}) than the golden (config_hash {}). Grade the "
        "assignment with configs/course-assignment.toml as it was handed out.",
        dir, my_hash, golden_hash);
    return g;
  }
  const int golden_generations = golden.empty() ? 0 : std::stoi(golden.back().f[0]) + 1;
  for (std::size_t i = 0; i < golden.size(); ++i) {
    const Row& want = golden[i];
    if (i >= mine.size()) {
      g.message = fmt::format("FAIL: your run has {} rows; the golden has {} (generations 0-{}). Did the run stop "
                              "early? Run it to the end and grade again.",
                              mine.size(), golden.size(), golden_generations - 1);
      return g;
    }
    const Row& have = mine[i];
    for (std::size_t c = 0; c < want.f.size(); ++c) {
      if (want.f[c] == have.f[c]) continue;
      const int gen = std::stoi(want.f[0]);
      std::size_t first_of_gen = i;
      while (first_of_gen > 0 && golden[first_of_gen - 1].f[0] == want.f[0]) --first_of_gen;
      const int position = static_cast<int>(i - first_of_gen);
      g.message = fmt::format(
          "FAIL: first difference in generation {}, at the {} individual of the population (row {} of "
          "generations.csv):\n"
          "  {}: your run {}, the golden {}.\n"
          "  {}\n"
          "  {}\n"
          "  generation {} by id (survivors | new mutants): your run {}; the golden {}\n"
          "  your row:   {}\n"
          "  golden row: {}",
          gen, ordinal(position + 1), have.line, kColumnWords[c], value_words(have, c), value_words(want, c),
          meaning(c),
          gen == 0 ? "Generation 0 is the same for every selection (selection first acts after it): check that "
                     "erl2d was built from this checkout and the run used configs/course-assignment.toml."
                   : gen == 1 ? std::string("Generation 0 matches the golden exactly.")
                              : fmt::format("Generations 0-{} match the golden exactly.", gen - 1),
          gen, population_words(mine, want.f[0]), population_words(golden, want.f[0]),
          fmt::join(have.f, ","), fmt::join(want.f, ","));
      return g;
    }
  }
  g.pass = true;
  g.message = fmt::format("PASS: generations 0-{} ({} rows) equal the golden {} bit for bit.", golden_generations - 1,
                          golden.size(), golden_path);
  return g;
}

}  // namespace erl2d::report
