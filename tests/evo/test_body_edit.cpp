// The combined operator "body-edit" (src/evo/body_edit.h): every edit is reached, weights turn
// edits off, the same parent and stream state give the same bytes, every mutant is valid.
#include <catch2/catch.hpp>

#include <map>
#include <string>

#include "core/rng.h"
#include "evo/add_remove_segment.h"
#include "evo/registry.h"
#include "evo/segment_geometry.h"
#include "evo_test_support.h"
#include "morph/mjcf_reader.h"
#include "morph/mjcf_writer.h"
#include "morph/validate.h"

using namespace erl2d;
using evo::MutationParams;

namespace {

// The edit a description names: "add", "remove", "reshape", "grow" or "no valid mutation".
std::string edit_of(const std::string& description) {
  if (description == "no valid mutation") return description;
  return description.substr(0, description.find(' '));
}

}  // namespace

TEST_CASE("body-edit reaches every edit and every part shape along a chain of mutants", "[evo][mutation][body-edit]") {
  MutationParams p;
  p.part_box_weight = 1;
  p.part_sphere_weight = 1;
  p.reshape_box_weight = 1;
  const auto op = evo::make_mutation("body-edit", p);
  CHECK(op->name() == "body-edit");
  std::map<std::string, int> edits;
  std::map<std::string, int> shapes;
  morph::Morphology body = evo_test::antwalker();
  for (std::uint64_t i = 0; i < 300; ++i) {
    Stream a(77, Purpose::kMutation, {i}), b(77, Purpose::kMutation, {i});
    const evo::MutationResult r = op->mutate(body, a, {});
    const std::string text = morph::write_morphology(r.child);
    CHECK(text == morph::write_morphology(op->mutate(body, b, {}).child));
    CHECK(a.state() == b.state());
    CHECK_NOTHROW(morph::validate(r.child, {}));
    CHECK(morph::write_morphology(morph::parse_morphology(text, "mutant.xml")) == text);
    CHECK(evo::lowest_point(r.child) == Approx(evo::kRestClearance).margin(1e-12));
    CHECK(!r.child.motors.empty());
    ++edits[edit_of(r.description)];
    for (const char* s : {"(capsule", "(box", "(sphere", "box)", "sphere)", "capsule)", "-> box"})
      if (r.description.find(s) != std::string::npos) ++shapes[s];
    // Older motors keep their place in the action order when the body grows.
    if (edit_of(r.description) == "add" || edit_of(r.description) == "grow")
      for (std::size_t k = 0; k < body.motors.size(); ++k) CHECK(r.child.motors[k] == body.motors[k]);
    body = r.child;
  }
  for (const char* e : {"add", "remove", "reshape", "grow"}) {
    INFO(e);
    CHECK(edits[e] > 10);
  }
  CHECK(shapes["-> box"] > 0);
  CHECK(shapes["(box"] + shapes["box)"] > 0);
  CHECK(shapes["(sphere"] + shapes["sphere)"] > 0);
}

TEST_CASE("body-edit never makes an edit of weight 0", "[evo][mutation][body-edit]") {
  MutationParams p;
  p.add_weight = 0;
  p.remove_weight = 0;
  p.grow_weight = 0;
  const auto op = evo::make_mutation("body-edit", p);
  for (std::uint64_t i = 0; i < 40; ++i) {
    Stream rng(3, Purpose::kMutation, {i});
    const std::string e = edit_of(op->mutate(evo_test::antwalker(), rng, {}).description);
    CHECK((e == "reshape" || e == "no valid mutation"));
  }
}

TEST_CASE("the thesis' operator and the plug-ins ignore [mutation]", "[evo][mutation][body-edit]") {
  MutationParams p;
  p.scale_min = 0.5;
  p.add_weight = 0;
  for (const char* name : {"add-remove-segment", "motor-strength"}) {
    const auto plain = evo::make_mutation(name), with = evo::make_mutation(name, p);
    for (std::uint64_t i = 0; i < 10; ++i) {
      Stream a(1, Purpose::kMutation, {i}), b(1, Purpose::kMutation, {i});
      CHECK(morph::write_morphology(plain->mutate(evo_test::antwalker(), a, {}).child) ==
            morph::write_morphology(with->mutate(evo_test::antwalker(), b, {}).child));
    }
  }
}
