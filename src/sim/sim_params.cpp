#include "sim/sim_params.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace erl2d::sim {
void validate(const SimParams& p) {
  require_config(std::isfinite(p.dt) && p.dt > 0 && p.dt <= 0.1f, "sim.dt", "must be in (0, 0.1] s; typical 1/60");
  require_config(p.velocity_iterations >= 1 && p.velocity_iterations <= 100, "sim.velocity_iterations",
          "must be in [1, 100]; typical 8");
  require_config(p.position_iterations >= 1 && p.position_iterations <= 100, "sim.position_iterations",
          "must be in [1, 100]; typical 3");
  require_config(std::isfinite(p.gravity) && std::fabs(p.gravity) <= 100, "sim.gravity",
          "must be finite, |g| <= 100 m/s^2; typical -9.81");
  require_config(std::isfinite(p.planar_depth) && p.planar_depth > 0, "sim.planar_depth", "must be > 0 m; typical 0.05");
  require_config(std::isfinite(p.ground_friction) && p.ground_friction >= 0, "sim.ground_friction", "must be >= 0");
  require_config(std::isfinite(p.ground_half_length) && p.ground_half_length >= 10 && p.ground_half_length <= 1e5f,
          "sim.ground_half_length", "must be in [10, 100000] m");
  require_config(std::isfinite(p.max_motor_speed) && p.max_motor_speed > 0 && p.max_motor_speed <= 100,
          "sim.max_motor_speed", "must be in (0, 100] rad/s; typical 6");
}

}  // namespace erl2d::sim
