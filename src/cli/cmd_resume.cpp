// erl2d resume DIR [--threads N] [--stop-after G] [--stop-after-episodes E]: continue trials from their newest good snapshot.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "cli/trial_runner.h"
#include "core/error.h"
#include "exp/evaluation.h"
#include "exp/trial.h"
#include "io/snapshot_file.h"

namespace erl2d::cli {
namespace {

struct ResumeArgs {
  std::string dir;
  int threads = 1;
  StopOptions stop;
};

int run_resume(const ResumeArgs& a) {
  namespace fs = std::filesystem;
  // DIR is a trial folder, or a run folder whose trial_* folders are resumed in name order.
  std::vector<std::string> dirs;
  if (io::has_snapshot(a.dir)) {
    dirs.push_back(a.dir);
  } else {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(a.dir, ec))
      if (e.is_directory() && e.path().filename().string().rfind("trial_", 0) == 0 && io::has_snapshot(e.path().string()))
        dirs.push_back(e.path().string());
    if (ec) throw InputError(fmt::format("{}: cannot read the folder: {}", a.dir, ec.message()));
    std::sort(dirs.begin(), dirs.end());
  }
  if (dirs.empty())
    throw InputError(fmt::format("{}: no snapshot here (expected {} in a trial folder, or trial_* folders with one)",
                                 a.dir, io::kSnapshotFile));
  const exp::StopRule stop = stop_rule(a.stop);
  exp::ThreadDispatcher dispatcher(a.threads);
  for (const std::string& dir : dirs) {
    if (stop.requested->load()) break;
    const std::string name = fs::path(dir).filename().string();
    const int trial = name.rfind("trial_", 0) == 0 ? std::atoi(name.c_str() + 6) : 0;
    resume_displayed(trial, dir, dispatcher, stop, a.threads);
  }
  return 0;
}

}  // namespace

Run setup_resume(CLI::App& sub) {
  auto a = std::make_shared<ResumeArgs>();
  sub.add_option("dir", a->dir, "A trial folder with snapshot.bin, or a run folder of trial_* folders")->required();
  add_decimal_option(sub, "--threads", a->threads, "Worker threads (may differ from the original run)", 1, 1024);
  add_stop_options(sub, a->stop);
  return [a] { return run_resume(*a); };
}

}  // namespace erl2d::cli
