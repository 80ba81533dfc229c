#include "exp/liveness_beat.h"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>

#include "core/file_io.h"
#include "core/utc_time.h"
#include "runfolder/liveness.h"
#include "runfolder/trial_files.h"

namespace erl2d::exp {
namespace {

namespace fs = std::filesystem;

}  // namespace

LivenessBeat::LivenessBeat(double interval_s) : interval_s_(interval_s), host_(runfolder::this_host()), pid_(::getpid()) {
  thread_ = std::thread([this] {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_) {
      beat();
      wake_.wait_for(lock, std::chrono::duration<double>(interval_s_), [this] { return stop_; });
    }
  });
}

LivenessBeat::~LivenessBeat() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void LivenessBeat::begin(const std::string& trial_dir) {
  std::lock_guard<std::mutex> lock(mutex_);
  trials_[trial_dir] = utc_text(std::time(nullptr));
  write(trial_dir, trials_[trial_dir], "");
}

void LivenessBeat::end(const std::string& trial_dir) {
  std::lock_guard<std::mutex> lock(mutex_);
  trials_.erase(trial_dir);
  std::error_code ec;
  fs::remove(fs::path(trial_dir) / runfolder::kLivenessFile, ec);
}

void LivenessBeat::fail(const std::string& trial_dir, const std::string& error) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = trials_.find(trial_dir);
  const std::string started = it == trials_.end() ? utc_text(std::time(nullptr)) : it->second;
  if (it != trials_.end()) trials_.erase(it);
  write(trial_dir, started, error.empty() ? "failed" : error);
}

void LivenessBeat::beat() {
  for (const auto& [dir, started] : trials_) write(dir, started, "");
}

void LivenessBeat::write(const std::string& dir, const std::string& started_utc, const std::string& failed) {
  std::error_code ec;
  if (!fs::exists(fs::path(dir) / runfolder::kManifestFile, ec)) return;  // the trial has not begun its folder yet
  runfolder::Liveness l;
  l.host = host_;
  l.pid = pid_;
  l.started_utc = started_utc;
  l.heartbeat_unix_ms = unix_ms_now();
  l.heartbeat_utc = utc_text(static_cast<std::time_t>(l.heartbeat_unix_ms / 1000));
  l.interval_s = interval_s_;
  l.failed = failed;
  try {
    write_file_atomically((fs::path(dir) / runfolder::kLivenessFile).string(), runfolder::liveness_json(l));
  } catch (const std::exception&) {
    // best effort (see the header): the next beat tries again
  }
}

}  // namespace erl2d::exp
