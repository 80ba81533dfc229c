#pragma once
// The subcommand table of `erl2d`. Each command adds its options to a CLI11 subcommand and
// returns the function that runs it; errors travel as exceptions to main(), which alone exits.
#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace erl2d::cli {

using Run = std::function<int()>;

struct Command {
  const char* name;                       // subcommand name
  const char* summary;                    // one line for `erl2d --help`
  Run (*setup)(CLI::App& sub);            // declares options, returns the runner
};

Run setup_simulate(CLI::App& sub);
Run setup_render(CLI::App& sub);
Run setup_check(CLI::App& sub);
Run setup_bench(CLI::App& sub);
Run setup_train(CLI::App& sub);
Run setup_run(CLI::App& sub);
Run setup_resume(CLI::App& sub);
Run setup_inspect(CLI::App& sub);
Run setup_report(CLI::App& sub);
Run setup_mutate(CLI::App& sub);
Run setup_grade(CLI::App& sub);
Run setup_replay(CLI::App& sub);
Run setup_verify(CLI::App& sub);
Run setup_golden(CLI::App& sub);

inline const std::vector<Command>& command_table() {
  static const std::vector<Command> table = {
      {"simulate", "Run one episode of a body under scripted actions; print final x, return, hash", setup_simulate},
      {"render", "Draw a body (segments, hinges, motors labelled), or a generation as a contact sheet, as SVG",
       setup_render},
      {"replay", "Recompute an individual's last episode of a generation from its snapshot; animated SVG", setup_replay},
      {"check", "Validate a morphology file (exit 0 if good, 2 with FILE:LINE: message if not)", setup_check},
      {"run", "Run ERL or RL-only trials from a config; writes generations.csv, bodies, manifest per trial", setup_run},
      {"report", "Aggregate trials into Table 2.1 (Markdown) and Figure 2.3 (SVG)", setup_report},
      {"resume", "Continue interrupted trials from their newest good snapshot, bit-identically", setup_resume},
      {"verify", "Compare a run's results with a trial golden exactly; name the first divergence (or write one)", setup_verify},
      {"golden", "Recompute the layer goldens (math, RNG, physics, PPO, train) and compare with golden/ (or write them)", setup_golden},
      {"inspect", "Print a snapshot as JSON (header, counters, individuals)", setup_inspect},
      {"mutate", "Apply one mutation to a body with a seed; write the mutant, print what changed", setup_mutate},
      {"grade", "Course: compare a trial with its golden (PASS or the first difference); exit 0 or 1", setup_grade},
      {"train", "Train a controller with PPO on one body; per episode return, final x, learner hash", setup_train},
      {"bench", "Speed: env step vs raw Box2D, PPO update and inference vs the PyTorch anchor, in one run", setup_bench},
  };
  return table;
}

}  // namespace erl2d::cli
