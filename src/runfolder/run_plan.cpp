#include "runfolder/run_plan.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <climits>
#include <filesystem>

#include "core/build_info.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "core/json.h"

namespace erl2d::runfolder {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFormat = "erl2d run plan";
constexpr int kVersion = 1;
// 10000 seeds (a seed list's limit) take about 450 kB; anything far above is not a plan.
constexpr std::size_t kMaxPlanBytes = 4u << 20;

const Json& field(const JsonDocument& d, const Json& object, const std::string& pointer, const char* key,
                  bool (Json::*is_kind)() const noexcept, const char* kind_name) {
  const auto it = object.find(key);
  if (it == object.end())
    throw InputError(d.at(pointer, fmt::format("missing key \"{}\"{}", key, pointer.empty() ? "" : " here")));
  if (!((*it).*is_kind)())
    throw InputError(d.at(pointer + "/" + key, fmt::format("key \"{}\" must be {}, not {}", key, kind_name, it->dump())));
  return *it;
}

int int_field(const JsonDocument& d, const Json& object, const std::string& pointer, const char* key, int min) {
  const Json& v = field(d, object, pointer, key, &Json::is_number_integer, "an integer");
  const bool fits = v.is_number_unsigned() ? v.get<std::uint64_t>() <= INT_MAX
                                           : v.get<std::int64_t>() >= min && v.get<std::int64_t>() <= INT_MAX;
  if (!fits || v.get<std::int64_t>() < min)
    throw InputError(d.at(pointer + "/" + key, fmt::format("key \"{}\" must be an integer >= {}, not {}", key, min,
                                                           v.dump())));
  return static_cast<int>(v.get<std::int64_t>());
}

// Exactly 16 hex digits, as erl2d prints hashes and seeds.
std::uint64_t hex16_field(const JsonDocument& d, const Json& object, const std::string& pointer, const char* key) {
  const std::string s = field(d, object, pointer, key, &Json::is_string, "a string of 16 hex digits").get<std::string>();
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 16);
  if (s.size() != 16 || ec != std::errc() || end != s.data() + s.size())
    throw InputError(d.at(pointer + "/" + key, fmt::format("key \"{}\" must be 16 hex digits, not \"{}\"", key, s)));
  return v;
}

// An exclusive flock on a folder for as long as it lives.
class FolderLock {
 public:
  explicit FolderLock(const std::string& dir) : fd_(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
    if (fd_ < 0) throw RuntimeError(fmt::format("{}: cannot open the run folder to lock it", dir));
    while (::flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR) {  // a file system without flock: go on unlocked, as erl2d did before plans
        break;
      }
  }
  ~FolderLock() { ::close(fd_); }  // closing releases the lock
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_;
};

}  // namespace

std::string run_plan_path(const std::string& run_dir) { return (fs::path(run_dir) / kRunPlanFile).string(); }

bool has_run_plan(const std::string& run_dir) {
  std::error_code ec;
  return fs::exists(run_plan_path(run_dir), ec);
}

std::string run_plan_text(const RunPlan& p) {
  Json trials = Json::array();
  for (const PlannedTrial& t : p.trials) trials.push_back({{"trial", t.trial}, {"seed", fmt::format("{:016x}", t.seed)}});
  Json j = {{"format", kFormat},          {"version", kVersion},
            {"erl2d_version", build::kVersion}, {"config", p.config},
            {"config_hash", hex64(p.config_hash)}, {"method", p.method},
            {"generations", p.generations}};
  if (!p.overrides.empty()) j["overrides"] = p.overrides;
  j["trials"] = trials;
  return json_text(j, {.expanded_levels = 1, .object_lists_by_line = true}) + "\n";
}

RunPlan parse_run_plan(const std::string& text, const std::string& file) {
  const JsonDocument d = parse_json(text, file);
  const Json& o = d.value;
  if (!o.is_object()) throw InputError(d.at("", fmt::format("a run plan is one JSON object, not {}", o.type_name())));
  const std::string format = field(d, o, "", "format", &Json::is_string, "a string").get<std::string>();
  if (format != kFormat)
    throw InputError(d.at("/format", fmt::format("format \"{}\" is not \"{}\"", format, kFormat)));
  const int version = int_field(d, o, "", "version", 1);
  if (version > kVersion)
    throw InputError(d.at("/version", fmt::format("this run plan was written by a newer erl2d (version {}, this build "
                                                  "reads up to {}); use that erl2d or a newer one",
                                                  version, kVersion)));
  RunPlan p;
  p.config = field(d, o, "", "config", &Json::is_string, "a string").get<std::string>();
  if (p.config.empty()) throw InputError(d.at("/config", "key \"config\" must name the config file, not be empty"));
  p.config_hash = hex16_field(d, o, "", "config_hash");
  if (o.contains("method")) p.method = field(d, o, "", "method", &Json::is_string, "a string").get<std::string>();
  if (o.contains("generations")) p.generations = int_field(d, o, "", "generations", 0);
  if (o.contains("overrides")) {
    const Json& list = field(d, o, "", "overrides", &Json::is_array, "a list of \"SECTION.KEY=VALUE\" strings");
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].is_string())
        throw InputError(d.at(fmt::format("/overrides/{}", i), "an override is a string \"SECTION.KEY=VALUE\""));
      p.overrides.push_back(list[i].get<std::string>());
    }
  }
  const Json& trials = field(d, o, "", "trials", &Json::is_array, "a list");
  if (trials.empty()) throw InputError(d.at("/trials", "key \"trials\" lists no trial"));
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const std::string at = fmt::format("/trials/{}", i);
    if (!trials[i].is_object())
      throw InputError(d.at(at, fmt::format("a planned trial is an object {{\"trial\": K, \"seed\": \"...\"}}, not {}",
                                            trials[i].dump())));
    PlannedTrial t;
    t.trial = int_field(d, trials[i], at, "trial", 0);
    t.seed = hex16_field(d, trials[i], at, "seed");
    if (!p.trials.empty() && t.trial <= p.trials.back().trial)
      throw InputError(d.at(at + "/trial", fmt::format("trial {} {} (trials are listed once each, in ascending order)",
                                                       t.trial, t.trial == p.trials.back().trial ? "is listed twice"
                                                                                                 : "is out of order")));
    p.trials.push_back(t);
  }
  return p;
}

RunPlan read_run_plan(const std::string& run_dir) {
  const std::string path = run_plan_path(run_dir);
  return parse_run_plan(read_file(path, kMaxPlanBytes, "run plan"), path);
}

RunPlan make_run_plan(const std::string& config_file, std::uint64_t config_hash, const std::string& method,
                      int generations, const std::vector<int>& trials, const std::vector<std::uint64_t>& seeds,
                      const std::vector<std::string>& overrides) {
  RunPlan p;
  p.overrides = overrides;
  p.config = fs::absolute(config_file).lexically_normal().string();
  p.config_hash = config_hash;
  p.method = method;
  p.generations = generations;
  for (int t : trials) p.trials.push_back({t, seeds.at(static_cast<std::size_t>(t))});
  std::sort(p.trials.begin(), p.trials.end(), [](const PlannedTrial& a, const PlannedTrial& b) { return a.trial < b.trial; });
  return p;
}

namespace {

RunPlan write_plan(const std::string& run_dir, const RunPlan& plan) {
  write_file_atomically(run_plan_path(run_dir), run_plan_text(plan));
  return plan;
}

}  // namespace

RunPlan record_run_plan(const std::string& run_dir, const RunPlan& plan, bool replace, const std::string& remedy) {
  std::error_code ec;
  fs::create_directories(run_dir, ec);
  if (ec) throw RuntimeError(fmt::format("{}: cannot create the run folder: {}", run_dir, ec.message()));
  const FolderLock lock(run_dir);
  RunPlan out = plan;
  if (has_run_plan(run_dir)) {
    const RunPlan old = read_run_plan(run_dir);
    const std::string file = run_plan_path(run_dir);
    if (old.config_hash != plan.config_hash) {
      if (!replace)
        throw InputError(fmt::format("{}: the run was planned with {} (config hash {}), not {} (config hash {}); a run "
                                     "folder holds one config: {}",
                                     file, old.config, hex64(old.config_hash), plan.config, hex64(plan.config_hash),
                                     remedy));
      return write_plan(run_dir, out);
    }
    for (const PlannedTrial& t : old.trials) {
      const auto it = std::find_if(plan.trials.begin(), plan.trials.end(),
                                   [&](const PlannedTrial& n) { return n.trial == t.trial; });
      if (it == plan.trials.end()) {
        out.trials.push_back(t);
      } else if (it->seed != t.seed) {  // the seed list changed under the same config: the trials differ
        if (!replace)
          throw InputError(fmt::format("{}: trial {} was planned with seed {:016x}, the seed list now gives {:016x}; {}",
                                       file, t.trial, t.seed, it->seed, remedy));
        return write_plan(run_dir, plan);
      }
    }
    std::sort(out.trials.begin(), out.trials.end(),
              [](const PlannedTrial& a, const PlannedTrial& b) { return a.trial < b.trial; });
  }
  return write_plan(run_dir, out);
}

}  // namespace erl2d::runfolder
