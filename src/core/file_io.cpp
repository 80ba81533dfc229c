#include "core/file_io.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace erl2d {

std::string read_file(const std::string& path, std::size_t max_bytes, const char* what, const char* raise) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(fmt::format("{}: no such {} (or not a regular file)", path, what));
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(fmt::format("{}: cannot read {}: {}", path, what, ec.message()));
  if (size > max_bytes)
    throw InputError(fmt::format("{}: {} is {} bytes, over the limit of {} bytes; {}", path, what, size, max_bytes, raise));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open {}", path, what));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {

bool is_file(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

// fsyncs a folder so renames inside it survive a power cut (best effort: some file systems
// refuse fsync on folders; that is not an error).
void sync_folder(const std::string& file_in_it) {
  const std::string dir = std::filesystem::path(file_in_it).parent_path().string();
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void write_file_atomically(const std::string& path, std::string_view content, const ReplaceOptions& how) {
  const std::string tmp = how.temp.empty() ? path + ".tmp" : how.temp;
  bool moved_aside = false;
  auto fail = [&](const std::string& step) {
    const int err = errno;
    ::unlink(tmp.c_str());
    if (moved_aside) ::rename(how.keep_previous.c_str(), path.c_str());  // best effort: put the old one back
    throw RuntimeError(fmt::format("{}: cannot write ({} failed: {}); {}", path, step, std::strerror(err), how.intact));
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("open");
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      errno = err;
      fail("write");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    errno = err;
    fail("fsync");
  }
  if (::close(fd) != 0) fail("close");
  if (!how.keep_previous.empty() && is_file(path)) {
    if (::rename(path.c_str(), how.keep_previous.c_str()) != 0) fail("rename to " + how.keep_previous);
    moved_aside = true;
    sync_folder(path);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename of " + tmp);
  sync_folder(path);
}

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace erl2d
