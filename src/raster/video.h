#pragma once
// Videos of frames through Debian's ffmpeg, run as a child process: raw frames go down a pipe to
// its stdin, the video goes to a temporary beside the output and is renamed over it when ffmpeg
// succeeds (removed when it fails), so no partial video and no temporary file is left behind.
#include <cstdint>
#include <functional>
#include <span>
#include <string>

namespace erl2d::raster {

enum class VideoFormat { kMp4, kGif };

// The format an output path asks for by its extension (.mp4, .gif; any case); false when neither.
bool video_format_of(const std::string& path, VideoFormat& format);

// The ffmpeg executable: $ERL2D_FFMPEG when set (a path, or a name looked up in PATH), else
// "ffmpeg" in PATH. Empty when there is none.
std::string find_ffmpeg();

// find_ffmpeg(), or InputError "-o OUTPUT: a video needs ffmpeg ..." (what to install) when there is none.
std::string require_ffmpeg(const std::string& output);

struct VideoSpec {
  std::string path;            // the video to write
  VideoFormat format = VideoFormat::kMp4;
  int width = 0, height = 0;   // frame size, px (MP4: both even)
  double fps = 30;             // frames per second of the input frames
};

// Writes `frames` frames: frame(i, pixels) is called for i = 0 .. frames-1 and must return
// width * height * 4 bytes of B, G, R, A (raster::FrameCanvas::render). RuntimeError naming
// ffmpeg and ending with its last messages when it cannot start or fails; InputError when there
// is no ffmpeg (what to install).
void encode_video(const VideoSpec& spec, int frames,
                  const std::function<std::span<const std::uint8_t>(int)>& frame);

}  // namespace erl2d::raster
