// The command line of erl2d (cli/entry.h). main_entry is the only place that turns errors into
// exit codes: 0 success, 2 bad input or usage, 1 runtime failure, 75 stopped before the end with
// the snapshots written (EX_TEMPFAIL of sysexits.h: a scheduler requeues on it; `erl2d resume`
// continues).
//
// ERL2D_CHECK_ARGS=1 in the environment: parse the command line, run nothing, return 0 when it
// parses (2 when not). The README test uses it to check every command the README shows.
#include "cli/entry.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "cli/commands.h"
#include "cli/stopped.h"
#include "core/build_info.h"
#include "core/closest_word.h"
#include "core/build_stamp.h"
#include "core/error.h"
#include "nn/isa.h"

namespace {

// "unknown subcommand 'rn' (did you mean 'run'?)"; the suggestion only when it is close.
std::string unknown_subcommand(std::string_view word) {
  std::vector<std::string> names;
  for (const erl2d::cli::Command& c : erl2d::cli::command_table()) names.push_back(c.name);
  const std::optional<std::string> close = erl2d::closest_word(word, names);
  return fmt::format("unknown subcommand '{}'{}; `erl2d --help` lists them", word,
                     close ? fmt::format(" (did you mean '{}'?)", *close) : "");
}

// A usage error: printed with the erl2d: error: prefix (exit 2).
// CLI11's messages in erl2d's form, "WHAT: what is wrong": "--generation is required" ->
// "--generation: required, not given"; "config is required" -> "CONFIG: required, not given" (a
// positional argument by its name in the help); "--trials: 1 required TEXT missing" -> "--trials:
// needs a value". Others as CLI11 words them.
std::string parse_error_text(const CLI::ParseError& e) {
  const std::string what = e.what();
  const std::string required = " is required";
  if (dynamic_cast<const CLI::RequiredError*>(&e) && what.size() > required.size() &&
      what.compare(what.size() - required.size(), required.size(), required) == 0 &&
      what.find(' ') == what.size() - required.size()) {
    std::string name = what.substr(0, what.size() - required.size());
    if (name.rfind('-', 0) != 0) std::transform(name.begin(), name.end(), name.begin(), ::toupper);
    return name + ": required, not given";
  }
  const std::size_t colon = what.find(": ");
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) && what.rfind('-', 0) == 0 && colon != std::string::npos &&
      what.find(" required ", colon) != std::string::npos && what.size() > 8 &&
      what.compare(what.size() - 8, 8, " missing") == 0)
    return what.substr(0, colon) + ": needs a value";
  return what;
}

int usage_error(const std::string& message, const std::string& help_command) {
  std::fprintf(stderr, "erl2d: error: %s\nRun `%s --help` for the options.\n", message.c_str(), help_command.c_str());
  return 2;
}

}  // namespace

namespace erl2d::cli {

int run_command_line(int argc, const char* const* argv) {
  CLI::App app{"erl2d: evolution chooses planar bodies, PPO trains their brains, Box2D simulates them; "
               "every run bit-reproducible."};
  app.name("erl2d");
  // The vector path of nn's kernels, chosen once here (CPUID, or ERL2D_ISA; nn/isa.h). Speed
  // only: every path gives the same bits. A bad ERL2D_ISA is bad input (InputError).
  const char* isa = nn::isa_name(nn::active_isa());
  app.set_version_flag("--version", fmt::format("erl2d {} (commit {}; {}, {}; isa {})", build::kVersion,
                                                build::source_stamp(), build::kCompiler, build::kFlags, isa));
  app.require_subcommand(0, 1);
  app.option_defaults()->always_capture_default();  // every option's help shows its default
  app.footer("\nExamples:\n  erl2d run configs/smoke.toml --trials 0-1\n  erl2d report runs/smoke -o runs/report\n"
             "`erl2d SUBCOMMAND --help` shows a subcommand's options and examples.");
  Run run;
  for (const Command& c : command_table()) {
    CLI::App* sub = app.add_subcommand(c.name, c.summary);
    sub->footer(fmt::format("\nExamples:\n  {}\n", c.examples));
    Run r = c.setup(*sub);
    sub->final_callback([&run, r]() { run = r; });
  }
  if (argc > 1 && argv[1][0] != '-') {
    const std::string_view word = argv[1];
    const auto& table = command_table();
    if (std::none_of(table.begin(), table.end(), [&](const Command& c) { return word == c.name; }))
      return usage_error(unknown_subcommand(word), "erl2d");
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    return app.exit(CLI::CallForHelp());
  } catch (const CLI::CallForAllHelp&) {
    return app.exit(CLI::CallForAllHelp());
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ExtrasError& e) {
    // An unknown option: named, with the option that was likely meant (CLI11 lists the leftovers only).
    std::string where = "erl2d";
    const CLI::App* sub = &app;
    for (const CLI::App* s : app.get_subcommands()) where += " " + s->get_name(), sub = s;
    for (const std::string& extra : sub->remaining(true)) {
      if (extra.size() < 2 || extra[0] != '-') continue;
      const std::string flag = extra.substr(0, extra.find('='));
      std::vector<std::string> known;
      for (const CLI::Option* o : sub->get_options())
        for (const std::string& n : o->get_lnames()) known.push_back("--" + n);
      const std::optional<std::string> close = closest_word(flag, known);
      return usage_error(fmt::format("unknown option {}{}", flag, close ? fmt::format(" (did you mean {}?)", *close) : ""),
                         where);
    }
    return usage_error(e.what(), where);
  } catch (const CLI::ParseError& e) {
    std::string where = "erl2d";
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    return usage_error(parse_error_text(e), where);
  }
  if (!run) {  // bare `erl2d`: what there is to run
    std::fputs(app.help().c_str(), stderr);
    std::fputs("erl2d: error: a subcommand is required (one of the above)\n", stderr);
    return 2;
  }
  if (const char* check = std::getenv("ERL2D_CHECK_ARGS"); check && std::string_view(check) == "1") return 0;
  return run();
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
