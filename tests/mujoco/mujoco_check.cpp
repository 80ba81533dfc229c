// erl2d_mujoco_check: MuJoCo (Debian's libmujoco-dev, 2.2.2) as the outside check of the body
// format. Every body below is loaded by mj_loadXML from a file exactly as it is, stepped, and
// compared with what erl2d reads from the same file:
//   - the baseline morphologies/antwalker.xml, and the canonical text erl2d writes for it;
//   - every other body of BODIES_DIR (morphologies/: Gymnasium's Hopper, Walker2d and
//     HalfCheetah), as they are and as erl2d rewrites them;
//   - tests/data/bodies/parts.xml (boxes, spheres and capsules), as it is and as erl2d rewrites it;
//   - 500 learned bodies design learning can write (evo::scale_segments, log factors within 0.7);
//   - every body of 1,000 seeded random mutation sequences of each operator that changes shapes
//     (experiment.mutation's default, add-remove-segment, applied kSteps times to the baseline;
//     kRobotSequences more from each Gymnasium robot; and reshape, grow-limb and body-edit with
//     every part shape on, [mutation] part_*_weight = 1 and reshape_box_weight = 1, sequence k
//     starting from the k mod 5-th of the baseline, tests/data/bodies/parts.xml (boxes, spheres
//     and capsules), the Hopper, the Walker2d and the HalfCheetah: 1,000 sequences per robot in
//     all), as erl2d saves them.
// Agreement: MuJoCo's body count, its joints (3 root joints + erl2d's hinges, each hinge by name),
// its actuators (joint, gear, ctrlrange, ctrllimited) and every body's mass (relative 1e-9 of
// morph::solid_body_masses, the 3D masses of the file's solids); for the baseline, the Gymnasium
// bodies and every 250th mutant, also the figures `erl2d check` prints (segments, hinges, motors, the
// 3D mass to its 6 printed decimals).
//
// Usage: erl2d_mujoco_check SOURCE_DIR BODIES_DIR ERL2D SCRATCH_DIR. Exit 0 when every body
// agrees, 1 otherwise (each disagreement printed).
#include <mujoco/mujoco.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "core/det_math.h"
#include "evo/design_scale.h"
#include "evo/registry.h"
#include "morph/mjcf_reader.h"
#include "morph/mjcf_writer.h"
#include "morph/solid_mass.h"
#include "morph/without_locations.h"
#include "sim/model.h"

namespace fs = std::filesystem;
using namespace erl2d;

namespace {

constexpr int kSequences = 1000;    // seeded mutation sequences
constexpr int kRobotSequences = 400;  // add-remove-segment sequences from each Gymnasium robot
constexpr int kSteps = 5;           // mutations per sequence (every intermediate body is checked)
constexpr int kDesignSamples = 500; // bodies of evo::scale_segments (design learning), from every starting body
constexpr int kSimSteps = 200;      // MuJoCo steps per body
constexpr double kMassRel = 1e-9;   // relative mass agreement with MuJoCo
constexpr int kCliEvery = 250;      // every k-th mutant is also checked through `erl2d check`

struct Tally {
  int loaded = 0;        // files MuJoCo loaded and stepped
  int cli_checked = 0;   // of them, also compared with `erl2d check`'s output
  int failures = 0;
  int default_ctrlrange = 0;  // motors of input files without ctrlrange (unbounded in MuJoCo, -1 1 in erl2d)
  double worst_mass_rel = 0;
  void fail(const std::string& what) {
    if (++failures <= 30) fmt::print("FAIL {}\n", what);
  }
};

int count_hinges(const morph::Body& b) {
  int n = b.joint ? 1 : 0;
  for (const morph::Body& c : b.children) n += count_hinges(c);
  return n;
}

struct CheckLine {
  int bodies = -1, hinges = -1, motors = -1;
  double planar_kg = -1, depth = -1, solid_kg = -1;
};

// Runs `erl2d check FILE` and reads its ok line.
bool run_erl2d_check(const std::string& erl2d, const std::string& file, CheckLine& out, std::string& text) {
  const std::string cmd = fmt::format("'{}' check '{}' 2>/dev/null", erl2d, file);
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return false;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) text.append(buf.data(), n);
  if (pclose(p) != 0) return false;
  const auto at = text.find("', ");
  if (at == std::string::npos) return false;
  int links = 0;
  return std::sscanf(text.c_str() + at + 3,
                     "%d segments in %d links, %d hinges, %d motors, %lf kg (planar, depth %lf m), %lf kg", &out.bodies,
                     &links, &out.hinges, &out.motors, &out.planar_kg, &out.depth, &out.solid_kg) == 7;
}

// Loads `file` in MuJoCo, steps it, compares it with `m` (what erl2d read from the same text).
// `as_written` says erl2d wrote the file (canonical text); otherwise it is an input as it is, where
// one documented departure is allowed: a motor without ctrlrange is unbounded in MuJoCo (its
// default ctrllimited is false) and bounded by -1 1 in erl2d (docs/morphology-format.md).
void check_file(const std::string& label, const std::string& file, const morph::Morphology& m, bool as_written,
                bool via_cli, const std::string& erl2d, Tally& t) {
  std::array<char, 1000> err{};
  mjModel* mm = mj_loadXML(file.c_str(), nullptr, err.data(), static_cast<int>(err.size()));
  if (!mm) {
    t.fail(fmt::format("{}: MuJoCo refuses {}: {}", label, file, err.data()));
    return;
  }
  std::unique_ptr<mjModel, void (*)(mjModel*)> model(mm, mj_deleteModel);
  const sim::Model sm = sim::compile(m, sim::SimParams{});
  const int hinges = count_hinges(m.root);
  const int segments = morph::count_segments(m.root);

  if (mm->nbody != segments + 1) t.fail(fmt::format("{}: MuJoCo has {} bodies, erl2d {}", label, mm->nbody - 1, segments));
  if (static_cast<int>(sm.joints.size()) != hinges)
    t.fail(fmt::format("{}: sim has {} hinges, the tree {}", label, sm.joints.size(), hinges));
  int mj_hinges = 0, mj_slides = 0;
  for (int j = 0; j < mm->njnt; ++j) {
    if (mm->jnt_type[j] == mjJNT_HINGE) ++mj_hinges;
    else if (mm->jnt_type[j] == mjJNT_SLIDE) ++mj_slides;
  }
  if (mm->njnt != hinges + 3 || mj_hinges != hinges + 1 || mj_slides != 2)
    t.fail(fmt::format("{}: MuJoCo has {} joints ({} hinges, {} slides), erl2d 3 root joints + {} hinges", label,
                       mm->njnt, mj_hinges, mj_slides, hinges));
  if (mm->nu != static_cast<int>(m.motors.size()))
    t.fail(fmt::format("{}: MuJoCo has {} actuators, erl2d {} motors", label, mm->nu, m.motors.size()));
  for (int u = 0; u < mm->nu && u < static_cast<int>(m.motors.size()); ++u) {
    const morph::Motor& mo = m.motors[static_cast<std::size_t>(u)];
    const char* joint = mj_id2name(mm, mjOBJ_JOINT, mm->actuator_trnid[2 * u]);
    if (!as_written && !mm->actuator_ctrllimited[u] && mo.ctrl_max == 1 && joint && mo.joint == joint &&
        mm->actuator_gear[6 * u] == mo.gear) {
      ++t.default_ctrlrange;  // the departure named above
      continue;
    }
    if (!joint || mo.joint != joint || mm->actuator_gear[6 * u] != mo.gear || !mm->actuator_ctrllimited[u] ||
        mm->actuator_ctrlrange[2 * u] != -mo.ctrl_max || mm->actuator_ctrlrange[2 * u + 1] != mo.ctrl_max)
      t.fail(fmt::format("{}: actuator {} differs: MuJoCo joint {} gear {} ctrlrange {} {} (limited {}), erl2d joint {} "
                         "gear {} ctrl_max {}", label, u, joint ? joint : "?", mm->actuator_gear[6 * u],
                         mm->actuator_ctrlrange[2 * u], mm->actuator_ctrlrange[2 * u + 1],
                         int(mm->actuator_ctrllimited[u]), mo.joint, mo.gear, mo.ctrl_max));
  }
  double mj_total = 0;
  for (int b = 1; b < mm->nbody; ++b) mj_total += mm->body_mass[b];
  for (const morph::SolidBodyMass& b : morph::solid_body_masses(m)) {
    const int id = mj_name2id(mm, mjOBJ_BODY, b.body.c_str());
    if (id < 0) {
      t.fail(fmt::format("{}: MuJoCo has no body '{}'", label, b.body));
      continue;
    }
    const double rel = std::fabs(mm->body_mass[id] - b.mass) / std::fmax(std::fabs(b.mass), 1e-300);
    if (rel > t.worst_mass_rel) t.worst_mass_rel = rel;
    if (!(rel <= kMassRel))
      t.fail(fmt::format("{}: body '{}' mass: MuJoCo {} kg, erl2d {} kg", label, b.body, mm->body_mass[id], b.mass));
  }

  mjData* d = mj_makeData(mm);
  if (!d) {
    t.fail(fmt::format("{}: mj_makeData failed", label));
    return;
  }
  for (int s = 0; s < kSimSteps; ++s) {
    for (int u = 0; u < mm->nu; ++u)
      d->ctrl[u] = mm->actuator_ctrlrange[2 * u + 1] * std::sin(0.05 * s + u);
    mj_step(mm, d);
  }
  bool finite = true;
  for (int q = 0; q < mm->nq; ++q) finite = finite && std::isfinite(d->qpos[q]);
  const int bad = d->warning[mjWARN_BADQACC].number;
  mj_deleteData(d);
  if (!finite || bad) t.fail(fmt::format("{}: {} MuJoCo steps gave a non-finite state", label, kSimSteps));
  ++t.loaded;

  if (!via_cli) return;
  CheckLine c;
  std::string text;
  if (!run_erl2d_check(erl2d, file, c, text)) {
    t.fail(fmt::format("{}: erl2d check {} did not print an ok line: {}", label, file, text));
    return;
  }
  const double printed_tol = 5e-7 + kMassRel * mj_total;
  if (c.bodies != mm->nbody - 1 || c.hinges != mm->njnt - 3 || c.motors != mm->nu ||
      !(std::fabs(c.solid_kg - mj_total) <= printed_tol))
    t.fail(fmt::format("{}: erl2d check says {} bodies, {} hinges, {} motors, {} kg (3D); MuJoCo {}, {}, {}, {:.9f} kg",
                       label, c.bodies, c.hinges, c.motors, c.solid_kg, mm->nbody - 1, mm->njnt - 3, mm->nu, mj_total));
  ++t.cli_checked;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

// The control experiment: without <compiler autolimits="true"/> MuJoCo 2.2 refuses erl2d's
// motors, so this check would catch a writer that dropped it.
void check_refused_without_autolimits(const morph::Morphology& m, const fs::path& scratch, Tally& t) {
  std::string text = morph::write_morphology(m);
  const std::string autolimits = " autolimits=\"true\"";
  const auto at = text.find(autolimits);
  if (at == std::string::npos) {
    t.fail("the canonical text has no autolimits=\"true\"");
    return;
  }
  text.erase(at, autolimits.size());
  const std::string file = (scratch / "without_autolimits.xml").string();
  write_text(file, text);
  std::array<char, 1000> err{};
  mjModel* mm = mj_loadXML(file.c_str(), nullptr, err.data(), static_cast<int>(err.size()));
  if (mm) {
    mj_deleteModel(mm);
    if (mj_version() < 230)
      t.fail("MuJoCo " + std::to_string(mj_version()) + " loaded a body without autolimits: the control is void");
    return;
  }
  fmt::print("control: without autolimits MuJoCo refuses the written baseline: {}\n", err.data());
}

// A body read by erl2d from `file`, checked as it is and as erl2d writes it back.
void check_as_read_and_written(const std::string& label, const std::string& file, const fs::path& scratch,
                               const std::string& erl2d, Tally& t) {
  const morph::Morphology m = morph::read_morphology(file);
  check_file(label, file, m, false, true, erl2d, t);
  const std::string written = (scratch / (fs::path(file).stem().string() + ".written.xml")).string();
  morph::save_morphology(m, written);
  check_file(label + " (as erl2d writes it)", written, morph::read_morphology(written), true, true, erl2d, t);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    fmt::print(stderr, "usage: erl2d_mujoco_check SOURCE_DIR BODIES_DIR ERL2D SCRATCH_DIR\n");
    return 2;
  }
  const fs::path source = argv[1], bodies = argv[2], scratch = argv[4];
  const std::string erl2d = argv[3];
  fs::create_directories(scratch);
  fmt::print("MuJoCo {}\n", mj_version());
  Tally t;
  try {
    const std::string baseline = (source / "morphologies" / "antwalker.xml").string();
    check_as_read_and_written("baseline", baseline, scratch, erl2d, t);
    check_refused_without_autolimits(morph::read_morphology(baseline), scratch, t);

    {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(bodies))
        if (e.path().extension() == ".xml" && e.path().filename() != "antwalker.xml") files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const fs::path& f : files) {
        try {
          (void)morph::read_morphology(f.string());
        } catch (const InputError& e) {
          t.fail(fmt::format("erl2d refuses {}, a body of morphologies/: {}", f.filename().string(), e.what()));
          continue;
        }
        check_as_read_and_written(f.filename().string(), f.string(), scratch, erl2d, t);
      }
    }

    const morph::Morphology base = morph::without_locations(morph::read_morphology(baseline));
    const std::string parts_file = (source / "tests" / "data" / "bodies" / "parts.xml").string();
    check_as_read_and_written("parts", parts_file, scratch, erl2d, t);
    const morph::Morphology parts = morph::without_locations(morph::read_morphology(parts_file));
    // Gymnasium's robots as starting bodies (morphologies/): the shape operators start from each
    // in turn, and the thesis operator (their configs' mutation) gets sequences of its own on them.
    std::vector<morph::Morphology> robots;
    for (const char* robot : {"hopper.xml", "walker2d.xml", "half_cheetah.xml"})
      robots.push_back(morph::without_locations(morph::read_morphology((bodies / robot).string())));
    // The starting body of sequence `seq` of a shape operator: the baseline, parts.xml, then each robot.
    const auto shape_start = [&](int seq) -> const morph::Morphology& {
      const int k = seq % static_cast<int>(2 + robots.size());
      return k == 0 ? base : k == 1 ? parts : robots[static_cast<std::size_t>(k - 2)];
    };
    evo::MutationParams every_shape;  // every part shape a mutation can make
    every_shape.part_box_weight = 1;
    every_shape.part_sphere_weight = 1;
    every_shape.reshape_box_weight = 1;
    const std::string file = (scratch / "mutant.xml").string();
    int mutants = 0;
    // The thesis operator's sequences from the baseline as they always were, then the same
    // operator from each robot (kRobotSequences each), then the shape operators.
    struct Run {
      const char* mutation;                  // operator name
      const morph::Morphology* start;        // every sequence's first body; null: shape_start(seq)
      int sequences;                         // how many
      std::string label;                     // how its bodies are named in messages
    };
    std::vector<Run> runs = {{"add-remove-segment", &base, kSequences, ""}};
    for (std::size_t r = 0; r < robots.size(); ++r)
      runs.push_back({"add-remove-segment", &robots[r], kRobotSequences, "add-remove-segment from " + robots[r].model});
    for (const char* name : {"reshape", "grow-limb", "body-edit"}) runs.push_back({name, nullptr, kSequences, name});
    for (const Run& run : runs) {
      const char* name = run.mutation;
      const auto mutation = evo::make_mutation(name, every_shape);
      const bool thesis = run.label.empty();  // the baseline's thesis sequences: labels as they always were
      int changed = 0, boxes = 0, spheres = 0;
      for (int seq = 0; seq < run.sequences; ++seq) {
        morph::Morphology body = run.start ? *run.start : shape_start(seq);
        for (int step = 0; step < kSteps; ++step) {
          Stream rng = Stream(static_cast<std::uint64_t>(seq), Purpose::kMutation, {static_cast<std::uint64_t>(step)});
          const evo::MutationResult r = mutation->mutate(body, rng, morph::MorphLimits{});
          if (r.description != "no valid mutation") ++changed;
          body = r.child;
          const std::string text = morph::write_morphology(body);  // save_morphology's bytes, without its fsyncs
          if (text.find("type=\"box\"") != std::string::npos) ++boxes;
          if (text.find("type=\"sphere\"") != std::string::npos) ++spheres;
          write_text(file, text);
          const std::string label = thesis ? fmt::format("sequence {} step {}", seq, step)
                                           : fmt::format("{} sequence {} step {}", run.label, seq, step);
          check_file(label, file, morph::read_morphology(file), true, mutants % kCliEvery == 0, erl2d, t);
          ++mutants;
        }
      }
      fmt::print("{}: {} sequences x {} mutations ({} changed the body; {} bodies with a box, {} with a sphere)\n",
                 thesis ? std::string(name) : run.label, run.sequences, kSteps, changed, boxes, spheres);
    }
    // Learned designs (experiment.design_learning): the bodies it writes (best/gen_GGG.xml, the mean
    // body) are evo::scale_segments of a genome with log factors within design.max_log_factor's
    // default, 0.7: here from every starting body with log factors uniform in [-0.7, 0.7]. (A
    // training episode's sample can go further, but is never written.)
    int designs = 0, scaled = 0;
    for (int seq = 0; seq < kDesignSamples; ++seq) {
      const morph::Morphology& start = shape_start(seq);
      Stream rng(static_cast<std::uint64_t>(seq), Purpose::kDesign, {0});
      const double reach = 0.7;
      std::vector<double> factors(2 * static_cast<std::size_t>(morph::count_segments(start.root)));
      for (double& f : factors) f = det::exp(rng.uniform(-reach, reach));
      const evo::ScaledBody s = evo::scale_segments(start, factors, every_shape, morph::MorphLimits{});
      scaled += static_cast<int>(std::count(s.applied.begin(), s.applied.end(), true));
      write_text(file, morph::write_morphology(s.body));
      check_file(fmt::format("design sample {}", seq), file, morph::read_morphology(file), true,
                 designs % kCliEvery == 0, erl2d, t);
      ++designs;
    }
    fmt::print("learned designs: {} scaled bodies ({} sizes changed)\n", designs, scaled);
    fmt::print("{} mutants in all\n", mutants);
  } catch (const std::exception& e) {
    t.fail(fmt::format("error: {}", e.what()));
  }
  fmt::print("{} files loaded and stepped in MuJoCo ({} also through erl2d check); largest relative body-mass "
             "difference {:.3g} (tolerance {:.0e}); {} motors of input files without ctrlrange (unbounded in MuJoCo, "
             "-1 1 in erl2d, as documented); {} disagreements\n",
             t.loaded, t.cli_checked, t.worst_mass_rel, kMassRel, t.default_ctrlrange, t.failures);
  return t.failures == 0 ? 0 : 1;
}
