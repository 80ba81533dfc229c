#include "morph/mjcf_schema.h"

#include <array>

namespace erl2d::morph {

namespace {

using K = AttrKind;

constexpr std::string_view kSolver = "a MuJoCo solver detail that erl2d's Box2D physics does not model";
constexpr std::string_view kStep = "erl2d's [sim] config governs the simulation step and world";
constexpr std::string_view kClass =
    "default classes are not supported: put the attribute values on the element itself or in "
    "the top-level <default>";

constexpr std::array kAttributes = {
    AttrRule{"mujoco", "model", K::kMapped, ""},

    AttrRule{"compiler", "angle", K::kMapped, ""},
    AttrRule{"compiler", "coordinate", K::kMapped, ""},
    AttrRule{"compiler", "settotalmass", K::kMapped, ""},
    // Either value reads the same: a file MuJoCo accepts with autolimits="false" states
    // limited= wherever it gives a range, and then limited="auto" never decides anything.
    AttrRule{"compiler", "autolimits", K::kMapped, ""},
    AttrRule{"compiler", "inertiafromgeom", K::kIgnored, "erl2d always computes mass from the geoms"},
    AttrRule{"compiler", "eulerseq", K::kCosmetic, ""},  // only identity euler rotations are read
    AttrRule{"compiler", "meshdir", K::kCosmetic, ""},
    AttrRule{"compiler", "texturedir", K::kCosmetic, ""},
    AttrRule{"compiler", "assetdir", K::kCosmetic, ""},
    AttrRule{"compiler", "strippath", K::kCosmetic, ""},
    AttrRule{"compiler", "discardvisual", K::kCosmetic, ""},

    AttrRule{"option", "*", K::kIgnored, kStep},

    AttrRule{"default", "class", K::kMapped, ""},  // only "main", the top level's own name

    AttrRule{"worldbody", "childclass", K::kRefused, kClass},

    AttrRule{"body", "name", K::kMapped, ""},
    AttrRule{"body", "pos", K::kMapped, ""},
    AttrRule{"body", "quat", K::kMapped, ""},
    AttrRule{"body", "axisangle", K::kMapped, ""},
    AttrRule{"body", "euler", K::kMapped, ""},
    AttrRule{"body", "xyaxes", K::kMapped, ""},
    AttrRule{"body", "zaxis", K::kMapped, ""},
    AttrRule{"body", "user", K::kCosmetic, ""},
    AttrRule{"body", "childclass", K::kRefused, kClass},
    AttrRule{"body", "mocap", K::kRefused, "mocap bodies are driven from outside the simulation; erl2d has none"},
    AttrRule{"body", "gravcomp", K::kRefused, "gravity compensation is not modelled"},

    AttrRule{"joint", "name", K::kMapped, ""},
    AttrRule{"joint", "type", K::kMapped, ""},
    AttrRule{"joint", "axis", K::kMapped, ""},
    AttrRule{"joint", "pos", K::kMapped, ""},
    AttrRule{"joint", "range", K::kMapped, ""},
    AttrRule{"joint", "limited", K::kMapped, ""},
    AttrRule{"joint", "ref", K::kMapped, ""},
    AttrRule{"joint", "armature", K::kIgnored, kSolver},
    AttrRule{"joint", "damping", K::kIgnored, kSolver},
    AttrRule{"joint", "stiffness", K::kIgnored, kSolver},
    AttrRule{"joint", "springref", K::kIgnored, kSolver},
    AttrRule{"joint", "frictionloss", K::kIgnored, kSolver},
    AttrRule{"joint", "solimplimit", K::kIgnored, kSolver},
    AttrRule{"joint", "solreflimit", K::kIgnored, kSolver},
    AttrRule{"joint", "solimpfriction", K::kIgnored, kSolver},
    AttrRule{"joint", "solreffriction", K::kIgnored, kSolver},
    AttrRule{"joint", "margin", K::kIgnored, kSolver},
    AttrRule{"joint", "group", K::kCosmetic, ""},
    AttrRule{"joint", "user", K::kCosmetic, ""},
    AttrRule{"joint", "class", K::kRefused, kClass},

    AttrRule{"geom", "name", K::kMapped, ""},
    AttrRule{"geom", "type", K::kMapped, ""},
    AttrRule{"geom", "size", K::kMapped, ""},
    AttrRule{"geom", "fromto", K::kMapped, ""},
    AttrRule{"geom", "pos", K::kMapped, ""},
    AttrRule{"geom", "quat", K::kMapped, ""},
    AttrRule{"geom", "axisangle", K::kMapped, ""},
    AttrRule{"geom", "euler", K::kMapped, ""},
    AttrRule{"geom", "xyaxes", K::kMapped, ""},
    AttrRule{"geom", "zaxis", K::kMapped, ""},
    AttrRule{"geom", "density", K::kMapped, ""},
    AttrRule{"geom", "friction", K::kMapped, ""},
    AttrRule{"geom", "rgba", K::kCosmetic, ""},
    AttrRule{"geom", "material", K::kCosmetic, ""},
    AttrRule{"geom", "group", K::kCosmetic, ""},
    AttrRule{"geom", "user", K::kCosmetic, ""},
    AttrRule{"geom", "contype", K::kIgnored, "parts of one erl2d robot never collide with each other, only with the ground"},
    AttrRule{"geom", "conaffinity", K::kIgnored, "parts of one erl2d robot never collide with each other, only with the ground"},
    AttrRule{"geom", "condim", K::kIgnored, kSolver},
    AttrRule{"geom", "margin", K::kIgnored, kSolver},
    AttrRule{"geom", "gap", K::kIgnored, kSolver},
    AttrRule{"geom", "solimp", K::kIgnored, kSolver},
    AttrRule{"geom", "solref", K::kIgnored, kSolver},
    AttrRule{"geom", "solmix", K::kIgnored, kSolver},
    AttrRule{"geom", "priority", K::kIgnored, kSolver},
    AttrRule{"geom", "mass", K::kRefused, "erl2d computes mass from density: give density instead"},
    AttrRule{"geom", "class", K::kRefused, kClass},

    AttrRule{"motor", "name", K::kMapped, ""},
    AttrRule{"motor", "joint", K::kMapped, ""},
    AttrRule{"motor", "gear", K::kMapped, ""},
    AttrRule{"motor", "ctrlrange", K::kMapped, ""},
    AttrRule{"motor", "ctrllimited", K::kIgnored, "erl2d always bounds the control by ctrlrange (default -1 1)"},
    AttrRule{"motor", "group", K::kCosmetic, ""},
    AttrRule{"motor", "user", K::kCosmetic, ""},
    AttrRule{"motor", "class", K::kRefused, kClass},
    AttrRule{"motor", "tendon", K::kRefused, "a motor must drive a hinge given by joint=\"...\""},
    AttrRule{"motor", "site", K::kRefused, "a motor must drive a hinge given by joint=\"...\""},
    AttrRule{"motor", "body", K::kRefused, "a motor must drive a hinge given by joint=\"...\""},
};

using E = ElemKind;
constexpr std::string_view kNoPlanar = "it changes the physics and erl2d's planar model has no equivalent; remove it";
constexpr std::string_view kActuator = "erl2d drives hinges with <motor> only; use <motor joint=\"...\" gear=\"...\">";

constexpr std::array kElements = {
    ElemRule{"light", E::kCosmetic, ""},
    ElemRule{"camera", E::kCosmetic, ""},
    ElemRule{"site", E::kCosmetic, ""},
    ElemRule{"visual", E::kCosmetic, ""},
    ElemRule{"asset", E::kCosmetic, ""},
    ElemRule{"texture", E::kCosmetic, ""},
    ElemRule{"material", E::kCosmetic, ""},
    ElemRule{"mesh", E::kCosmetic, ""},
    ElemRule{"skin", E::kCosmetic, ""},
    ElemRule{"size", E::kCosmetic, ""},
    ElemRule{"statistic", E::kCosmetic, ""},
    ElemRule{"custom", E::kCosmetic, ""},
    ElemRule{"sensor", E::kCosmetic, ""},     // sensors read the state and change nothing
    ElemRule{"keyframe", E::kCosmetic, ""},   // used only on explicit reset to a key
    ElemRule{"exclude", E::kCosmetic, ""},    // parts of one robot never collide anyway

    ElemRule{"tendon", E::kRefused, kNoPlanar},
    ElemRule{"equality", E::kRefused, kNoPlanar},
    ElemRule{"composite", E::kRefused, kNoPlanar},
    ElemRule{"flexcomp", E::kRefused, kNoPlanar},
    ElemRule{"deformable", E::kRefused, kNoPlanar},
    ElemRule{"include", E::kRefused, "file inclusion is not supported: put everything in one file"},
    ElemRule{"frame", E::kRefused, "frames are not supported: give each body and geom its own pos"},
    ElemRule{"replicate", E::kRefused, "replicate is not supported: write the copies out"},
    ElemRule{"attach", E::kRefused, "attaching models is not supported: write the bodies out"},
    ElemRule{"plugin", E::kRefused, kNoPlanar},
    ElemRule{"extension", E::kRefused, kNoPlanar},
    ElemRule{"inertial", E::kRefused, "erl2d computes mass and inertia from the geoms' density: remove <inertial>"},
    ElemRule{"pair", E::kRefused, "explicit contact pairs are not supported: a robot touches only the ground"},
    ElemRule{"general", E::kRefused, kActuator},
    ElemRule{"position", E::kRefused, kActuator},
    ElemRule{"velocity", E::kRefused, kActuator},
    ElemRule{"intvelocity", E::kRefused, kActuator},
    ElemRule{"damper", E::kRefused, kActuator},
    ElemRule{"cylinder", E::kRefused, kActuator},
    ElemRule{"muscle", E::kRefused, kActuator},
    ElemRule{"adhesion", E::kRefused, kActuator},
    ElemRule{"dcmotor", E::kRefused, kActuator},
};

}  // namespace

const AttrRule* find_attribute_rule(std::string_view element, std::string_view attribute) {
  for (const AttrRule& r : kAttributes)
    if (r.element == element && (r.attribute == attribute || r.attribute == "*")) return &r;
  return nullptr;
}

std::span<const AttrRule> attribute_rules() { return kAttributes; }

const ElemRule* find_element_rule(std::string_view name) {
  for (const ElemRule& r : kElements)
    if (r.name == name) return &r;
  return nullptr;
}

std::span<const ElemRule> element_rules() { return kElements; }

}  // namespace erl2d::morph
