// Example mutation plug-in, registered as "motor-strength": one motor gets stronger or weaker.
//
//   1. The motor: one draw rng.below(motors) (actuator order).
//   2. The direction: one draw rng.uniform_double(); below 0.5 multiplies its gear by
//      `stronger` (default 1.25), otherwise by `weaker` (default 0.8). If that leaves
//      [kMinGear, kMaxGear], the other factor is used.
//   3. Nothing else changes: the shapes, the hinges and the rest pose are the parent's.
// Its own config section, [mutation.motor-strength], sets the two factors (plugin_section.h).
// A body without motors cannot be edited: the child is the parent, "no valid mutation".
#include <fmt/format.h>

#include <memory>

#include "core/error.h"
#include "evo/mutation.h"
#include "evo/plugin_section.h"
#include "morph/validate.h"

namespace erl2d::evo {
namespace {

constexpr double kMinGear = 10;    // weakest gear a mutant gets, N m per unit control
constexpr double kMaxGear = 1000;  // strongest, N m per unit control

constexpr PluginKey kKeys[] = {
    {"stronger", 1.25, 1.0, 4.0, "", "factor of a motor's gear when it gets stronger"},
    {"weaker", 0.8, 0.25, 1.0, "", "factor of a motor's gear when it gets weaker"},
};

class MotorStrength final : public Mutation {
 public:
  explicit MotorStrength(const PluginSection& section) : stronger_(section["stronger"]), weaker_(section["weaker"]) {}
  std::string_view name() const override { return "motor-strength"; }

  MutationResult mutate(const morph::Morphology& parent, Stream& rng,
                        const morph::MorphLimits& limits) const override {
    MutationResult r{parent, "no valid mutation"};
    if (parent.motors.empty()) return r;
    morph::Motor& motor = r.child.motors[static_cast<std::size_t>(rng.below(parent.motors.size()))];
    const bool stronger = rng.uniform_double() < 0.5;
    double gear = motor.gear * (stronger ? stronger_ : weaker_);
    if (gear < kMinGear || gear > kMaxGear) gear = motor.gear * (stronger ? weaker_ : stronger_);
    r.description = fmt::format("motor {} gear {} -> {} N m", motor.name.empty() ? motor.joint : motor.name,
                                motor.gear, gear);
    motor.gear = gear;
    try {
      morph::validate(r.child, limits);
    } catch (const InputError& e) {  // the parent was valid and only a gear changed: erl2d's fault
      throw RuntimeError("motor-strength (" + r.description + ") made an invalid body, a bug in erl2d: " + e.what());
    }
    return r;
  }

 private:
  double stronger_, weaker_;
};

}  // namespace

std::span<const PluginKey> motor_strength_keys() { return kKeys; }

std::unique_ptr<Mutation> make_motor_strength_mutation(const PluginSection& section) {
  return std::make_unique<MotorStrength>(section);
}

}  // namespace erl2d::evo
