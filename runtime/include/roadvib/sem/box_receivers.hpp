// Receivers of the spectral-element box at any coordinates: the field is interpolated with the element's
// tensor-product Lagrange basis on its GLL nodes (not the nearest node). Records, after each step, the
// state at the step's start t_n: u_n, the centred velocity (v_{n-1/2} + v_{n+1/2}) / 2 and the
// acceleration (v_{n+1/2} - v_{n-1/2}) / dt (the leapfrog's own, consistent with its update).
// Table layout of receivers.csv: t_s, then NAME_ux_m, NAME_uy_m, NAME_uz_m, NAME_vx_m_s, ..., NAME_az_m_s2.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "roadvib/common/csv.hpp"
#include "roadvib/sem/explicit_stepper.hpp"

namespace roadvib::sem {

struct BoxReceiver {
  std::string name;
  std::array<double, 3> position_m{};
  std::vector<std::pair<std::size_t, double>> weights;  ///< (node, weight)
};

/// Locates a receiver; InputError("receiver NAME", ...) when it lies outside the box.
BoxReceiver locate_receiver(const ElasticBox& box, std::string name, const std::array<double, 3>& p);

class BoxRecorder {
 public:
  explicit BoxRecorder(std::vector<BoxReceiver> receivers) : rec_(std::move(receivers)) {}
  /// Call after each ExplicitStepper::step; keeps every `every`-th state.
  void record(const ExplicitStepper& s);
  const std::vector<BoxReceiver>& receivers() const { return rec_; }
  const std::vector<double>& t_s() const { return t_; }
  /// Component k (0..8: ux uy uz vx vy vz ax ay az) of receiver r.
  const std::vector<double>& series(std::size_t r, int k) const { return data_[9 * r + std::size_t(k)]; }
  Table table() const;

 private:
  std::vector<BoxReceiver> rec_;
  std::vector<double> t_;
  std::vector<std::vector<double>> data_;
};

}  // namespace roadvib::sem
