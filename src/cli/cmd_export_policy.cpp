// erl2d export-policy RUN_DIR --generation G [--individual I] [--controller K] [-o policy.bin]:
// generation G's individual (default its best) with its controller as it stands at the end of G's
// evaluation, recomputed from the snapshot of the start of G and checked against the record bit
// for bit (picture/trained_controller.h), into a policy file (io/policy_file.h) that
// erl2d.Policy.load_file reads. Default out/policy_genG.bin.
#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "cli/figure_files.h"
#include "core/hash.h"
#include "core/file_io.h"
#include "core/error.h"
#include "picture/trained_controller.h"
#include "picture/trial_folder.h"

namespace erl2d::cli {
namespace {

struct ExportArgs {
  std::string dir, out;
  int generation = 0, trial = 0, controller = -1;
  std::int64_t individual = -1;
};

int run_export(const ExportArgs& a) {
  if (!a.out.empty() && lowercase_extension(a.out) != ".bin")
    throw InputError(fmt::format("-o {}: a policy file is NAME.bin", a.out));
  const std::string out = picture_path(a.out, fmt::format("policy_gen{}.bin", a.generation));
  const std::string dir = picture::resolve_trial_folder(a.dir, a.trial);
  const io::PolicyFile p = picture::trained_controller({dir, a.generation, a.individual, a.controller, 1});
  io::write_policy_file(out, p);
  fmt::print("wrote {}: {} ({} observations, {} actions, {} episodes learned); learner hash {}, equal to the "
             "trial's record bit for bit\n",
             out, p.source, p.learner.obs_dim, p.learner.act_dim, p.learner.episodes,
             hex64(rl::hash_learner_state(p.learner)));
  return 0;
}

}  // namespace

Run setup_export_policy(CLI::App& sub) {
  auto a = std::make_shared<ExportArgs>();
  sub.add_option("run", a->dir, "Trial folder (or a run folder with --trial)")->required();
  add_decimal_option(sub, "--generation", a->generation, "Generation whose evaluation trained the controller", 0,
                     1000000)
      ->required();
  add_decimal_option(sub, "--individual", a->individual, "Individual id (default: the generation's best)",
                     std::int64_t{0}, std::numeric_limits<std::int64_t>::max());
  add_decimal_option(sub, "--controller", a->controller,
                     "With several controllers per body: which one (default: the individual's best)", 0, 15);
  add_decimal_option(sub, "--trial", a->trial, "Trial index when RUN is a run folder (default 0)", 0, 99);
  sub.add_option("-o,--output", a->out, "Policy file to write, NAME.bin (default out/policy_genG.bin)");
  return [a] { return run_export(*a); };
}

}  // namespace erl2d::cli
