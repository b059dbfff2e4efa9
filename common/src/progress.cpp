// Progress: percentage, elapsed and estimated remaining time, rewritten in place with '\r'.
#include "roadvib/common/progress.hpp"

#include "roadvib/common/interrupt.hpp"

#include <unistd.h>

#include <cstdio>

namespace roadvib {

Progress::Progress(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled), start_(std::chrono::steady_clock::now()), last_(start_) {}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(double fraction) {
  throw_if_interrupted();  // every long loop passes here, shown or not
  if (!enabled_ || done_) return;
  auto now = std::chrono::steady_clock::now();
  bool tty = ::isatty(2);
  // On a terminal the line is rewritten 4 times a second; in a log, one line every 5 s.
  if (std::chrono::duration<double>(now - last_).count() < (tty ? 0.25 : 5.0)) return;
  last_ = now;
  double el = elapsed_s();
  double rem = fraction - f0_ > 1e-9 ? el * (1.0 - fraction) / (fraction - f0_) : 0.0;
  std::fprintf(stderr, "%s%s %5.1f %%  elapsed %.1f s  remaining %.1f s%s", tty ? "\r" : "", label_.c_str(),
               100.0 * fraction, el, rem, tty ? "   " : "\n");
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_ || done_) return;
  done_ = true;
  std::fprintf(stderr, "%s%s 100.0 %%  elapsed %.1f s\n", ::isatty(2) ? "\r" : "", label_.c_str(), elapsed_s());
}

}  // namespace roadvib
