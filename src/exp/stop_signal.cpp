#include "exp/stop_signal.h"

#include <csignal>
#include <mutex>
#include <unistd.h>

namespace erl2d::exp {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int sig) {
  if (g_stop.exchange(true)) {  // second signal: the user insists
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  static const char msg[] = "\nerl2d: stop requested: finishing the current episodes, then snapshot and exit\n";
  (void)!write(STDERR_FILENO, msg, sizeof msg - 1);
}

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGUSR1};
std::mutex g_install_mutex;
bool g_installed = false;
struct sigaction g_previous[3];

}  // namespace

void request_stop() { g_stop = true; }

bool stop_requested() { return g_stop.load(); }

const std::atomic<bool>& install_stop_signal_handlers() {
  std::lock_guard<std::mutex> lock(g_install_mutex);
  if (!g_installed) {
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &sa, &g_previous[i]);
    g_installed = true;
  }
  return g_stop;
}

void uninstall_stop_signal_handlers() {
  std::lock_guard<std::mutex> lock(g_install_mutex);
  if (g_installed) {
    for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &g_previous[i], nullptr);
    g_installed = false;
  }
  g_stop = false;
}

StopRule stop_rule_with_signals(const StopAfter& after) {
  StopRule rule{&install_stop_signal_handlers(), after.generations, static_cast<std::size_t>(after.episodes)};
  if (after.seconds > 0) rule.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(after.seconds);
  return rule;
}

}  // namespace erl2d::exp
