#pragma once
// An episode as a self-contained animated SVG (SMIL, no script): every link moves as the
// recorded poses say, the view follows the torso, a bar shows the time. Plays in a browser,
// loops; a still frame (no animation support) shows the first pose.
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "sim/model.h"
#include "sim/world.h"

namespace erl2d::viz {

// The animated SVG's bands, which the PNG frames (viz/episode_frame.h) draw alike, px.
inline constexpr float kCaptionLineH = 20;  // one line of the caption above the scene
inline constexpr float kBarH = 46;          // the time bar at the bottom

struct EpisodeSvgOptions {
  float pixels_per_metre = 160;      // drawing scale
  float width = 960;                 // picture width, px
  float seconds_per_step = 1.0f / 60;  // simulated time per step (sim.dt): the animation plays in real time
  std::vector<std::string> caption;  // lines above the picture, first in bold
  // Frames that begin a new environment episode inside the recorded rollout (the env reset after
  // a health rule's termination: erl2d replay), ascending, each > 0. Empty: one episode, drawn as
  // before. Otherwise the torso's path breaks at each reset, the time bar marks it, and the scene
  // says which episode is showing.
  std::vector<std::size_t> resets;
  // The episode's final x (its fitness) where it is not the last frame's torso x (a rollout with
  // resets: the last complete episode's); NaN: the last frame's.
  float final_x = std::numeric_limits<float>::quiet_NaN();
};

// Which environment episode frame i belongs to: the resets (frames that begin a new episode,
// ascending) at or before it; 0 without resets. The strip and the video frames use it too.
int episode_of_frame(std::span<const std::size_t> resets, std::size_t i);

// frames[i] is the pose (one LinkState per link) after steps[i] steps of the recording (the
// rollout's steps, never decreasing); at least one frame.
std::string render_episode_svg(const sim::Model& model, std::span<const std::vector<sim::LinkState>> frames,
                               std::span<const int> steps, const EpisodeSvgOptions& options);

}  // namespace erl2d::viz
