#pragma once
// The liveness records (runfolder/liveness.h) of the trials this process runs: one thread
// rewrites each trial folder's liveness.json every `interval_s` seconds, so that a page over the
// folder (erl2d serve) can tell a running trial from one whose process was killed.
//
// Contract: begin(dir) starts the records of one trial (the first write as soon as the folder
// holds its manifest, which a trial writes before its first generation); end(dir) removes it (the
// trial completed or stopped cleanly); fail(dir, error) rewrites it once more with the error and
// leaves it. Writing is best effort: a record that cannot be written (a full disk) is retried at
// the next beat and never stops or slows a trial, whose results do not depend on any of it.
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <thread>

namespace erl2d::exp {

class LivenessBeat {
 public:
  explicit LivenessBeat(double interval_s = 2);
  ~LivenessBeat();  // stops the thread; records still begun are left as they are
  LivenessBeat(const LivenessBeat&) = delete;
  LivenessBeat& operator=(const LivenessBeat&) = delete;

  void begin(const std::string& trial_dir);
  void end(const std::string& trial_dir);
  void fail(const std::string& trial_dir, const std::string& error);

 private:
  void beat();              // one rewrite of every record begun; mutex_ held
  void write(const std::string& dir, const std::string& started_utc, const std::string& failed);
  double interval_s_;
  std::string host_;
  std::int64_t pid_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::map<std::string, std::string> trials_;  // trial folder -> when begun (UTC)
  std::thread thread_;
};

}  // namespace erl2d::exp
