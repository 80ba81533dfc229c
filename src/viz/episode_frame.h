#pragma once
// An episode as the frames of a video (erl2d replay -o walk.mp4 / walk.gif): drawing code on
// draw::Canvas, one still per recorded pose, laid out like the animated SVG (caption, a scene
// whose camera follows the torso, a time bar). raster renders and encodes them.
#include <span>
#include <vector>

#include "draw/canvas.h"
#include "sim/model.h"
#include "sim/world.h"
#include "viz/episode_svg.h"

namespace erl2d::viz {

struct FrameSize {
  int width = 0, height = 0;  // px, both even (what H.264's 4:2:0 needs)
};

// The size of every frame of the episode (options.width rounded up to even, the height from
// the tallest pose and the caption).
FrameSize episode_frame_size(const sim::Model& model, std::span<const std::vector<sim::LinkState>> frames,
                             const EpisodeSvgOptions& options);

// Frame i (0 <= i < frames.size()): the body at frames[i] after steps[i] steps, the torso's path
// until then, the start and final x, the elapsed time.
void draw_episode_frame(draw::Canvas& canvas, const sim::Model& model,
                        std::span<const std::vector<sim::LinkState>> frames, std::span<const int> steps, std::size_t i,
                        const EpisodeSvgOptions& options);

}  // namespace erl2d::viz
