#include "golden/golden_set.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

#include "core/error.h"
#include "core/hash.h"
#include "golden/golden_text.h"
#include "golden/trial_golden.h"
#include "report/trial_folders.h"
#include "runfolder/csv_table.h"
#include "runfolder/gait_cells.h"
#include "runfolder/manifest.h"
#include "runfolder/trial_files.h"

namespace erl2d::golden {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTrialGoldenFirstLine = "# erl2d golden: trial";

bool is_run_or_trial_folder(const fs::path& dir) {
  return runfolder::is_trial_folder(dir.string()) || !runfolder::trial_folders_in(dir.string()).empty();
}

std::vector<std::string> trial_golden_files_under(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && it->path().extension() == ".csv" && is_trial_golden_file(it->path().string()))
      out.push_back(it->path().string());
  if (ec) throw InputError(fmt::format("{}: cannot list the folder: {}", dir.string(), ec.message()));
  std::sort(out.begin(), out.end());
  return out;
}

// Ranges of consecutive trial indices: "0-3, 7".
std::string trial_ranges(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  std::string out;
  for (std::size_t i = 0; i < v.size();) {
    std::size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[j] + 1) ++j;
    out += (out.empty() ? "" : ", ") + (j == i ? std::to_string(v[i]) : fmt::format("{}-{}", v[i], v[j]));
    i = j + 1;
  }
  return out;
}

// An individual's gait in a generation, as generations.csv holds it: its last episode's row of
// [gait] (the highest episode index; goldens without [gait] have none, and the rows keep the
// "not measured" NaN and -1).
using GaitKey = std::tuple<std::int64_t, std::int64_t, std::int64_t>;  // trial, generation, individual
struct LastGait {
  std::int64_t episode = -1;
  runfolder::Gait gait;
};
std::map<GaitKey, LastGait> last_gaits(const GoldenFile& g) {
  std::map<GaitKey, LastGait> out;
  const Section* s = g.find_section("gait");
  if (!s) return out;
  const int c_trial = s->column("trial"), c_gen = s->column("generation"), c_ind = s->column("individual"),
            c_ep = s->column("episode"), c_h = s->column("torso_height"), c_c = s->column("torso_contact"),
            c_u = s->column("upright"), c_f = s->column("falls"), c_t = s->column("terminations");
  for (const auto& r : s->rows) {
    LastGait& last = out[{r[c_trial].i, r[c_gen].i, r[c_ind].i}];
    if (r[c_ep].i < last.episode) continue;
    last.episode = r[c_ep].i;
    last.gait = {r[c_h].f, r[c_c].f, r[c_u].f, static_cast<int>(r[c_f].i), static_cast<int>(r[c_t].i)};
  }
  return out;
}

}  // namespace

bool is_trial_golden_file(const std::string& path) {
  std::ifstream in(path);
  std::string first;
  return in && std::getline(in, first) && first == kTrialGoldenFirstLine;
}

bool is_golden_set(const std::string& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return is_trial_golden_file(path);
  if (!fs::is_directory(path, ec) || is_run_or_trial_folder(path)) return false;
  return !trial_golden_files_under(path).empty();
}

std::vector<std::string> golden_set_files(const std::string& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    if (!is_trial_golden_file(path))
      throw InputError(fmt::format("{}: not a trial golden (its first line is not '{}')", path, kTrialGoldenFirstLine));
    return {path};
  }
  if (!fs::is_directory(path, ec)) throw InputError(fmt::format("{}: no such file or folder", path));
  std::vector<std::string> files = trial_golden_files_under(path);
  if (files.empty())
    throw InputError(fmt::format("{}: holds no trial golden (*.csv whose first line is '{}')", path, kTrialGoldenFirstLine));
  return files;
}

std::vector<GoldenTrial> golden_set_trials(const std::string& path) {
  std::vector<GoldenTrial> out;
  std::map<std::pair<std::string, int>, std::string> seen;
  for (const std::string& f : golden_set_files(path)) {
    const GoldenFile g = read_golden(f, trial_golden_shape());
    for (const auto& row : g.sections[0].rows) {
      GoldenTrial t{row[1].s, static_cast<int>(row[0].i), f};
      if (auto [it, fresh] = seen.emplace(std::pair{t.method, t.trial}, f); !fresh)
        throw InputError(fmt::format("{}: {} trial {} is also in {}; a golden set holds each trial once", f, t.method,
                                     t.trial, it->second));
      out.push_back(std::move(t));
    }
  }
  return out;
}

std::vector<report::TrialTable> golden_trial_tables(const std::string& path) {
  std::vector<report::TrialTable> out;
  for (const std::string& f : golden_set_files(path)) {
    const GoldenFile g = read_golden(f, trial_golden_shape());
    const Section& trials = g.sections[0];
    const Section& gens = g.sections[1];
    const int c_gen = gens.column("generation"), c_ind = gens.column("individual"), c_par = gens.column("parent"),
              c_age = gens.column("age"), c_seg = gens.column("segments"), c_mot = gens.column("motors"),
              c_fit = gens.column("fitness"), c_ret = gens.column("last_return"),
              c_mh = gens.column("morphology_hash"), c_lh = gens.column("learner_hash");
    const std::map<GaitKey, LastGait> gait = last_gaits(g);
    for (const auto& trow : trials.rows) {
      report::Manifest m;
      m.trial = static_cast<int>(trow[0].i);
      m.method = trow[1].s;
      m.seed = hex64(trow[2].u);
      m.config_hash = hex64(trow[3].u);
      m.build = g.meta_value("build");
      m.complete = true;  // a golden is written from a finished run
      // The rows the run wrote (fitness is the float generations.csv holds), so a report of the
      // golden and one of the run folder rank and average the same values.
      std::vector<report::TrialRow> rows;
      std::vector<int> lines;
      int last_gen = -1;
      for (std::size_t i = 0; i < gens.rows.size(); ++i) {
        const auto& r = gens.rows[i];
        if (r[0].i != trow[0].i) continue;
        if (r[c_gen].i == 0) ++m.population;
        last_gen = static_cast<int>(r[c_gen].i);
        // As the row's line of generations.csv, read by the run-folder schema: its checks
        // (ids >= 0, parent >= -1, ...) apply to a golden as to a run folder.
        const int line = i < gens.lines.size() ? gens.lines[i] : 0;
        const std::string text = fmt::format("{},{},{},{},{},{},{},{},{},{},{}", r[c_gen].i, r[c_ind].i, r[c_par].i,
                                             r[c_age].i, r[c_seg].i, r[c_mot].i, static_cast<float>(r[c_fit].f),
                                             r[c_ret].f, runfolder::morphology_file(0), hex64(r[c_mh].u),
                                             hex64(r[c_lh].u));
        rows.push_back(runfolder::parse_line<report::TrialRow>(text, f, line, 1));
        rows.back().morphology_file = runfolder::morphology_file(rows.back().individual);
        if (const auto it = gait.find({r[0].i, r[c_gen].i, r[c_ind].i}); it != gait.end()) rows.back().gait = it->second.gait;
        lines.push_back(line);
      }
      m.planned_generations = last_gen + 1;
      if (m.population == 0)
        throw InputError(fmt::format("{}: {} trial {} has no row of generation 0", f, m.method, m.trial));
      report::TrialTable t = report::trial_table(std::move(rows), std::move(lines), f, m);
      t.folder = fmt::format("{} ({} trial {})", f, m.method, m.trial);
      out.push_back(std::move(t));
    }
  }
  return out;
}

bool SetVerifyReport::identical() const {
  return !trials.empty() && std::all_of(trials.begin(), trials.end(), [](const SetVerifyLine& l) {
           return !l.golden.empty() && !l.report.divergence;
         });
}

SetVerifyReport verify_run_against_set(const std::string& run_dir, const std::string& set) {
  std::map<std::pair<std::string, int>, const GoldenTrial*> index;
  const std::vector<GoldenTrial> all = golden_set_trials(set);
  for (const GoldenTrial& t : all) index[{t.method, t.trial}] = &t;
  SetVerifyReport rep;
  std::map<std::pair<std::string, int>, bool> in_run;
  for (const std::string& folder : report::find_trial_folders({run_dir})) {
    const runfolder::Manifest m = runfolder::read_manifest((fs::path(folder) / runfolder::kManifestFile).string());
    SetVerifyLine line{folder, m.method, m.trial, "", {}};
    in_run[{m.method, m.trial}] = true;
    if (auto it = index.find({m.method, m.trial}); it != index.end()) {
      line.golden = it->second->file;
      line.report = verify_run(folder, line.golden);
    }
    rep.trials.push_back(std::move(line));
  }
  for (const GoldenTrial& t : all)
    if (!in_run.count({t.method, t.trial})) rep.absent.push_back(t);
  return rep;
}

std::string describe(const SetVerifyReport& r, const std::string& run_dir, const std::string& set) {
  std::string out;
  int same = 0;
  for (const SetVerifyLine& l : r.trials) {
    const std::string who = fmt::format("{} trial {} ({})", l.method, l.trial, l.folder);
    if (l.golden.empty()) {
      out += fmt::format("{}: no golden in {} (not verified)\n", who, set);
      continue;
    }
    if (l.report.divergence) {
      out += fmt::format("{}: DIVERGES from {}: first divergence: {}\n", who, l.golden,
                         describe(*l.report.divergence, "run"));
    } else {
      out += fmt::format("{}: identical to {}\n", who, l.golden);
      ++same;
    }
    for (const std::string& n : l.report.notes) out += "  note: " + n + "\n";
  }
  std::map<std::string, std::vector<int>> absent;
  for (const GoldenTrial& t : r.absent) absent[t.method].push_back(t.trial);
  for (const auto& [method, trials] : absent)
    out += fmt::format("not in {}: {} trial{} {} of the golden set\n", run_dir, method, trials.size() == 1 ? "" : "s",
                       trial_ranges(trials));
  out += fmt::format("{}: {} of {} run trial{} identical to {}\n", r.identical() ? "identical" : "NOT IDENTICAL", same,
                     r.trials.size(), r.trials.size() == 1 ? "" : "s", set);
  return out;
}

}  // namespace erl2d::golden
