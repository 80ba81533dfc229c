// erl2d verify RUN_DIR --golden FILE|SET | --write-golden FILE [--command TEXT]:
// a run's results (generations.csv, episodes.csv, manifest) against a trial golden, exactly,
// or each of its trials against its golden in a golden set (a folder such as golden/thesis/).
// Exit 0 "identical", 1 with the first divergence (or a trial without a golden), 2 for bad input.
#include <fmt/format.h>

#include <filesystem>

#include "cli/commands.h"
#include "core/error.h"
#include "golden/golden_set.h"
#include "golden/verify_run.h"

namespace erl2d::cli {
namespace {

struct VerifyArgs {
  std::string run_dir;
  std::string golden;
  std::string write_golden;
  std::string command;
};

int run_verify(const VerifyArgs& a) {
  if (a.golden.empty() == a.write_golden.empty())
    throw InputError("verify: give exactly one of --golden FILE (compare) and --write-golden FILE (make one)");
  if (!a.write_golden.empty()) {
    golden::write_trial_golden(a.run_dir, a.write_golden, a.command);
    fmt::print("wrote {} from {}\n", a.write_golden, a.run_dir);
    return 0;
  }
  if (std::filesystem::is_directory(a.golden)) {
    const golden::SetVerifyReport r = golden::verify_run_against_set(a.run_dir, a.golden);
    fmt::print("{}", golden::describe(r, a.run_dir, a.golden));
    return r.identical() ? 0 : 1;
  }
  const golden::VerifyReport r = golden::verify_run(a.run_dir, a.golden);
  fmt::print("{}", golden::describe(r, a.run_dir, a.golden));
  return r.divergence ? 1 : 0;
}

}  // namespace

Run setup_verify(CLI::App& sub) {
  auto a = std::make_shared<VerifyArgs>();
  sub.add_option("run_dir", a->run_dir, "A trial folder (trial_KK) or a run folder holding trial_KK folders")->required();
  sub.add_option("--golden", a->golden, "Trial golden file (golden/trial-*.csv), or a folder of them (golden/thesis): each trial against its own golden");
  sub.add_option("--write-golden", a->write_golden, "Write RUN_DIR's results as a trial golden to this file instead");
  sub.add_option("--command", a->command, "With --write-golden: the command that made the run, recorded in the golden");
  return [a] { return run_verify(*a); };
}

}  // namespace erl2d::cli
