// erl2d: the command-line entry point. The only place that turns errors into exit codes:
// 0 success, 2 bad input or usage, 1 runtime failure, 75 stopped before the end with the
// snapshots written (EX_TEMPFAIL of sysexits.h: a scheduler requeues on it; `erl2d resume`
// continues).
#include <fmt/format.h>

#include <cstdio>
#include <exception>

#include "cli/commands.h"
#include "cli/stopped.h"
#include "core/build_info.h"
#include "core/error.h"
#include "nn/isa.h"

int main(int argc, char** argv) {
  CLI::App app{"erl2d: evolution chooses planar bodies, PPO trains their brains, Box2D simulates them; "
               "every run bit-reproducible."};
  // The vector path of nn's kernels, chosen once here (CPUID, or ERL2D_ISA; nn/isa.h). Speed
  // only: every path gives the same bits. A bad ERL2D_ISA is bad input.
  const char* isa = nullptr;
  try {
    isa = erl2d::nn::isa_name(erl2d::nn::active_isa());
  } catch (const erl2d::InputError& e) {
    std::fprintf(stderr, "erl2d: error: %s\n", e.what());
    return 2;
  }
  app.set_version_flag("--version", fmt::format("erl2d {} ({}, {}; isa {})", erl2d::build::kVersion,
                                                erl2d::build::kCompiler, erl2d::build::kFlags, isa));
  app.require_subcommand(1);
  erl2d::cli::Run run;
  for (const erl2d::cli::Command& c : erl2d::cli::command_table()) {
    CLI::App* sub = app.add_subcommand(c.name, c.summary);
    erl2d::cli::Run r = c.setup(*sub);
    sub->final_callback([&run, r]() { run = r; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help or the usage error
    return code == 0 ? 0 : 2;
  }
  constexpr int kStoppedResumable = 75;  // EX_TEMPFAIL
  try {
    return run ? run() : 2;
  } catch (const erl2d::cli::Stopped& e) {
    std::fflush(stdout);  // the trials' summaries first
    std::fprintf(stderr, "erl2d: stopped: %s\n", e.what());
    return kStoppedResumable;
  } catch (const erl2d::InputError& e) {
    std::fprintf(stderr, "erl2d: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "erl2d: error: %s\n", e.what());
    return 1;
  }
}
