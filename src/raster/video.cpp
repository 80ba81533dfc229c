#include "raster/video.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/error.h"
#include "core/file_io.h"

extern char** environ;

namespace erl2d::raster {
namespace {

namespace fs = std::filesystem;

bool executable(const std::string& p) { return ::access(p.c_str(), X_OK) == 0 && !fs::is_directory(p); }

std::string in_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return executable(name) ? name : std::string();
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t at = 0;
  while (at <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', at), dirs.size());
    const std::string dir = dirs.substr(at, end - at);
    const std::string candidate = (fs::path(dir.empty() ? "." : dir) / name).string();
    if (executable(candidate)) return candidate;
    at = end + 1;
  }
  return {};
}

// SIGPIPE ignored while frames go down the pipe (ffmpeg may exit early: write then fails with
// EPIPE and ffmpeg's own message says why), restored after.
class IgnoreSigpipe {
 public:
  IgnoreSigpipe() {
    struct sigaction ign {};
    ign.sa_handler = SIG_IGN;
    sigemptyset(&ign.sa_mask);
    sigaction(SIGPIPE, &ign, &old_);
  }
  ~IgnoreSigpipe() { sigaction(SIGPIPE, &old_, nullptr); }

 private:
  struct sigaction old_ {};
};

// The last lines of what ffmpeg printed (its stderr went to an unlinked temporary file).
std::string tail_of(std::FILE* f) {
  std::fflush(f);
  std::string all;
  std::rewind(f);
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) all.append(buf, n);
  while (!all.empty() && (all.back() == '\n' || all.back() == '\r')) all.pop_back();
  if (all.size() > 1500) all = fmt::format("...{}", all.substr(all.size() - 1500));
  return all.empty() ? std::string("(it printed nothing)") : all;
}

}  // namespace

bool video_format_of(const std::string& path, VideoFormat& format) {
  const std::string ext = lowercase_extension(path);
  if (ext == ".mp4") format = VideoFormat::kMp4;
  else if (ext == ".gif") format = VideoFormat::kGif;
  else return false;
  return true;
}

std::string find_ffmpeg() {
  const char* env = std::getenv("ERL2D_FFMPEG");
  return in_path(env && *env ? env : "ffmpeg");
}

std::string require_ffmpeg(const std::string& output) {
  std::string ffmpeg = find_ffmpeg();
  const char* env = std::getenv("ERL2D_FFMPEG");
  if (ffmpeg.empty())
    throw InputError(fmt::format("-o {}: a video needs ffmpeg, and {} was not found (Debian: apt-get install ffmpeg; "
                                 "or write an animated .svg)",
                                 output, env && *env ? fmt::format("ERL2D_FFMPEG={}", env) : std::string("ffmpeg in PATH")));
  return ffmpeg;
}

void encode_video(const VideoSpec& spec, int frames, const std::function<std::span<const std::uint8_t>(int)>& frame) {
  const std::string ffmpeg = require_ffmpeg(spec.path);
  if (frames < 1) throw RuntimeError(fmt::format("{}: no frames to encode", spec.path));
  const std::size_t frame_bytes = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) * 4;
  const fs::path out(spec.path);
  const std::string temp = (out.parent_path() / fmt::format(".{}.part", out.filename().string())).string();

  const std::string size = fmt::format("{}x{}", spec.width, spec.height), rate = fmt::format("{:.6f}", spec.fps);
  std::vector<std::string> args = {ffmpeg, "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "bgra", "-s", size, "-framerate", rate, "-i", "pipe:0",
                                   "-an"};
  if (spec.format == VideoFormat::kMp4) {
    for (const char* a : {"-c:v", "libx264", "-preset", "veryfast", "-crf", "20", "-pix_fmt", "yuv420p", "-movflags",
                          "+faststart", "-f", "mp4"})
      args.emplace_back(a);
  } else {
    // One palette for the whole clip (better colours than the default web palette), no dithering noise.
    for (const char* a : {"-vf", "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=none", "-loop",
                          "0", "-f", "gif"})
      args.emplace_back(a);
  }
  args.push_back(temp);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0)
    throw RuntimeError(fmt::format("{}: cannot create a pipe for ffmpeg: {}", spec.path, std::strerror(errno)));
  std::FILE* log = std::tmpfile();  // unlinked already: nothing is left behind
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], 0);
  const int devnull = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (devnull >= 0) posix_spawn_file_actions_adddup2(&actions, devnull, 1);
  if (log) posix_spawn_file_actions_adddup2(&actions, fileno(log), 2);
  pid_t pid = 0;
  const int spawn_rc = posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[0]);
  if (devnull >= 0) ::close(devnull);
  if (spawn_rc != 0) {
    ::close(pipe_fds[1]);
    if (log) std::fclose(log);
    throw RuntimeError(fmt::format("{}: cannot start {}: {}", spec.path, ffmpeg, std::strerror(spawn_rc)));
  }

  std::string write_error;
  std::exception_ptr drawing_error;
  {
    IgnoreSigpipe guard;
    try {
      for (int i = 0; i < frames && write_error.empty(); ++i) {
        const std::span<const std::uint8_t> px = frame(i);
        if (px.size() != frame_bytes)
          throw RuntimeError(fmt::format("{}: frame {} has {} bytes, expected {}", spec.path, i, px.size(), frame_bytes));
        std::size_t done = 0;
        while (done < px.size()) {
          const ssize_t n = ::write(pipe_fds[1], px.data() + done, px.size() - done);
          if (n < 0 && errno == EINTR) continue;
          if (n <= 0) {
            write_error = fmt::format("writing frame {} to ffmpeg failed: {}", i, std::strerror(errno));
            break;
          }
          done += static_cast<std::size_t>(n);
        }
      }
    } catch (...) {
      drawing_error = std::current_exception();
    }
    ::close(pipe_fds[1]);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const bool ok = !drawing_error && write_error.empty() && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::error_code ec;
  if (!ok) {
    fs::remove(temp, ec);
    const std::string messages = log ? tail_of(log) : std::string("(its messages were not kept)");
    if (log) std::fclose(log);
    if (drawing_error) std::rethrow_exception(drawing_error);
    const std::string how = WIFEXITED(status) ? fmt::format("exited {}", WEXITSTATUS(status))
                                              : fmt::format("was killed by signal {}", WTERMSIG(status));
    throw RuntimeError(fmt::format("{}: {} {}{}; it said: {}", spec.path, ffmpeg, how,
                                   write_error.empty() ? std::string() : fmt::format(" ({})", write_error), messages));
  }
  if (log) std::fclose(log);
  struct stat st {};
  if (::stat(temp.c_str(), &st) != 0 || st.st_size == 0) {
    fs::remove(temp, ec);
    throw RuntimeError(fmt::format("{}: {} succeeded but wrote no video", spec.path, ffmpeg));
  }
  if (const int fd = ::open(temp.c_str(), O_RDONLY | O_CLOEXEC); fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  fs::rename(temp, out, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw RuntimeError(fmt::format("{}: cannot write (rename failed: {})", spec.path, ec.message()));
  }
}

}  // namespace erl2d::raster
