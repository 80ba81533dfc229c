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
  const char* examples;                   // lines ending its --help, one command each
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
Run setup_serve(CLI::App& sub);
Run setup_export_policy(CLI::App& sub);

inline const std::vector<Command>& command_table() {
  static const std::vector<Command> table = {
      {"simulate", "Run one episode of a body under scripted actions; print final x, return, hash", setup_simulate,
       "erl2d simulate morphologies/antwalker.xml --steps 3000 --actions random --seed 7 --json"},
      {"render", "Draw a body (segments, hinges, motors labelled), or a generation as a contact sheet, as SVG",
       setup_render,
       "erl2d render morphologies/antwalker.xml -o antwalker.svg\n  erl2d render runs/smoke/trial_00 --generation 2 -o gen2.svg"},
      {"replay", "Recompute an individual's last episode of a generation from its snapshot; animated SVG", setup_replay,
       "erl2d replay runs/course/trial_00 --generation 19 -o walk.svg"},
      {"export-policy", "Write a generation's trained controller to a policy file, checked bit for bit (erl2d.Policy)",
       setup_export_policy, "erl2d export-policy runs/course/trial_00 --generation 19 -o policy.bin"},
      {"check", "Validate a morphology file (exit 0 if good, 2 with FILE:LINE: message if not)", setup_check,
       "erl2d check morphologies/antwalker.xml"},
      {"run", "Run ERL or RL-only trials from a config; writes generations.csv, bodies, manifest per trial", setup_run,
       "erl2d run configs/smoke.toml --trials 0-1\n  erl2d run configs/thesis-erl.toml --trials 0-19 --threads 2 --set experiment.population=20"},
      {"report", "Aggregate trials into Table 2.1 (Markdown) and Figure 2.3 (SVG)", setup_report,
       "erl2d report runs/thesis-erl runs/thesis-rl-only -o runs/report\n  erl2d report golden/thesis -o runs/published"},
      {"serve", "A read-only page over run folders in the browser: states, curves, bodies, replays, live", setup_serve,
       "erl2d serve runs/course\n  erl2d serve --label baseline=runs/course --label mine=runs/mine --port 8081"},
      {"resume", "Continue interrupted trials from their newest good snapshot, bit-identically", setup_resume,
       "erl2d resume runs/thesis-erl --threads 2\n  mpirun -n 3 erl2d resume runs/thesis-erl --mpi"},
      {"verify", "Compare a run's results with a trial golden exactly; name the first divergence (or write one)", setup_verify,
       "erl2d verify runs/smoke/trial_00 --golden golden/trial-smoke-erl.csv\n  erl2d verify runs/thesis-erl --golden golden/thesis"},
      {"golden", "Recompute the layer goldens (math, RNG, physics, PPO, train) and compare with golden/ (or write them)", setup_golden,
       "erl2d golden golden"},
      {"inspect", "Print a snapshot as JSON (header, counters, individuals)", setup_inspect,
       "erl2d inspect runs/smoke/trial_00/snapshot.bin"},
      {"mutate", "Apply one mutation to a body with a seed; write the mutant, print what changed", setup_mutate,
       "erl2d mutate morphologies/antwalker.xml --seed 3 -o mutant.xml"},
      {"grade", "Course: compare a trial with its golden (PASS or the first difference); exit 0 or 1", setup_grade,
       "erl2d grade runs/course-assignment/trial_00 --golden golden/course/tournament.csv"},
      {"train", "Train a controller with PPO on one body; per episode return, final x, learner hash", setup_train,
       "erl2d train morphologies/antwalker.xml --episodes 5 --seed 1"},
      {"bench", "Speed: env step vs raw Box2D, PPO update and inference vs the PyTorch anchor, in one run", setup_bench,
       "erl2d bench\n  mpirun -n 3 erl2d bench mpi --threads 2"},
  };
  return table;
}

}  // namespace erl2d::cli
