#pragma once
// An episode as a self-contained animated SVG (SMIL, no script): every link moves as the
// recorded poses say, the view follows the torso, a bar shows the time. Plays in a browser,
// loops; a still frame (no animation support) shows the first pose.
#include <span>
#include <string>
#include <vector>

#include "sim/model.h"
#include "sim/world.h"

namespace erl2d::viz {

struct EpisodeSvgOptions {
  float pixels_per_metre = 160;      // drawing scale
  float width = 960;                 // picture width, px
  float seconds_per_step = 1.0f / 60;  // simulated time per step (sim.dt): the animation plays in real time
  std::vector<std::string> caption;  // lines above the picture, first in bold
};

// frames[i] is the pose (one LinkState per link) after steps[i] steps; at least one frame.
std::string render_episode_svg(const sim::Model& model, std::span<const std::vector<sim::LinkState>> frames,
                               std::span<const int> steps, const EpisodeSvgOptions& options);

}  // namespace erl2d::viz
