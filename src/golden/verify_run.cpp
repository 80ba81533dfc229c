#include "golden/verify_run.h"

#include <fmt/format.h>

#include <set>

#include "core/error.h"
#include "golden/golden_text.h"
#include "golden/trial_golden.h"
#include "runfolder/trial_files.h"

namespace erl2d::golden {
namespace {

// The rows of `s` for one trial (and one generation when generation >= 0), file lines kept.
Section subset(const Section& s, std::int64_t trial, std::int64_t generation) {
  Section out{s.name, s.columns, {}, {}};
  const int gcol = s.column("generation");
  for (std::size_t r = 0; r < s.rows.size(); ++r) {
    if (s.rows[r][0].i != trial) continue;
    if (generation >= 0 && s.rows[r][gcol].i != generation) continue;
    out.rows.push_back(s.rows[r]);
    out.lines.push_back(r < s.lines.size() ? s.lines[r] : 0);
  }
  return out;
}

std::set<std::int64_t> generations_of(const Section& s, std::int64_t trial) {
  std::set<std::int64_t> g;
  const int gcol = s.column("generation");
  for (const auto& row : s.rows)
    if (row[0].i == trial) g.insert(row[gcol].i);
  return g;
}

// The golden's [trials] row for `trial`, or -1.
int trial_row(const Section& trials, std::int64_t trial) {
  for (std::size_t r = 0; r < trials.rows.size(); ++r)
    if (trials.rows[r][0].i == trial) return static_cast<int>(r);
  return -1;
}

}  // namespace

VerifyReport verify_run(const std::string& run_dir, const std::string& golden_file) {
  const GoldenFile golden = read_golden(golden_file, trial_golden_shape());
  const GoldenFile run = read_run(run_dir);
  const Section& gt = golden.sections[0];
  const Section& rt = run.sections[0];
  VerifyReport rep;
  std::vector<std::int64_t> trials;
  if (runfolder::is_trial_folder(run_dir)) {
    const std::int64_t t = rt.rows.at(0)[0].i;
    if (trial_row(gt, t) < 0) {
      std::string have;
      for (const auto& row : gt.rows) have += (have.empty() ? "" : ", ") + std::to_string(row[0].i);
      throw InputError(fmt::format("{}: holds no trial {} (the trial of {}); it holds trial {}", golden_file, t, run_dir,
                                   have.empty() ? "none" : have));
    }
    trials.push_back(t);
  } else {
    for (const auto& row : gt.rows) trials.push_back(row[0].i);
    for (const auto& row : rt.rows)
      if (trial_row(gt, row[0].i) < 0)
        rep.notes.push_back(fmt::format("trial {} of {} is not in {} (not compared)", row[0].i, run_dir, golden_file));
  }
  const std::string gb = golden.meta_value("build"), rb = run.meta_value("build");
  if (gb != rb)
    rep.notes.push_back(fmt::format("the run was made by another build ({}) than the golden ({}): results are still "
                                    "promised identical", rb, gb));
  for (const std::int64_t t : trials) {
    const Section& grow = gt;
    const int gr = trial_row(grow, t), rr = trial_row(rt, t);
    if (rr < 0) {
      Divergence d;
      d.section = "trials";
      d.row = static_cast<std::size_t>(gr);
      d.golden_line = gt.lines.at(gr);
      d.where = {{"trial", std::to_string(t)}};
      d.quantity = "trial";
      d.golden = "present";
      d.actual = fmt::format("missing from {}", run_dir);
      rep.divergence = d;
      return rep;
    }
    ++rep.trials;
    for (std::size_t c = 1; c < gt.columns.size(); ++c)
      if (!cells_equal(gt.rows[gr][c], rt.rows[rr][c], gt.columns[c].kind))
        rep.notes.push_back(fmt::format("{} differs for trial {}: run {}, golden {} ({}:{}){}", gt.columns[c].name, t,
                                        cell_text(rt.rows[rr][c], gt.columns[c].kind),
                                        cell_text(gt.rows[gr][c], gt.columns[c].kind), golden_file, gt.lines.at(gr),
                                        gt.columns[c].name == "config_hash"
                                            ? ": the run used another config, which explains any divergence below"
                                            : ""));
    std::set<std::int64_t> gens = generations_of(golden.sections[1], t);
    for (std::int64_t g : generations_of(run.sections[1], t)) gens.insert(g);
    for (std::int64_t g : generations_of(golden.sections[2], t)) gens.insert(g);
    for (std::int64_t g : generations_of(run.sections[2], t)) gens.insert(g);
    // [gait] is compared where the golden holds it: goldens made before the gait measures lack it.
    const bool golden_has_gait = !subset(golden.sections[4], t, -1).rows.empty();
    for (const std::int64_t g : gens) {
      // Every controller's episodes, the episodes, their gait measures, then the generation's rows.
      for (const std::size_t s : {3u, 2u, 4u, 1u}) {
        if (s == 4 && !golden_has_gait) continue;
        if (auto d = first_divergence(subset(golden.sections[s], t, g), subset(run.sections[s], t, g))) {
          rep.divergence = d;
          return rep;
        }
      }
    }
  }
  return rep;
}

std::string describe(const VerifyReport& r, const std::string& run_dir, const std::string& golden_file) {
  std::string out;
  for (const std::string& n : r.notes) out += "note: " + n + "\n";
  if (r.divergence)
    out += fmt::format("DIVERGES: {} against {}: first divergence: {}\n", run_dir, golden_file,
                       describe(*r.divergence, "run"));
  else
    out += fmt::format("identical: {} matches {} ({} trial{}, every generation and episode)\n", run_dir, golden_file,
                       r.trials, r.trials == 1 ? "" : "s");
  return out;
}

void write_trial_golden(const std::string& run_dir, const std::string& golden_file, const std::string& command) {
  write_golden(golden_file, read_run(run_dir, command));
}

}  // namespace erl2d::golden
