// Resources a run takes: the peak resident memory of this process and the wall-clock time of a stage.
#pragma once

#include <chrono>

namespace roadvib {

/// Peak resident set size of this process so far, MB (VmHWM of /proc/self/status; 0 where it is missing).
double peak_rss_mb();

/// Resident set size of this process now, MB (VmRSS of /proc/self/status; 0 where it is missing): the base
/// of a stage's memory estimate (the program, its libraries and what earlier stages of the process keep).
double rss_mb();

/// Memory this machine makes available to a new allocation, MB (MemAvailable of /proc/meminfo; physical
/// memory from sysconf where that is missing).
double available_memory_mb();

/// Wall-clock seconds since construction or the last restart (steady clock).
class Stopwatch {
 public:
  Stopwatch() : t0_(std::chrono::steady_clock::now()) {}
  void restart() { t0_ = std::chrono::steady_clock::now(); }
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }

 private:
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace roadvib
