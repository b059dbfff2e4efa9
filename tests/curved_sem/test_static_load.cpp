// The sustained weight on the hexahedral hemisphere: a vertical force switched on smoothly and held settles, with
// the dashpots and the viscous springs on the sphere (alpha_N = 2, alpha_T = 1, the hemisphere's default), to
// Boussinesq's static surface deflection u_z(r) = F (1 - nu) / (2 pi G r) (Johnson, Contact Mechanics, 1985,
// eq. 3.18) on two radii, where the dashpots alone drift.
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

#include "roadvib/curved_sem/curved_stepper.hpp"

using namespace roadvib;
using namespace roadvib::curved_sem;

namespace {

/// u_z at the surface points r = 4 and 8 m on +y after a force F switched on over 0.3 s and held to 1.5 s.
std::array<double, 2> settled(bool springs, int order = 3, double h = 2.4, double an = 1.33, double at = 0.67, double R = 24) {
  mesh::HexHemisphereSpec s;
  s.radius_m = R, s.size_m = h;
  const auto m = mesh::build_hex_hemisphere(s);
  const auto soil = fem::Material::from_speeds("soil", 150, 300, 1900, 0, "soil");
  CurvedElastic model(m, order, {soil}, [](const std::array<double, 3>&) { return std::uint16_t(0); });
  if (springs) model.set_boundary_springs(an, at);
  const double lambda = max_eigenvalue(model);
  CurvedStepper st(model, 0.9 * stable_step_s(model, 1.05 * lambda), lambda);
  const auto r4 = locate_receiver(m, model, "r4", {0, 4, 0}), r8 = locate_receiver(m, model, "r8", {0, 8, 0});
  std::size_t origin = 0;
  const auto& nodes = model.mesh().nodes;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (std::hypot(nodes[i][0], nodes[i][1], nodes[i][2]) < 1e-9) origin = i;
  const double F = 1e5;
  std::vector<std::pair<std::size_t, double>> f{{3 * origin + 2, 0.0}};
  while (st.t() < 3.0) {
    const double t = st.t(), w = t < 0.3 ? 0.5 * (1 - std::cos(std::numbers::pi * t / 0.3)) : 1.0;
    f[0].second = -0.25 * F * w;  // the quarter's share, downward
    st.step(f);
  }
  return {r4.interpolate(st.u().data())[2], r8.interpolate(st.u().data())[2]};
}

}  // namespace

TEST(CurvedSemStaticLoad, SpringsSettleToBoussinesq) {
  const double F = 1e5, nu = 1.0 / 3.0, G = 1900 * 150 * 150;
  for (double R : {24.0, 36.0}) {
    const auto u = settled(true, 3, 2.4, 2.0, 1.0, R);
    for (int k = 0; k < 2; ++k) {
      const double r = k == 0 ? 4 : 8;
      const double exact = -F * (1 - nu) / (2 * std::numbers::pi * G * r);
      std::printf("R = %g m, r = %g m: u_z %.4g mm, Boussinesq %.4g mm (%+.1f %%)\n", R, r, 1e3 * u[std::size_t(k)],
                  1e3 * exact, 100 * (u[std::size_t(k)] / exact - 1));
      EXPECT_NEAR(u[std::size_t(k)] / exact, 1, 0.03);  // measured: within 1.7 %
    }
  }
  // The springs of the box (alpha_N 1.33, alpha_T 0.67) leave it 11 and 23 % too soft at 4 and 8 m on R = 24 m; the
  // dashpots alone let the sustained load drive the model down.
  const auto soft = settled(true, 3, 2.4, 1.33, 0.67, 24), drift = settled(false);
  EXPECT_GT(std::abs(soft[1]), 1.15 * F * (1 - nu) / (2 * std::numbers::pi * G * 8));
  EXPECT_GT(std::abs(drift[1]), 3 * F * (1 - nu) / (2 * std::numbers::pi * G * 8));
}
