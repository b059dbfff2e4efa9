// Interrupts (Ctrl-C, SIGINT; SIGTERM from a batch system) as an orderly stop: the signal handler only sets
// a flag; the long loops call throw_if_interrupted() (Progress::update does), which throws Interrupted; the
// program's exceptions path (program.hpp: guarded) unwinds, so the output folders' destructors remove what
// was staged, and the process exits 128 + the signal's number (130 for SIGINT). A second signal while the
// first unwinds ends the process at once (the default action is restored by the first).
#pragma once

#include <stdexcept>

namespace roadvib {

class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// Installs the handlers for SIGINT and SIGTERM (idempotent).
void install_interrupt_handlers();
/// The signal received since the handlers were installed, 0 if none.
int interrupt_signal();
/// Throws Interrupted if a signal has been received.
void throw_if_interrupted();

}  // namespace roadvib
