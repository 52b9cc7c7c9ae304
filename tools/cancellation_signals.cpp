#include "tools/cancellation_signals.h"

#include <atomic>
#include <csignal>

namespace meshinv::cli {
namespace {

// Lock-free, hence async-signal-safe to store from a handler.
std::atomic<bool> requested{false};
std::atomic<int> requested_by{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

extern "C" void on_cancellation_signal(int number) {
  if (requested.load()) {
    std::signal(number, SIG_DFL);
    std::raise(number);
    return;
  }
  requested_by.store(number);
  requested.store(true);
}

}  // namespace

void install_cancellation_signals() {
  struct sigaction action = {};
  action.sa_handler = on_cancellation_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // reads and writes go on; the work stops at its next poll
  for (const int number : {SIGINT, SIGTERM}) sigaction(number, &action, nullptr);
}

const Cancellation& cli_cancellation() {
  static const Cancellation cancellation(requested);
  return cancellation;
}

int cancellation_signal() { return requested_by.load(); }

}  // namespace meshinv::cli
