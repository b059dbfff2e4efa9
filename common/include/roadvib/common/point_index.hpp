// Merging of coincident points: a hash of points quantised to a tolerance, looked up in the 27 cells around a
// point so that two points closer than the tolerance always meet, whichever side of a cell edge rounding puts
// them. Used to number the shared nodes of elements that were generated one by one (the hexahedral hemisphere's
// blocks, the spectral elements' GLL points).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace roadvib {

class PointIndex {
 public:
  /// tolerance_m: points closer than this (in every coordinate) are the same point.
  explicit PointIndex(double tolerance_m) : tol_(tolerance_m) {}

  static constexpr std::uint32_t kNone = 0xffffffffu;

  /// The index of a point within the tolerance of p, or kNone.
  std::uint32_t find(const std::array<double, 3>& p) const {
    const auto c = cell(p);
    for (long dz = -1; dz <= 1; ++dz)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dx = -1; dx <= 1; ++dx) {
          const auto it = map_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == map_.end()) continue;
          for (const std::uint32_t i : it->second) {
            const auto& q = points_[i];
            if (std::abs(q[0] - p[0]) <= tol_ && std::abs(q[1] - p[1]) <= tol_ && std::abs(q[2] - p[2]) <= tol_) return i;
          }
        }
    return kNone;
  }

  /// The index of p: an earlier point within the tolerance, or a new index (points().size() before the call).
  std::uint32_t insert(const std::array<double, 3>& p) {
    if (const std::uint32_t found = find(p); found != kNone) return found;
    const auto c = cell(p);
    const auto i = static_cast<std::uint32_t>(points_.size());
    points_.push_back(p);
    map_[key(c)].push_back(i);
    return i;
  }
  const std::vector<std::array<double, 3>>& points() const { return points_; }

 private:
  std::array<long, 3> cell(const std::array<double, 3>& p) const {
    return {std::lround(p[0] / tol_), std::lround(p[1] / tol_), std::lround(p[2] / tol_)};
  }
  static std::uint64_t key(const std::array<long, 3>& c) {
    // 21 bits per coordinate (cells of the tolerance: +-1e6 tolerances around the origin), wrapped beyond.
    const auto b = [](long v) { return static_cast<std::uint64_t>(v) & 0x1fffffULL; };
    return b(c[0]) | (b(c[1]) << 21) | (b(c[2]) << 42);
  }
  double tol_;
  std::vector<std::array<double, 3>> points_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> map_;
};

}  // namespace roadvib
