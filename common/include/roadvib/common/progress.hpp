// A one-line progress indicator on stderr: "label  42.0 %  elapsed 3.1 s  remaining 4.2 s".
// Quiet when stderr is not a terminal unless forced; never prints more than ~4 times a second.
#pragma once

#include <chrono>
#include <string>

namespace roadvib {

class Progress {
 public:
  explicit Progress(std::string label, bool enabled = true);
  /// fraction in [0, 1]. Throws Interrupted (common/interrupt.hpp) once SIGINT or SIGTERM has arrived.
  void update(double fraction);
  /// The work starts at `fraction` (a resumed run): the remaining time is extrapolated from the work done here.
  void start_at(double fraction) { f0_ = fraction; }
  /// Prints the final 100 % line and a newline.
  void finish();
  double elapsed_s() const;

 private:
  std::string label_;
  bool enabled_, done_ = false;
  double f0_ = 0;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace roadvib
