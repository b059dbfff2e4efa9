// Receivers of the ground step at any coordinates: the element containing the point is found by a
// bounding-box grid search and the inverse isoparametric map (Newton on x(xi) = p), and the field is
// interpolated with that element's shape functions (not the nearest node), through the tie transformation
// onto the reduced nodes. The recorder and receivers.csv are the ground layer's (ground/receivers.hpp).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "roadvib/ground/receivers.hpp"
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

/// Locates every receiver: its weights are over the reduced nodes (3 values per reduced node in a field).
/// InputError("receiver NAME", ...) for a point outside the model or a name that is empty, repeated or not
/// usable in a CSV header.
std::vector<ground::Receiver> locate_receivers(const mesh::GroundMesh& mesh, const DofMap& dofs,
                                               const std::vector<ReceiverSpec>& specs);

}  // namespace roadvib::hemisphere
