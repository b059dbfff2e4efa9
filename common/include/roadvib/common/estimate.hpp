// What a run will take, estimated from its sizes before it allocates or steps: memory (a run beyond the
// memory this machine has available is refused, naming the figures and the options that reduce them) and
// wall time (printed, never refused: there is no hard limit). Every program prints one line,
//   estimate: 111 MB, 42 s (memory: model 32, stepping 66, records 0, base 12 MB; time: setup 2, stepping 40 s; ...)
// and writes the same figures as a JSON object ("estimate") in its summary, beside the measured ones.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace roadvib {

struct Estimate {
  std::vector<std::pair<std::string, double>> memory_mb;  ///< named parts, MB (their sum is the estimate)
  std::vector<std::pair<std::string, double>> time_s;     ///< named parts, s (their sum is the estimate)
  std::string basis;  ///< how the time was found, e.g. "31 ns per DOF-step, the kernel timed at startup"

  double total_mb() const;
  double total_s() const;
  /// The part of that name (0 when there is none).
  double memory_part_mb(const std::string& name) const;
  double time_part_s(const std::string& name) const;
  Estimate& add_memory(std::string name, double mb);
  Estimate& add_time(std::string name, double s);
  /// Sets the memory part of that name (added when there is none).
  Estimate& set_memory(const std::string& name, double mb);
};

/// "estimate: 111 MB, 42 s (memory: model 32, stepping 66 MB; time: setup 2, stepping 40 s; BASIS)".
std::string format_estimate(const Estimate& e);

/// The fraction of the available memory (available_memory_mb) a run may plan to use.
inline constexpr double kUsableMemoryFraction = 0.9;

/// InputError(option) when the memory estimate exceeds kUsableMemoryFraction of the memory available now,
/// with both figures, the parts and `reduce` (what the user can change, e.g. "a larger --size-m").
void require_memory(const Estimate& e, const std::string& option, const std::string& reduce);

/// {"memory_mb": total, "seconds": total, "memory_parts_mb": {...}, "time_parts_s": {...}, "basis": "..."}.
nlohmann::json estimate_json(const Estimate& e);

/// Seconds per call of `work`: one untimed call (first touch of the memory, caches), then calls repeated until
/// at least `min_calls` have run and `min_s` has passed (at most 1000); the median of the timed calls (the
/// machine as it is now: a few calls disturbed by other load do not count).
template <class Work>
double seconds_per_call(Work&& work, int min_calls = 5, double min_s = 0.05) {
  using clock = std::chrono::steady_clock;
  work();
  std::vector<double> s;
  double spent = 0;
  while ((int(s.size()) < min_calls || spent < min_s) && s.size() < 1000) {
    const auto t0 = clock::now();
    work();
    s.push_back(std::chrono::duration<double>(clock::now() - t0).count());
    spent += s.back();
  }
  std::nth_element(s.begin(), s.begin() + std::ptrdiff_t(s.size() / 2), s.end());
  return s[s.size() / 2];
}

}  // namespace roadvib
