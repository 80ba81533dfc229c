// The command line of erl2d (cli/entry.h). main_entry is the only place that turns errors into
// exit codes: 0 success, 2 bad input or usage, 1 runtime failure, 75 stopped before the end with
// the snapshots written (EX_TEMPFAIL of sysexits.h: a scheduler requeues on it; `erl2d resume`
// continues).
#include "cli/entry.h"

#include <fmt/format.h>

#include <cstdio>
#include <exception>

#include "cli/commands.h"
#include "cli/stopped.h"
#include "core/build_info.h"
#include "core/error.h"
#include "nn/isa.h"

namespace erl2d::cli {

int run_command_line(int argc, const char* const* argv, bool usage_errors_throw) {
  CLI::App app{"erl2d: evolution chooses planar bodies, PPO trains their brains, Box2D simulates them; "
               "every run bit-reproducible."};
  // The vector path of nn's kernels, chosen once here (CPUID, or ERL2D_ISA; nn/isa.h). Speed
  // only: every path gives the same bits. A bad ERL2D_ISA is bad input (InputError).
  const char* isa = nn::isa_name(nn::active_isa());
  app.set_version_flag("--version", fmt::format("erl2d {} ({}, {}; isa {})", build::kVersion, build::kCompiler,
                                                build::kFlags, isa));
  app.require_subcommand(1);
  Run run;
  for (const Command& c : command_table()) {
    CLI::App* sub = app.add_subcommand(c.name, c.summary);
    Run r = c.setup(*sub);
    sub->final_callback([&run, r]() { run = r; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (usage_errors_throw && e.get_exit_code() != 0) throw InputError(e.what());
    const int code = app.exit(e);  // prints help or the usage error
    return code == 0 ? 0 : 2;
  }
  return run ? run() : 2;
}

int main_entry(int argc, const char* const* argv) {
  constexpr int kStoppedResumable = 75;  // EX_TEMPFAIL
  try {
    return run_command_line(argc, argv);
  } catch (const Stopped& e) {
    std::fflush(stdout);  // the trials' summaries first
    std::fprintf(stderr, "erl2d: stopped: %s\n", e.what());
    return kStoppedResumable;
  } catch (const InputError& e) {
    std::fprintf(stderr, "erl2d: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "erl2d: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace erl2d::cli
