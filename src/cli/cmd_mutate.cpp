// erl2d mutate MORPH --seed S -o OUT [--mutation NAME] [--generation G] [--slot K] [--config FILE]:
// one mutation of a body, written as planar MJCF, with what it did.
//
// The stream is the one a trial with seed S uses for offspring slot K made after generation G,
// Stream(S, Purpose::kMutation, {G}).split(K), so a trial's mutant can be made again by hand
// from its parent's file (the parent's ind_NNNN.xml, the trial's seed, generation and slot).
#include <fmt/format.h>

#include <charconv>

#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/rng.h"
#include "evo/registry.h"
#include "exp/config.h"
#include "morph/mjcf_reader.h"
#include "morph/mjcf_writer.h"
#include "morph/without_locations.h"

namespace erl2d::cli {
namespace {

struct MutateArgs {
  std::string morph;
  std::string out;
  std::string config;
  std::string mutation;  // empty: the config's experiment.mutation
  std::uint64_t seed = 0;
  std::uint64_t generation = 0;
  std::uint64_t slot = 0;
};

int run_mutate(const MutateArgs& a) {
  exp::Config config;
  if (!a.config.empty()) config = exp::load_config(a.config);
  const std::string name = a.mutation.empty() ? config.experiment.mutation : a.mutation;
  const auto mutation = evo::make_mutation(name, config.mutation);
  // As a trial reads its bodies: without file name and line numbers.
  const morph::Morphology parent = morph::without_locations(morph::read_morphology(a.morph, config.morph));
  Stream rng = Stream(a.seed, Purpose::kMutation, {a.generation}).split(a.slot);
  evo::MutationResult r = mutation->mutate(parent, rng, config.morph);
  r.child.description = fmt::format("erl2d mutate: {} by {} with seed {} (generation {}, slot {}): {}.", a.morph, name,
                                    a.seed, a.generation, a.slot, r.description);
  morph::save_morphology(r.child, a.out);
  fmt::print("{}: {}\n", name, r.description);
  fmt::print("parent {}: {} segments, {} motors, hash {}\n", a.morph, morph::count_segments(parent.root),
             parent.motors.size(), hex64(morph::morphology_hash(parent)));
  fmt::print("child  {}: {} segments, {} motors, hash {}\n", a.out, morph::count_segments(r.child.root),
             r.child.motors.size(), hex64(morph::morphology_hash(r.child)));
  return 0;
}

}  // namespace

Run setup_mutate(CLI::App& sub) {
  auto a = std::make_shared<MutateArgs>();
  sub.add_option("morphology", a->morph, "Parent morphology file (planar MJCF)")->required();
  sub.add_option("-o,--output", a->out, "Where to write the mutant (planar MJCF)")->required();
  sub.add_option_function<std::string>(
         "--seed",
         [a](const std::string& text) {
           // Decimal, or hex with 0x as trial seeds are listed (seeds/thesis.txt).
           const bool hex = text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
           const char* b = text.data() + (hex ? 2 : 0);
           const char* e = text.data() + text.size();
           const auto [end, ec] = std::from_chars(b, e, a->seed, hex ? 16 : 10);
           if (ec != std::errc() || end != e || b == e || (!hex && text.size() > 1 && text[0] == '0'))
             throw CLI::ValidationError("--seed", "'" + text + "' is not a decimal integer or 0x hex");
         },
         "Seed of the mutation stream (decimal, or 0x hex such as a trial seed)")
      ->type_name("SEED")
      ->required();
  sub.add_option("--mutation", a->mutation, "Mutation operator by name (default: the config's experiment.mutation, "
                                            "add-remove-segment)");
  add_decimal_option(sub, "--generation", a->generation, "Generation index of the stream (default 0)");
  add_decimal_option(sub, "--slot", a->slot, "Offspring slot of the stream (default 0)");
  sub.add_option("--config", a->config, "TOML config file ([experiment] mutation, [morph] limits, [mutation] settings)");
  return [a] { return run_mutate(*a); };
}

}  // namespace erl2d::cli
