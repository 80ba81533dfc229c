#include "report/trial_table.h"

#include <fmt/format.h>

#include <charconv>
#include <climits>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <string_view>

#include "core/error.h"
#include "core/file_io.h"
#include "report/hex16.h"

namespace erl2d::report {
namespace {

// A 20-trial, 50-generation, 10-individual run writes ~1 MB per trial; the cap only stops a
// wrong file from exhausting memory.
constexpr std::size_t kMaxCsvBytes = std::size_t{256} << 20;
constexpr int kColumns = 11;
const char* const kColumnNames[kColumns] = {"generation",      "individual",      "parent",      "age",
                                            "segments",        "motors",          "fitness",     "last_return",
                                            "morphology_file", "morphology_hash", "learner_hash"};

class RowParser {
 public:
  RowParser(const std::string& file, int line) : file_(file), line_(line) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(located(file_, line_, what)); }

  int integer(std::string_view s, int column, int min) const {
    long long v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || p != s.data() + s.size() || v > INT_MAX)
      fail(fmt::format("column {}: '{}' is not an integer", kColumnNames[column], s));
    if (v < min) fail(fmt::format("column {}: {} is below {}", kColumnNames[column], v, min));
    return static_cast<int>(v);
  }

  // A decimal number or "nan" (a failed individual); infinities are refused, they would
  // poison every mean without saying which individual failed.
  double real(std::string_view s, int column) const {
    std::string_view body = s;
    if (!body.empty() && (body[0] == '-' || body[0] == '+')) body.remove_prefix(1);
    if (body.size() == 3 && (body[0] | 0x20) == 'n' && (body[1] | 0x20) == 'a' && (body[2] | 0x20) == 'n')
      return std::numeric_limits<double>::quiet_NaN();
    double v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
    if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
      fail(fmt::format("column {}: '{}' is not a number (a decimal number, or nan for a failed individual)",
                       kColumnNames[column], s));
    return v;
  }

  std::string hash(std::string_view s, int column) const {
    if (!is_hex16(s)) fail(fmt::format("column {}: '{}' is not 16 hex digits", kColumnNames[column], s));
    return std::string(s);
  }

 private:
  const std::string& file_;
  int line_;
};

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = line.find(',', begin);
    if (comma == std::string_view::npos) {
      out.push_back(line.substr(begin));
      return out;
    }
    out.push_back(line.substr(begin, comma - begin));
    begin = comma + 1;
  }
}

TrialRow parse_row(std::string_view line, const std::string& file, int line_no) {
  const RowParser p(file, line_no);
  const auto f = split_commas(line);
  if (static_cast<int>(f.size()) != kColumns)
    p.fail(fmt::format("{} columns, expected {} (as the header)", f.size(), kColumns));
  TrialRow r;
  r.line = line_no;
  r.generation = p.integer(f[0], 0, 0);
  r.individual = p.integer(f[1], 1, 0);
  r.parent = p.integer(f[2], 2, -1);
  r.age = p.integer(f[3], 3, 0);
  r.segments = p.integer(f[4], 4, 0);
  r.motors = p.integer(f[5], 5, 0);
  r.fitness = p.real(f[6], 6);
  r.last_return = p.real(f[7], 7);
  if (f[8].empty()) p.fail("column morphology_file is empty");
  r.morphology_file = std::string(f[8]);
  r.morphology_hash = p.hash(f[9], 9);
  r.learner_hash = p.hash(f[10], 10);
  return r;
}

}  // namespace

TrialTable parse_generations_csv(const std::string& text, const std::string& file, const Manifest& manifest) {
  TrialTable t;
  t.manifest = manifest;
  const int population = manifest.population;
  std::string_view rest = text;
  int line_no = 0;
  bool header_seen = false;
  int in_generation = 0;  // rows read so far of the current generation
  std::set<int> ids;      // individual ids of the current generation
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    std::string_view line = rest.substr(0, nl);
    rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // tolerate CRLF
    if (!header_seen) {
      if (line != kGenerationsHeader)
        throw InputError(
            located(file, line_no, fmt::format("header is '{}', expected '{}'", line, kGenerationsHeader)));
      header_seen = true;
      continue;
    }
    if (line.empty()) {
      if (rest.find_first_not_of("\r\n") == std::string_view::npos) break;  // blank lines at the end
      throw InputError(located(file, line_no, "empty line"));
    }
    TrialRow r = parse_row(line, file, line_no);
    if (t.rows.empty()) {
      if (r.generation != 0)
        throw InputError(
            located(file, line_no, fmt::format("first row is of generation {}, expected 0", r.generation)));
    } else if (const int g = t.rows.back().generation; r.generation != g) {
      if (r.generation != g + 1)
        throw InputError(
            located(file, line_no, fmt::format("generation {} after {} (expected {})", r.generation, g, g + 1)));
      if (in_generation != population)
        throw InputError(located(file, line_no,
                                 fmt::format("generation {} has {} rows, expected {} (population in manifest.json)", g,
                                             in_generation, population)));
      in_generation = 0;
      ids.clear();
    }
    if (in_generation == population)
      throw InputError(located(
          file, line_no,
          fmt::format("generation {} has more than {} rows (population in manifest.json)", r.generation, population)));
    if (!ids.insert(r.individual).second)
      throw InputError(located(
          file, line_no, fmt::format("individual {} appears twice in generation {}", r.individual, r.generation)));
    ++in_generation;
    t.rows.push_back(std::move(r));
  }
  if (!header_seen)
    throw InputError(located(file, 1, fmt::format("empty file, expected the header '{}'", kGenerationsHeader)));
  if (!t.rows.empty() && in_generation != population) {
    const int g = t.rows.back().generation;
    if (manifest.complete)
      throw InputError(located(file, t.rows.back().line,
                               fmt::format("last generation {} has {} rows, expected {} (population in manifest.json; "
                                           "the trial says it is complete)",
                                           g, in_generation, population)));
    t.notes.push_back(fmt::format("{}: generation {} has {} of {} rows (the trial is still running); left out", file, g,
                                  in_generation, population));
    t.rows.resize(t.rows.size() - static_cast<std::size_t>(in_generation));
  }
  t.generations = t.rows.empty() ? 0 : t.rows.back().generation + 1;
  return t;
}

TrialTable read_trial(const std::string& folder) {
  const std::filesystem::path dir(folder);
  const Manifest m = read_manifest((dir / "manifest.json").string());
  const std::string csv = (dir / "generations.csv").string();
  TrialTable t = parse_generations_csv(read_file(csv, kMaxCsvBytes, "generations table"), csv, m);
  t.folder = folder;
  return t;
}

}  // namespace erl2d::report
