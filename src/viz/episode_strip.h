#pragma once
// An episode as a film strip, for a paper (erl2d replay --strip): chosen frames side by side,
// each the body at that time over the ground with a time label ("t = 1.5 s") and its torso x,
// every panel on one scale and one vertical range (heights compare across panels; a dotted line
// marks the start pose's torso height); under the panels the torso's x against time, each
// panel's time marked under it, and the resets of the environment (a health rule's
// terminations) marked. Drawing code on draw::Canvas: SVG directly, PNG and PDF through raster.
#include <span>
#include <string>
#include <vector>

#include "draw/canvas.h"
#include "sim/model.h"
#include "sim/world.h"

namespace erl2d::viz {

struct StripOptions {
  float pixels_per_metre = 100;        // one scale for every panel
  float seconds_per_step = 1.0f / 60;  // simulated time per step (sim.dt)
  std::vector<std::string> caption;    // lines above the strip, first in bold
  // Frames that begin a new environment episode (after a termination), ascending; and the
  // frames the health rule ended an episode at. Both empty without a terminating health rule.
  std::vector<std::size_t> resets;
  std::vector<std::size_t> terminals;
};

struct StripSize {
  double width = 0, height = 0;  // px
};

// Which frames the strip shows: for each target step, the first frame with steps[i] >= target
// (the last frame when none). steps never decrease.
std::vector<std::size_t> strip_frames(std::span<const int> steps, std::span<const int> targets);

// The strip's size for the chosen frames (picks: indices into frames, at least one).
StripSize episode_strip_size(const sim::Model& model, std::span<const std::vector<sim::LinkState>> frames,
                             std::span<const std::size_t> picks, const StripOptions& options);

// The strip: frames[i] is the pose after steps[i] steps of the recording (the rollout's, never
// decreasing); the panels show frames[picks[0]], frames[picks[1]], ... left to right; the plot
// under them uses every frame.
void draw_episode_strip(draw::Canvas& canvas, const sim::Model& model, std::span<const std::vector<sim::LinkState>> frames,
                        std::span<const int> steps, std::span<const std::size_t> picks, const StripOptions& options);

// "1.5" for 1.5, "0" for 0, "4.29" for 4.2857: seconds to two decimals, trailing zeros dropped.
std::string strip_seconds(double seconds);

}  // namespace erl2d::viz
