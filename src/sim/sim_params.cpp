#include "sim/sim_params.h"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "core/error.h"
#include "sim/terrain.h"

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
  // Terrain shape: checked whatever the terrain (the defaults are valid), so a config's values
  // are refused before the terrain that reads them is chosen.
  require_config(std::isfinite(p.terrain_start) && p.terrain_start >= 0 && p.terrain_start <= 100, "sim.terrain_start",
                 "must be in [0, 100] m: level ground behind it, where the bodies start; typical 1");
  require_config(std::isfinite(p.terrain_length) && p.terrain_length >= 1 && p.terrain_length <= 1e5f,
                 "sim.terrain_length", "must be in [1, 100000] m; typical 100");
  require_config(p.terrain == Terrain::kFlat || p.terrain_start + p.terrain_length <= p.ground_half_length - 1,
                 "sim.terrain_length",
                 fmt::format("must end at least 1 m before the ground does: terrain_start + terrain_length = {} m > "
                             "ground_half_length - 1 = {} m",
                             p.terrain_start + p.terrain_length, p.ground_half_length - 1));
  require_config(std::isfinite(p.slope_angle) && std::fabs(p.slope_angle) <= 30, "sim.slope_angle",
                 "must be in [-30, 30] degrees (positive uphill); typical 5");
  require_config(std::isfinite(p.step_height) && std::fabs(p.step_height) >= 0.01f && std::fabs(p.step_height) <= 0.5f,
                 "sim.step_height", "must be in [-0.5, -0.01] or [0.01, 0.5] m (negative: steps down); typical 0.05");
  require_config(std::isfinite(p.step_spacing) && p.step_spacing >= 0.1f && p.step_spacing <= 100, "sim.step_spacing",
                 "must be in [0.1, 100] m; typical 1");
  require_config(std::isfinite(p.rough_amplitude) && p.rough_amplitude > 0 && p.rough_amplitude <= 1,
                 "sim.rough_amplitude", "must be in (0, 1] m; typical 0.05");
  require_config(std::isfinite(p.rough_wavelength) && p.rough_wavelength >= 0.2f && p.rough_wavelength <= 100,
                 "sim.rough_wavelength", "must be in [0.2, 100] m; typical 1");
  // The vertex count of the ground Box2D builds at every episode's reset.
  const double features = p.terrain == Terrain::kSteps   ? 2.0 * p.terrain_length / p.step_spacing
                          : p.terrain == Terrain::kRough ? 4.0 * p.terrain_length / p.rough_wavelength
                                                         : 0.0;
  require_config(features <= kMaxGroundVertices, "sim.terrain_length",
                 fmt::format("gives {:.0f} ground vertices with this {}; at most {}: shorten terrain_length or lengthen "
                             "the {}",
                             features, p.terrain == Terrain::kSteps ? "step_spacing" : "rough_wavelength",
                             kMaxGroundVertices, p.terrain == Terrain::kSteps ? "step_spacing" : "rough_wavelength"));
}

}  // namespace erl2d::sim
