#include "python/run.h"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/run_display.h"
#include "core/error.h"
#include "exp/evaluation.h"
#include "exp/run.h"
#include "exp/stop_signal.h"

namespace py = pybind11;

namespace erl2d::python {
namespace {

// A Python string literal of `s` (as repr writes a str of printable characters), built without
// the GIL.
std::string py_literal(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\\' || c == '\'') out += '\\';
    if (u < 0x20 || u == 0x7f) out += fmt::format("\\x{:02x}", u);  // control characters escaped, as repr does
    else out += c;
  }
  return out + "'";
}

// How a refusal's advice reads in Python.
exp::OptionNames python_names() {
  exp::OptionNames n;
  n.force = "force=True";
  n.resume = "resume=True";
  n.out = "out=";
  n.trials = "trials=";
  n.resume_call = [](const std::string& dir) { return fmt::format("erl2d.resume({})", py_literal(dir)); };
  return n;
}

// Prints the events as the command does, and passes each to `callback` (a dict) when it is not
// None. An exception in the callback stops the run (snapshots written) and is raised afterwards.
class PythonObserver : public exp::RunObserver {
 public:
  PythonObserver(bool in_place, bool with_run, py::object callback)
      : display_(in_place, with_run), callback_(std::move(callback)) {}
  ~PythonObserver() override {
    py::gil_scoped_acquire gil;
    callback_ = py::object();
    error_.reset();
  }

  void trial_started(const exp::TrialStarted& e) override {
    display_.trial_started(e);
    send([&] {
      return py::dict(py::arg("event") = "trial_started", py::arg("trial") = e.trial, py::arg("dir") = e.dir,
                      py::arg("resumed") = e.kind == exp::TrialStartKind::kResume,
                      py::arg("planned_only") = e.planned_only);
    });
  }
  void progress(const exp::RunProgress& r) override {
    display_.progress(r);
    send([&] {
      const exp::TrialProgress& p = r.trial;
      return py::dict(py::arg("event") = "progress", py::arg("trial") = p.trial, py::arg("generation") = p.generation,
                      py::arg("generations") = p.generations, py::arg("individuals_done") = p.individuals_done,
                      py::arg("population") = p.population, py::arg("episodes_done") = p.episodes_done,
                      py::arg("episodes_total") = p.episodes_total, py::arg("trial_elapsed_s") = r.trial_elapsed_s,
                      py::arg("trial_eta_s") = r.trial_eta_s, py::arg("trials_complete") = r.trials_complete,
                      py::arg("trials_total") = r.trials_total, py::arg("run_eta_s") = r.run_eta_s);
    });
  }
  void trial_finished(const exp::TrialFinished& e) override {
    display_.trial_finished(e);
    send([&] {
      const exp::TrialSummary& s = e.summary;
      return py::dict(py::arg("event") = "trial_finished", py::arg("trial") = e.trial, py::arg("dir") = e.dir,
                      py::arg("complete") = s.complete, py::arg("stopped") = s.stopped,
                      py::arg("generations") = s.generations, py::arg("ran") = s.ran, py::arg("failed") = s.failed,
                      py::arg("best_fitness") = s.best_fitness, py::arg("best_return") = s.best_return,
                      py::arg("best_segments") = s.best_segments, py::arg("seconds") = e.seconds);
    });
  }
  void warning(const std::string& w) override {
    display_.warning(w);
    send([&] { return py::dict(py::arg("event") = "warning", py::arg("message") = w); });
  }
  void note(const std::string& n) override {
    display_.note(n);
    send([&] { return py::dict(py::arg("event") = "note", py::arg("message") = n); });
  }

  // Raises the callback's exception, if it raised one (with the GIL held).
  void rethrow() {
    if (error_) {
      py::error_already_set e = *error_;
      error_.reset();
      throw e;
    }
  }

 private:
  template <class MakeEvent>
  void send(const MakeEvent& make) {
    if (callback_.is_none()) return;
    py::gil_scoped_acquire gil;
    if (error_) return;  // the run is stopping for an earlier exception
    try {
      callback_(make());
    } catch (py::error_already_set& e) {
      error_ = std::make_unique<py::error_already_set>(std::move(e));
      exp::request_stop();  // as Ctrl-C would: every evaluation finishes its episode, snapshots written
    }
  }

  cli::RunDisplay display_;
  py::object callback_;
  std::unique_ptr<py::error_already_set> error_;
};

exp::StopAfter stop_after(std::optional<int> generations, std::optional<int> episodes, std::optional<int> seconds) {
  auto check = [](std::optional<int> v, const char* name, int most) {
    if (v && (*v < 0 || *v > most)) throw InputError(fmt::format("{}: must be in [0, {}] (0 = run on)", name, most));
    return v.value_or(0);
  };
  return {check(generations, "stop_after", exp::StopAfter::kMaxGenerations),
          check(episodes, "stop_after_episodes", exp::StopAfter::kMaxEpisodes),
          check(seconds, "stop_after_seconds", exp::StopAfter::kMaxSeconds)};
}

void check_threads(int threads, std::optional<int> parallel_trials) {
  if (threads < 1 || threads > 1024) throw InputError(fmt::format("threads={}: must be in [1, 1024]", threads));
  if (parallel_trials && (*parallel_trials < 0 || *parallel_trials > 1024))
    throw InputError(fmt::format("parallel_trials={}: must be in [0, 1024] (0: as erl2d run chooses)", *parallel_trials));
}

// The outcome Python sees: (run folder, trials complete, trials, stopped by a signal, message).
py::tuple execute(const exp::RunSchedule& schedule, int threads, const exp::StopAfter& after, py::object progress) {
  PythonObserver observer(schedule.parallel == 1, schedule.trials.size() > 1, std::move(progress));
  struct Restore {  // Python's own Ctrl-C handler back, and the stop flag cleared for the next run
    ~Restore() { exp::uninstall_stop_signal_handlers(); }
  } restore;
  exp::RunOutcome o;
  bool by_signal = false;
  {
    py::gil_scoped_release release;
    exp::ThreadDispatcher dispatcher(threads);
    o = exp::execute_run(schedule, dispatcher, exp::stop_rule_with_signals(after), observer);
    by_signal = exp::stop_requested();
  }
  std::fflush(stdout);
  observer.rethrow();
  const std::string message =
      o.complete < o.total
          ? fmt::format("{} of {} trial(s) complete, the others resumable from their snapshots (or not started yet); "
                        "continue the whole run with erl2d.resume({})",
                        o.complete, o.total, py_literal(schedule.out))
          : "";
  return py::make_tuple(schedule.out, o.complete, o.total, by_signal, message);
}

py::tuple run(const std::string& config, const std::string& trials, int threads, const std::string& out, bool force,
              bool resume, const std::vector<std::string>& overrides, std::optional<int> stop_after_generations,
              std::optional<int> stop_after_episodes, std::optional<int> stop_after_seconds,
              std::optional<int> parallel_trials, py::object progress) {
  check_threads(threads, parallel_trials);
  const exp::StopAfter after = stop_after(stop_after_generations, stop_after_episodes, stop_after_seconds);
  exp::RunRequest request;
  request.config = config;
  request.overrides = overrides;
  request.trials = trials;
  request.out = out;
  request.force = force;
  request.resume = resume;
  request.parallel_trials = parallel_trials.value_or(0);
  const exp::RunSchedule schedule = [&] {
    const exp::OptionNames names = python_names();
    py::gil_scoped_release release;
    return exp::prepare_run(request, threads, names);
  }();
  const exp::ExperimentParams& ex = schedule.config.experiment;
  fmt::print("erl2d.run {}: {} x {} generations x {} individuals{} x {} episodes of {} steps, {} thread(s), into {}\n",
             config, config_name(ex.method), ex.generations, ex.population,
             ex.controllers_per_body > 1 ? fmt::format(" x {} controllers", ex.controllers_per_body) : "",
             ex.episodes_per_generation, schedule.config.env.episode_steps, threads, schedule.out);
  return execute(schedule, threads, after, std::move(progress));
}

py::tuple resume(const std::string& dir, int threads, std::optional<int> stop_after_generations,
                 std::optional<int> stop_after_episodes, std::optional<int> stop_after_seconds,
                 std::optional<int> parallel_trials, py::object progress) {
  check_threads(threads, parallel_trials);
  const exp::StopAfter after = stop_after(stop_after_generations, stop_after_episodes, stop_after_seconds);
  const exp::RunSchedule schedule = [&] {
    py::gil_scoped_release release;
    return exp::prepare_resume({dir, parallel_trials.value_or(0)}, threads);
  }();
  return execute(schedule, threads, after, std::move(progress));
}

}  // namespace

void add_run(py::module_& m) {
  m.def("_run", &run, py::arg("config"), py::arg("trials"), py::arg("threads"), py::arg("out"), py::arg("force"),
        py::arg("resume"), py::arg("overrides"), py::arg("stop_after"), py::arg("stop_after_episodes"),
        py::arg("stop_after_seconds"), py::arg("parallel_trials"), py::arg("progress"));
  m.def("_resume", &resume, py::arg("run_dir"), py::arg("threads"), py::arg("stop_after"),
        py::arg("stop_after_episodes"), py::arg("stop_after_seconds"), py::arg("parallel_trials"),
        py::arg("progress"));
}

}  // namespace erl2d::python
