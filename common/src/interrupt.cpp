// SIGINT / SIGTERM as an orderly stop (see interrupt.hpp).
#include "roadvib/common/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <string>

namespace roadvib {

namespace {
std::atomic<int> received{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free flag");

extern "C" void on_signal(int sig) {
  received.store(sig);
  std::signal(sig, SIG_DFL);  // a second signal ends the process at once
}
}  // namespace

Interrupted::Interrupted(int sig)
    : std::runtime_error(std::string("interrupted by ") + (sig == SIGTERM ? "SIGTERM" : "SIGINT") +
                         ": stopped; the stage that was running left nothing behind (an output folder is only written when its stage completes)"),
      signal_(sig) {}

void install_interrupt_handlers() {
  static const bool done = [] {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    return true;
  }();
  (void)done;
}

int interrupt_signal() { return received.load(); }

void throw_if_interrupted() {
  if (const int s = received.load()) throw Interrupted(s);
}

}  // namespace roadvib
