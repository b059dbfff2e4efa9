// Receivers: locating them (PointLocator) and their interpolation weights through the element shape
// functions and the tie transformation.
#include "roadvib/hemisphere/receivers.hpp"

#include <fmt/format.h>

#include <map>
#include <set>

#include "element_access.hpp"
#include "roadvib/common/error.hpp"

namespace roadvib::hemisphere {

std::vector<ground::Receiver> locate_receivers(const mesh::GroundMesh& mesh, const DofMap& dofs,
                                               const std::vector<ReceiverSpec>& specs) {
  std::set<std::string> names;
  for (const auto& s : specs) {
    const std::string item = "receiver " + s.name;
    require(!s.name.empty(), "receiver", "a receiver needs a name");
    require(s.name.find_first_of(",\"\n\r ") == std::string::npos, item, "names must not contain commas, quotes or blanks");
    require(names.insert(s.name).second, item, "the name is used twice");
  }
  const PointLocator locator(mesh);
  std::vector<ground::Receiver> out;
  double N[20];
  for (const auto& s : specs) {
    const auto loc = locator.locate(s.position_m);
    if (!loc)
      throw InputError("receiver " + s.name, fmt::format("the point ({:g}, {:g}, {:g}) m lies outside the model",
                                                         s.position_m[0], s.position_m[1], s.position_m[2]));
    ground::Receiver r{s.name, s.position_m, {}};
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

}  // namespace roadvib::hemisphere
