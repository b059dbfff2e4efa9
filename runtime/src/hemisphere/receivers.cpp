// Receivers: locating them (PointLocator), their interpolation weights through the element shape functions
// and the tie transformation, and the recorder behind receivers.csv.
#include "roadvib/hemisphere/receivers.hpp"

#include <fmt/format.h>

#include <map>
#include <set>

#include "element_access.hpp"
#include "roadvib/common/error.hpp"

namespace roadvib::hemisphere {

std::array<double, 3> Receiver::interpolate(const Eigen::VectorXd& field) const {
  std::array<double, 3> out{0, 0, 0};
  for (const auto& [node, w] : weights)
    for (int d = 0; d < 3; ++d) out[static_cast<std::size_t>(d)] += w * field[static_cast<long>(3 * node) + d];
  return out;
}

std::vector<Receiver> locate_receivers(const mesh::GroundMesh& mesh, const DofMap& dofs,
                                       const std::vector<ReceiverSpec>& specs) {
  std::set<std::string> names;
  for (const auto& s : specs) {
    const std::string item = "receiver " + s.name;
    require(!s.name.empty(), "receiver", "a receiver needs a name");
    require(s.name.find_first_of(",\"\n\r ") == std::string::npos, item, "names must not contain commas, quotes or blanks");
    require(names.insert(s.name).second, item, "the name is used twice");
  }
  const PointLocator locator(mesh);
  std::vector<Receiver> out;
  double N[20];
  for (const auto& s : specs) {
    const auto loc = locator.locate(s.position_m);
    if (!loc)
      throw InputError("receiver " + s.name, fmt::format("the point ({:g}, {:g}, {:g}) m lies outside the model",
                                                         s.position_m[0], s.position_m[1], s.position_m[2]));
    Receiver r{s.name, s.position_m, *loc, {}};
    const auto& k = mesh::kernel_of(loc->type);
    k.shape_values(loc->xi.data(), N);
    const std::size_t* nodes = detail::block_of(mesh, loc->type).nodes(loc->element);
    std::map<std::size_t, double> w;
    for (int a = 0; a < k.n_nodes; ++a)
      for (std::size_t m = 0; m < dofs.n_masters(nodes[a]); ++m) w[dofs.master(nodes[a], m)] += N[a] * dofs.weight(nodes[a], m);
    r.weights.assign(w.begin(), w.end());
    out.push_back(std::move(r));
  }
  return out;
}

ReceiverRecorder::ReceiverRecorder(std::vector<Receiver> receivers)
    : receivers_(std::move(receivers)), data_(9 * receivers_.size()) {}

void ReceiverRecorder::record(double t_s, const Eigen::VectorXd& u, const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  t_.push_back(t_s);
  for (std::size_t r = 0; r < receivers_.size(); ++r) {
    const Eigen::VectorXd* f[3] = {&u, &v, &a};
    for (int q = 0; q < 3; ++q) {
      const auto x = receivers_[r].interpolate(*f[q]);
      for (int d = 0; d < 3; ++d) data_[9 * r + static_cast<std::size_t>(3 * q + d)].push_back(x[static_cast<std::size_t>(d)]);
    }
  }
}

Table ReceiverRecorder::table() const {
  Table t;
  t.add_column("t_s", t_);
  static const char* suffix[9] = {"ux_m", "uy_m", "uz_m", "vx_m_s", "vy_m_s", "vz_m_s", "ax_m_s2", "ay_m_s2", "az_m_s2"};
  for (std::size_t r = 0; r < receivers_.size(); ++r)
    for (int c = 0; c < 9; ++c) t.add_column(receivers_[r].name + "_" + suffix[c], series(r, c));
  return t;
}

}  // namespace roadvib::hemisphere
