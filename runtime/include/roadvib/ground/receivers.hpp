// Receivers of the ground step and their recorder, the same on both routes. A receiver is a named point
// whose field value is a weighted sum of nodal values, sum_k w_k f(node_k); the weights are the route's
// interpolation at the point (shape functions of the containing tetrahedron or prism, or the Lagrange basis
// of a spectral element) and are computed there. The recorder keeps u, v and a at every receiver per
// recorded time; its table is receivers.csv: t_s, then NAME_ux_m, NAME_uy_m, NAME_uz_m, NAME_vx_m_s, ...,
// NAME_az_m_s2 per receiver.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "roadvib/common/csv.hpp"

namespace roadvib::ground {

struct Receiver {
  std::string name;
  std::array<double, 3> position_m{};
  std::vector<std::pair<std::size_t, double>> weights;  ///< (node, weight)
  /// The interpolated vector (x, y, z) of a field with 3 values per node.
  std::array<double, 3> interpolate(const double* field) const;
};

/// Values recorded per receiver and time: 0-2 u x y z [m], 3-5 v [m/s], 6-8 a [m/s^2].
inline constexpr std::size_t kReceiverComponents = 9;

class ReceiverRecorder {
 public:
  explicit ReceiverRecorder(std::vector<Receiver> receivers = {});
  /// Appends time t and the state at it: state[9 r + c] is component c of receiver r.
  void record(double t_s, std::span<const double> state);
  /// Appends time t and the fields u, v, a (3 values per node each) interpolated at every receiver.
  void record(double t_s, const double* u, const double* v, const double* a);

  const std::vector<Receiver>& receivers() const { return receivers_; }
  const std::vector<double>& t_s() const { return t_; }
  /// Component c (0..8, see kReceiverComponents) of receiver r.
  const std::vector<double>& series(std::size_t r, int c) const {
    return data_[kReceiverComponents * r + static_cast<std::size_t>(c)];
  }
  /// The table of receivers.csv.
  Table table() const;
  /// Every recorded series (component c of receiver r at 9 r + c), and their replacement by records kept
  /// elsewhere (a checkpoint): `data` must hold 9 series per receiver, each as long as `t_s`.
  const std::vector<std::vector<double>>& data() const { return data_; }
  void restore(std::vector<double> t_s, std::vector<std::vector<double>> data);

 private:
  std::vector<Receiver> receivers_;
  std::vector<double> t_;
  std::vector<std::vector<double>> data_;
};

}  // namespace roadvib::ground
