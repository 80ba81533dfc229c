// Config section [mutation] (evo/mutation_params.h): left out of the resolved config while every
// key has its default, written key by key otherwise, read back to the same settings, and every
// key checked (the message names it).
#include <catch2/catch.hpp>

#include <string>

#include "core/error.h"
#include "exp/config.h"

using namespace erl2d;
using Catch::Contains;

namespace {

std::string mutation_config_error(const std::string& text) {
  try {
    exp::parse_config(text, "c.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("[mutation] is left out of the resolved config at its defaults", "[exp][config][mutation]") {
  const exp::Config plain;
  CHECK(exp::to_toml(plain).find("[mutation]") == std::string::npos);
  // Stating a default changes neither the text nor the hash.
  const exp::Config stated = exp::parse_config("[mutation]\nscale_min = 0.8\ndraws = 8\n", "c.toml");
  CHECK(exp::to_toml(stated) == exp::to_toml(plain));
  CHECK(exp::config_hash(stated) == exp::config_hash(plain));
}

TEST_CASE("[mutation] keys that differ are written, between [morph] and [snapshots], and read back",
          "[exp][config][mutation]") {
  const exp::Config c = exp::parse_config(
      "[experiment]\nmutation = \"body-edit\"\n[mutation]\npart_box_weight = 2\nlimb_length = 0.3\n", "c.toml");
  CHECK(c.mutation.part_box_weight == 2);
  CHECK(c.mutation.limb_length == 0.3);
  const std::string text = exp::to_toml(c);
  CHECK_THAT(text, Contains("max_file_bytes = 4194304\n\n[mutation]\nlimb_length = 0.3\npart_box_weight = 2\n\n[snapshots]"));
  const exp::Config back = exp::parse_config(text, "resolved.toml");
  CHECK(back.mutation == c.mutation);
  CHECK(exp::config_hash(back) == exp::config_hash(c));
  CHECK(exp::config_hash(c) != exp::config_hash(exp::Config{}));
  // --set reaches the section like any other.
  const exp::Config set = exp::parse_config("", "c.toml", {"mutation.grow_weight=3"});
  CHECK(set.mutation.grow_weight == 3);
}

TEST_CASE("every [mutation] key is checked", "[exp][config][mutation]") {
  CHECK_THAT(mutation_config_error("[mutation]\nscale_min = 2\n"), Contains("c.toml: config key mutation.scale_min: must be in [0.1, 1]"));
  CHECK_THAT(mutation_config_error("[mutation]\nscale_max = 0.9\n"), Contains("config key mutation.scale_max"));
  CHECK_THAT(mutation_config_error("[mutation]\nlength_min = 0.5\nlength_max = 0.4\n"),
             Contains("config key mutation.length_max: must be >= mutation.length_min"));
  CHECK_THAT(mutation_config_error("[mutation]\nradius_min = 0.001\n"), Contains("config key mutation.radius_min"));
  CHECK_THAT(mutation_config_error("[mutation]\nrange_max = 200\n"), Contains("config key mutation.range_max"));
  CHECK_THAT(mutation_config_error("[mutation]\ngear_min = -1\n"), Contains("config key mutation.gear_min"));
  CHECK_THAT(mutation_config_error("[mutation]\nreshape_gear_weight = -1\n"), Contains("config key mutation.reshape_gear_weight"));
  CHECK_THAT(mutation_config_error("[mutation]\nreshape_length_weight = 0\nreshape_thickness_weight = 0\n"
                          "reshape_range_weight = 0\nreshape_gear_weight = 0\n"),
             Contains("may not all be 0"));
  CHECK_THAT(mutation_config_error("[mutation]\nlimb_length = 2\n"), Contains("config key mutation.limb_length"));
  CHECK_THAT(mutation_config_error("[mutation]\nlimb_radius = 0.5\n"), Contains("config key mutation.limb_radius"));
  CHECK_THAT(mutation_config_error("[mutation]\nlimb_torso_probability = 1.5\n"), Contains("config key mutation.limb_torso_probability"));
  CHECK_THAT(mutation_config_error("[mutation]\nlimb_two_segment_probability = -0.1\n"),
             Contains("config key mutation.limb_two_segment_probability"));
  CHECK_THAT(mutation_config_error("[mutation]\npart_capsule_weight = 0\n"), Contains("config key mutation.part_capsule_weight"));
  CHECK_THAT(mutation_config_error("[mutation]\npart_sphere_weight = nan\n"), Contains("config key mutation.part_sphere_weight"));
  CHECK_THAT(mutation_config_error("[mutation]\nadd_weight = 0\nremove_weight = 0\nreshape_weight = 0\ngrow_weight = 0\n"),
             Contains("config key mutation.add_weight"));
  CHECK_THAT(mutation_config_error("[mutation]\ndraws = 0\n"), Contains("config key mutation.draws: must be in [1, 64]"));
  CHECK_THAT(mutation_config_error("[mutation]\ndraws = 1.5\n"), Contains("c.toml:2: config key mutation.draws must be an integer"));
  CHECK_THAT(mutation_config_error("[mutation]\nsize = 1\n"), Contains("c.toml:2: unknown config key mutation.size"));
  CHECK_THAT(mutation_config_error("[experiment]\nmutation = \"reshap\"\n"),
             Contains("known mutations: add-remove-segment, reshape, grow-limb, body-edit, motor-strength"));
}

TEST_CASE("a plug-in mutation reads its own section [mutation.NAME], unset, nothing is written", "[exp][config][mutation]") {
  const std::string base = "[experiment]\nmutation = \"motor-strength\"\n";
  const exp::Config plain = exp::parse_config(base, "c.toml");
  CHECK(exp::to_toml(plain).find("[mutation") == std::string::npos);
  // A default stated changes neither text nor hash.
  const exp::Config stated = exp::parse_config(base + "[mutation.motor-strength]\nstronger = 1.25\n", "c.toml");
  CHECK(exp::to_toml(stated) == exp::to_toml(plain));
  CHECK(exp::config_hash(stated) == exp::config_hash(plain));
  // A value that differs is written, read back, and reaches the operator.
  const exp::Config c = exp::parse_config(base + "[mutation.motor-strength]\nstronger = 1.5\n", "c.toml");
  CHECK(c.mutation.plugin.at("stronger") == 1.5);
  const std::string text = exp::to_toml(c);
  CHECK_THAT(text, Contains("[mutation.motor-strength]\nstronger = 1.5\n"));
  CHECK(exp::parse_config(text, "back.toml").mutation == c.mutation);
  CHECK(exp::config_hash(c) != exp::config_hash(plain));
  // --set reaches it too.
  const exp::Config set = exp::parse_config(base, "c.toml", {"mutation.motor-strength.stronger=1.5"});
  CHECK(exp::to_toml(set) == text);
}

TEST_CASE("a plug-in section is checked key by key, naming the key, the line and the range", "[exp][config][mutation]") {
  const std::string base = "[experiment]\nmutation = \"motor-strength\"\n";
  CHECK_THAT(mutation_config_error(base + "[mutation.motor-strength]\nstrong = 1.5\n"),
             Contains("c.toml:4: unknown config key mutation.motor-strength.strong (mutation 'motor-strength' reads: "
                      "stronger, weaker)"));
  CHECK_THAT(mutation_config_error(base + "[mutation.motor-strength]\nweaker = 2\n"),
             Contains("c.toml:4: config key mutation.motor-strength.weaker must be in [0.25, 1]"));
  CHECK_THAT(mutation_config_error(base + "[mutation.motor-strength]\nweaker = \"half\"\n"),
             Contains("config key mutation.motor-strength.weaker must be a number"));
  CHECK_THAT(mutation_config_error("[mutation.motor-strength]\nstronger = 1.5\n"),
             Contains("is for mutation 'motor-strength', but experiment.mutation is 'add-remove-segment'"));
  CHECK_THAT(mutation_config_error("[experiment]\nmutation = \"reshape\"\n[mutation.reshape]\nx = 1\n"),
             Contains("mutation 'reshape' has no config section of its own"));
}
