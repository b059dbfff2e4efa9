// Receivers of the spectral-element box: Lagrange interpolation weights and the state of a leapfrog step.
#include "roadvib/sem/box_receivers.hpp"

#include <fmt/format.h>
#include <stdexcept>

#include "roadvib/common/error.hpp"

namespace roadvib::sem {

ground::Receiver locate_receiver(const ElasticBox& box, std::string name, const std::array<double, 3>& p) {
  const Halo* halo = box.halo();
  if (!halo) return locate_receiver(box.grid(), box.gll(), std::move(name), p);
  // One process's slab: located in the whole box, kept by the rank that owns its element column, whose
  // local box holds every node of that element; the other ranks record zero.
  ground::Receiver r = locate_receiver(halo->global_grid(), box.gll(), std::move(name), p);
  std::size_t ex = 0;
  double xi = 0;
  locate_1d(halo->global_grid().x_m, p[0], ex, xi);
  if (!halo->owns_column(ex)) {
    r.weights.clear();
    return r;
  }
  for (auto& [node, w] : r.weights)
    if (!halo->local_node(node, node)) throw std::logic_error("locate_receiver: a node of an owned element is not local");
  return r;
}

ground::Receiver locate_receiver(const BoxGrid& g, const Gll& gll, std::string name, const std::array<double, 3>& p) {
  std::size_t e[3];
  double xi[3];
  const std::vector<double>* edges[3] = {&g.x_m, &g.y_m, &g.z_m};
  for (int d = 0; d < 3; ++d)
    if (!locate_1d(*edges[d], p[std::size_t(d)], e[d], xi[d]))
      throw InputError("receiver " + name,
                       fmt::format("({:g}, {:g}, {:g}) m lies outside the model (x {:g}..{:g}, y {:g}..{:g}, z {:g}..0 m)",
                                   p[0], p[1], p[2], g.x_m.front(), g.x_m.back(), g.y_m.front(), g.y_m.back(),
                                   g.z_m.front()));
  ground::Receiver r{std::move(name), p, {}};
  const auto lx = lagrange_basis(gll, xi[0]), ly = lagrange_basis(gll, xi[1]), lz = lagrange_basis(gll, xi[2]);
  const auto n = std::size_t(g.order);
  for (std::size_t c = 0; c <= n; ++c)
    for (std::size_t b = 0; b <= n; ++b)
      for (std::size_t a = 0; a <= n; ++a) {
        const double w = lx[a] * ly[b] * lz[c];
        if (std::abs(w) > 1e-14) r.weights.emplace_back(g.node(e[0] * n + a, e[1] * n + b, e[2] * n + c), w);
      }
  return r;
}

void step_state(const std::vector<ground::Receiver>& receivers, const ExplicitStepper& s, std::vector<double>& state) {
  state.assign(ground::kReceiverComponents * receivers.size(), 0.0);
  const auto &u = s.u_prev(), &v0 = s.v_half_prev(), &v1 = s.v_half();
  for (std::size_t r = 0; r < receivers.size(); ++r) {
    double* out = state.data() + ground::kReceiverComponents * r;
    for (const auto& [node, w] : receivers[r].weights)
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = 3 * node + std::size_t(c);
        out[c] += w * u[i];
        out[3 + c] += w * 0.5 * (v0[i] + v1[i]);
        out[6 + c] += w * (v1[i] - v0[i]) / s.dt();
      }
  }
}

void record_step(ground::ReceiverRecorder& recorder, const ExplicitStepper& s) {
  std::vector<double> state;
  step_state(recorder.receivers(), s, state);
  recorder.record(s.t() - s.dt(), state);
}

}  // namespace roadvib::sem
