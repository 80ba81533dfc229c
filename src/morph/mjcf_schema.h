#pragma once
// What erl2d does with each MJCF element and attribute it knows: the table behind the reader's
// "unknown element/attribute" errors and the accepted-but-ignored warnings
// (docs/morphology-format.md prints the same table for users).
#include <span>
#include <string_view>

namespace erl2d::morph {

enum class AttrKind {
  kMapped,    // read into the tree, or checked (coordinate="local", ref="0", identity rotations)
  kCosmetic,  // no effect on physics (colours, groups, user data): ignored silently
  kIgnored,   // MuJoCo solver/actuation detail Box2D does not model: ignored with one warning
  kRefused,   // changes physics in a way erl2d cannot follow: an error that says what to do
};

struct AttrRule {
  std::string_view element;    // MJCF element name; "option" rules use attribute "*"
  std::string_view attribute;
  AttrKind kind;
  std::string_view why;        // for kIgnored and kRefused: the reason shown to the user
};

// The rule for an attribute of an element, or nullptr when the attribute is unknown there.
const AttrRule* find_attribute_rule(std::string_view element, std::string_view attribute);

// Every rule, in table order (for documentation and tests).
std::span<const AttrRule> attribute_rules();

enum class ElemKind {
  kCosmetic,  // skipped with everything inside it (visual, asset, sensor, ...)
  kRefused,   // changes physics and has no planar equivalent: an error
};

struct ElemRule {
  std::string_view name;
  ElemKind kind;
  std::string_view why;  // for kRefused: the reason shown to the user
};

// The rule for an element the reader does not interpret itself, or nullptr when unknown.
const ElemRule* find_element_rule(std::string_view name);

std::span<const ElemRule> element_rules();

}  // namespace erl2d::morph
