// erl2d golden DIR [--write] [--layer NAME]... [--root DIR]: recomputes the layer goldens
// (det_math, rng, physics, ppo_update, train) and compares each with DIR/NAME.csv exactly, or
// writes them (tools/update-golden). One line per layer; exit 1 when any diverges.
#include <fmt/format.h>

#include "cli/commands.h"
#include "golden/golden_text.h"
#include "golden/layers.h"

namespace erl2d::cli {
namespace {

struct GoldenArgs {
  std::string dir;
  std::vector<std::string> layers;  // empty = all
  std::string root = ".";
  bool write = false;
};

int run_golden(const GoldenArgs& a) {
  std::vector<const golden::Layer*> chosen;
  if (a.layers.empty())
    for (const golden::Layer& l : golden::layers()) chosen.push_back(&l);
  else
    for (const std::string& n : a.layers) chosen.push_back(&golden::find_layer(n));
  int status = 0;
  for (const golden::Layer* l : chosen) {
    if (a.write) {
      const std::string file = golden::layer_file(a.dir, *l);
      golden::write_golden(file, l->make(a.root));
      fmt::print("{:<11} wrote {}\n", l->name, file);
      continue;
    }
    const golden::LayerCheck c = golden::check_layer(*l, a.root, a.dir);
    for (const std::string& n : c.notes) fmt::print("{:<11} note: {}\n", l->name, n);
    if (c.divergence) {
      fmt::print("{:<11} DIVERGES from {}: first divergence: {}\n", l->name, c.file, golden::describe(*c.divergence));
      status = 1;
    } else {
      fmt::print("{:<11} identical to {}\n", l->name, c.file);
    }
    std::fflush(stdout);
  }
  return status;
}

}  // namespace

Run setup_golden(CLI::App& sub) {
  auto a = std::make_shared<GoldenArgs>();
  sub.add_option("dir", a->dir, "Folder of the layer goldens (golden/)")->required();
  sub.add_flag("--write", a->write, "Recompute and write the goldens instead of comparing (tools/update-golden)");
  sub.add_option("--layer", a->layers, "Only this layer (repeatable): det_math, rng, physics, ppo_update, train");
  sub.add_option("--root", a->root, "Source tree holding morphologies/ (default: the current folder)");
  return [a] { return run_golden(*a); };
}

}  // namespace erl2d::cli
