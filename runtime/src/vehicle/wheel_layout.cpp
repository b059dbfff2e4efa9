// wheel_layout: axles by the tyres' design x (front to rear), wheels by their design y (+y first); a planar
// model's tyre unfolded into two wheels at -+track/2 with half its force each.
#include "roadvib/vehicle/wheel_layout.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numeric>

#include "roadvib/common/error.hpp"

namespace roadvib::vehicle {

namespace {
// Tyres closer than this along x belong to one axle, m.
constexpr double kAxleTolM = 1e-3;
// A tyre within this of y = 0 lies on the centre line, m.
constexpr double kCentreTolM = 1e-9;
}  // namespace

void design_position(const MultibodyModel& model, int k, double pos[3]) {
  const int na = model.n_all(), nf = model.n_free();
  std::vector<double> q(na, 0.0), qd(na, 0.0), qdd(na, 0.0), jac(3 * na), dv(3 * std::max(1, nf));
  model.imposed(0.0, q.data() + nf, qd.data() + nf, qdd.data() + nf);
  PointKinematics pk;
  pk.jac = jac.data();
  pk.dvel_dq = dv.data();
  model.point(k, 0.0, q.data(), qd.data(), pk);
  for (int i = 0; i < 3; ++i) pos[i] = pk.pos[i];
}

WheelLayout wheel_layout(const MultibodyModel& model, std::optional<double> track_width_m,
                         const std::string& track_item) {
  WheelLayout L;
  for (const auto& fe : model.force_elements()) {
    if (fe.type != "tyre") continue;
    double p[3];
    design_position(model, fe.point_a, p);
    L.tyre_x_m.push_back(p[0]);
    L.tyre_y_m.push_back(p[1]);
  }
  const int nt = static_cast<int>(L.tyre_x_m.size());
  if (nt == 0) throw InputError("--model", fmt::format("model '{}' declares no tyre", model.name()));
  L.planar = std::all_of(L.tyre_y_m.begin(), L.tyre_y_m.end(), [](double y) { return std::abs(y) <= kCentreTolM; });
  if (L.planar) {
    L.track_width_m = track_width_m.value_or(kDefaultTrackWidthM);
    if (!std::isfinite(L.track_width_m) || !(L.track_width_m > 0))
      throw InputError(track_item, fmt::format("must be a finite width > 0 m, got {:g}", L.track_width_m));
  } else if (track_width_m) {
    std::string ys;
    for (double y : L.tyre_y_m) ys += fmt::format("{}{:g}", ys.empty() ? "" : ", ", y);
    throw InputError(track_item, fmt::format("model '{}' is 3D: its wheels' lateral positions come from the model "
                                             "(tyres at y = {} m); leave the track width out",
                                             model.name(), ys));
  }
  // Axles: tyres sorted front to rear, grouped where their x agree.
  std::vector<int> order(nt);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return L.tyre_x_m[a] > L.tyre_x_m[b]; });
  L.tyre_axle.assign(nt, 0);
  std::vector<std::vector<int>> axles;
  for (int t : order) {
    if (axles.empty() || L.tyre_x_m[axles.back().front()] - L.tyre_x_m[t] > kAxleTolM) axles.emplace_back();
    axles.back().push_back(t);
    L.tyre_axle[t] = static_cast<int>(axles.size()) - 1;
  }
  L.n_axles = static_cast<int>(axles.size());
  for (int a = 0; a < L.n_axles; ++a) {
    std::vector<Wheel> w;
    for (int t : axles[a]) {
      if (L.planar) {
        w.push_back({t, a, 0.5, 0.5 * L.track_width_m, true});
        w.push_back({t, a, 0.5, -0.5 * L.track_width_m, true});
      } else {
        w.push_back({t, a, 1.0, L.tyre_y_m[t], false});
      }
    }
    std::stable_sort(w.begin(), w.end(), [](const Wheel& p, const Wheel& q) { return p.y_m > q.y_m; });
    L.wheels.insert(L.wheels.end(), w.begin(), w.end());
  }
  return L;
}

}  // namespace roadvib::vehicle
