// Receivers of the ground step at any coordinates: the element containing the point is
// found by a bounding-box grid search and the inverse isoparametric map (Newton on x(xi) = p), and the
// field is interpolated with that element's shape functions (not the nearest node). Output: receivers.csv
// with t_s then NAME_ux_m, NAME_uy_m, NAME_uz_m, NAME_vx_m_s, ..., NAME_az_m_s2 per receiver.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "roadvib/common/csv.hpp"
#include "roadvib/hemisphere/dof_map.hpp"

namespace roadvib::hemisphere {

struct ReceiverSpec {
  std::string name;
  mesh::Vec3 position_m{};
};

/// Where a point lies: block type, element index, reference coordinates (the kernels' reference element).
struct PointLocation {
  mesh::ElementType type = mesh::ElementType::tet4;
  std::size_t element = 0;
  std::array<double, 3> xi{};
};

/// Bounding-box grid over the elements of a mesh; locate() runs the inverse map on the candidates.
class PointLocator {
 public:
  explicit PointLocator(const mesh::GroundMesh& mesh);
  /// The element containing p (tolerance 1e-9 in reference coordinates), or nothing when p is outside.
  std::optional<PointLocation> locate(const mesh::Vec3& p) const;

 private:
  struct Item {
    unsigned char block;
    std::size_t element;
  };
  const mesh::GroundMesh& mesh_;
  std::array<double, 3> lo_{}, cell_{};
  std::array<long, 3> dims_{};
  std::vector<std::size_t> start_;
  std::vector<Item> items_;
};

/// A located receiver: the field at it is sum_k weight_k u(reduced node_k).
struct Receiver {
  std::string name;
  mesh::Vec3 position_m{};
  PointLocation location;
  std::vector<std::pair<std::size_t, double>> weights;  ///< (reduced node, weight)
  /// The interpolated vector (x, y, z) of a reduced field (3 per reduced node).
  std::array<double, 3> interpolate(const Eigen::VectorXd& field) const;
};

/// Locates every receiver; InputError("receiver NAME", ...) for a point outside the model or a name that
/// is empty, repeated or not usable in a CSV header.
std::vector<Receiver> locate_receivers(const mesh::GroundMesh& mesh, const DofMap& dofs,
                                       const std::vector<ReceiverSpec>& specs);

/// Time series of u, v, a at the receivers.
class ReceiverRecorder {
 public:
  explicit ReceiverRecorder(std::vector<Receiver> receivers);
  void record(double t_s, const Eigen::VectorXd& u, const Eigen::VectorXd& v, const Eigen::VectorXd& a);
  const std::vector<Receiver>& receivers() const { return receivers_; }
  const std::vector<double>& t_s() const { return t_; }
  /// Component c of receiver r: 0-2 u x y z [m], 3-5 v [m/s], 6-8 a [m/s^2].
  const std::vector<double>& series(std::size_t r, int c) const { return data_[9 * r + static_cast<std::size_t>(c)]; }
  /// The table of receivers.csv (t_s, then NAME_ux_m ... NAME_az_m_s2 per receiver).
  Table table() const;

 private:
  std::vector<Receiver> receivers_;
  std::vector<double> t_;
  std::vector<std::vector<double>> data_;
};

}  // namespace roadvib::hemisphere
