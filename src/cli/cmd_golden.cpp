// erl2d golden DIR [--write] [--layer NAME]... [--root DIR]: recomputes the layer goldens
// (det_math, rng, physics, terrain-slope, terrain-steps, terrain-rough, ppo_update, train, es_update) and
// compares each with DIR/NAME.csv exactly, or writes them (tools/update-golden). One line per
// layer; exit 1 when any diverges.
#include <fmt/format.h>

#include <filesystem>

#include "cli/commands.h"
#include "golden/golden_text.h"
#include "golden/layers.h"

namespace erl2d::cli {
namespace {

struct GoldenArgs {
  std::string dir;
  std::vector<std::string> layers;  // empty = all
  std::string root;  // empty: DIR/.. when it holds morphologies/ (a checkout, or share/erl2d), else "."
  bool write = false;
};

// The folder holding morphologies/: --root, else the goldens' parent folder when it holds them
// (golden/ of a checkout, or an installed share/erl2d/golden run from any folder), else ".".
std::string source_root(const GoldenArgs& a) {
  if (!a.root.empty()) return a.root;
  std::filesystem::path dir(a.dir);
  if (dir.filename().empty()) dir = dir.parent_path();  // "share/erl2d/golden/"
  std::filesystem::path up = dir.parent_path();
  if (up.empty()) up = ".";
  std::error_code ec;
  return std::filesystem::is_directory(up / "morphologies", ec) ? up.string() : std::string(".");
}

int run_golden(const GoldenArgs& args) {
  GoldenArgs a = args;
  a.root = source_root(args);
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
  sub.add_option("--layer", a->layers, "Only this layer (repeatable): det_math, rng, physics, terrain-slope, terrain-steps, terrain-rough, ppo_update, train, es_update");
  sub.add_option("--root", a->root, "Folder holding morphologies/ (default: DIR/.. when it holds them, else the current folder)");
  return [a] { return run_golden(*a); };
}

}  // namespace erl2d::cli
