// Undamped closed domain: the small mixed-free hemisphere (no road) with its outer border
// left free (no ring dashpots, no damping), loaded at the surface centre by a force pulse that is exactly
// zero after T. Independent references: the discrete energy identities of the two schemes.
//   Newmark average acceleration: E_{n+1} - E_n = 1/2 (f_n + f_{n+1}) . (u_{n+1} - u_n) with
//     E = 1/2 v'Mv + 1/2 u'Ku (the trapezoidal rule conserves quadratic invariants; Hughes, The FEM, 9.3.2),
//     so E after T is constant and equals the work done, to round-off (asserted 1e-6 relative).
//   Central difference (leapfrog): H_{n+1} - H_n = 1/2 f_n . (u_{n+1} - u_{n-1}) with the modified energy
//     H_n = 1/2 v_{n-1/2}' M v_{n-1/2} + 1/2 u_n' K u_{n-1} (Belytschko, Liu & Moran, section 6.2.4), exactly
//     conserved after T; the plain energy of the full-step state oscillates about it by O((omega dt)^2),
//     asserted within 5 % and not growing (first and last thirds of the free motion within 1 %).
//   The same invariant with the consistent mass (order 2: tet10 + wedge15, the explicit default there; the
//     solve by conjugate gradients to 1e-10, the stable step by Lanczos on the pencil), v'Mv in H, 20 ms pulse.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "roadvib/fem/central_difference.hpp"
#include "roadvib/fem/newmark.hpp"
#include "small_meshes.hpp"

using namespace roadvib;
using namespace roadvib::hemisphere;

namespace {

constexpr double kT = 0.04, kF0 = 1000.0;  // pulse length [s], peak [N]

double pulse(double t) {  // F0 sin^2(pi t / T) on [0, T], zero after: the load really ends at T
  return t < kT ? kF0 * std::pow(std::sin(std::numbers::pi * t / kT), 2) : 0.0;
}

struct Closed {
  mesh::GroundMesh mesh;
  GroundSystem sys;
  Eigen::VectorXd f_unit;
};

const Closed& closed(int order) {
  static Closed c[2];
  Closed& k = c[order - 1];
  if (k.sys.dofs.n_dofs() == 0) {
    k.mesh = mesh::build_ground_mesh(test::small_spec(order, false));
    const auto mat = fem::Material::from_speeds("soil", 150, 300, 1900, 0, "soil");
    k.sys = assemble_ground_system(k.mesh, test::uniform_materials(k.mesh, mat), {false, true});
    k.f_unit = point_force(k.sys.dofs, k.mesh.node_sets.at("load").at(0), {0, 0, -1});
  }
  return k;
}

double energy(const GroundSystem& s, const Eigen::VectorXd& u, const Eigen::VectorXd& v, bool lumped) {
  const double kin = lumped ? v.dot(s.M_lumped.cwiseProduct(v)) : v.dot(s.M * v);
  return 0.5 * kin + 0.5 * u.dot(s.K * u);
}

}  // namespace

class ClosedDomain : public ::testing::TestWithParam<int> {};

TEST_P(ClosedDomain, NewmarkConservesEnergyAfterTheLoad) {
  const Closed& c = closed(GetParam());
  ASSERT_EQ(c.sys.n_dashpot_faces, 0u);
  ASSERT_EQ(c.sys.C.nonZeros(), 0);
  const double dt = 2e-3;
  fem::NewmarkAverageAcceleration nm(c.sys.K, c.sys.C, c.sys.M, dt);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(c.sys.dofs.n_dofs());
  nm.initialise(zero, zero, pulse(0) * c.f_unit);
  double work = 0, e_ref = 0, worst = 0;
  Eigen::VectorXd u_old;
  for (int n = 1; n <= 60; ++n) {  // 20 steps of load, 40 free
    const double t0 = (n - 1) * dt, t1 = n * dt;
    u_old = nm.u();
    nm.step(pulse(t1) * c.f_unit);
    work += 0.5 * (pulse(t0) + pulse(t1)) * c.f_unit.dot(nm.u() - u_old);
    if (t1 < kT + 1e-12) continue;
    const double e = energy(c.sys, nm.u(), nm.v(), false);
    if (e_ref == 0) e_ref = e;
    worst = std::max(worst, std::abs(e - e_ref));
  }
  std::printf("order %d: %ld unknowns, Newmark energy after the load %.6e J, work done %.6e J, drift %.2e relative\n",
              GetParam(), static_cast<long>(c.sys.dofs.n_dofs()), e_ref, work, worst / e_ref);
  ASSERT_GT(e_ref, 0);
  EXPECT_LT(worst, 1e-6 * e_ref);
  EXPECT_NEAR(e_ref, work, 1e-6 * work);
}

TEST_P(ClosedDomain, CentralDifferenceEnergyIsBoundedAfterTheLoad) {
  const Closed& c = closed(GetParam());
  ASSERT_EQ(c.sys.M_lumped.size(), c.sys.dofs.n_dofs());
  ASSERT_GT(c.sys.M_lumped.minCoeff(), 0);  // row sums (tet4, wedge6) or HRZ (tet10, wedge15)
  const fem::StableStep st = fem::compute_stable_step(c.sys.K, fem::SparseMatrix(), c.sys.M_lumped);
  const double dt = 0.9 * st.dt_undamped_s;
  fem::CentralDifference cd(c.sys.K, c.sys.C, c.sys.M_lumped, Eigen::VectorXd(), dt);
  const long n_dofs = c.sys.dofs.n_dofs();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n_dofs);
  cd.initialise(zero, zero, pulse(0) * c.f_unit);  // f(0) = 0: v_{-1/2} = 0, u_{-1} = 0, H_0 = 0
  const int n_steps = static_cast<int>(std::ceil(0.12 / dt));
  Eigen::VectorXd u_nm1 = zero;  // u_{n-1}
  double work = 0, h_ref = 0, h_worst = 0, e_dev = 0;
  std::vector<double> e_plain;
  for (int n = 0; n < n_steps; ++n) {
    const double tn = n * dt;
    const Eigen::VectorXd u_n = cd.u();
    cd.step(pulse(tn) * c.f_unit);
    work += 0.5 * pulse(tn) * c.f_unit.dot(cd.u() - u_nm1);
    u_nm1 = u_n;
    if (tn < kT + dt) continue;  // full-step state at t_n = tn known now; the load is zero from T on
    const double h = cd.leapfrog_energy_j();
    if (h_ref == 0) h_ref = h;
    h_worst = std::max(h_worst, std::abs(h - h_ref));
    e_plain.push_back(energy(c.sys, cd.u_prev(), cd.v_prev(), true));
  }
  ASSERT_GT(h_ref, 0);
  for (double e : e_plain) e_dev = std::max(e_dev, std::abs(e - h_ref) / h_ref);
  const std::size_t third = e_plain.size() / 3;
  double first = 0, last = 0;
  for (std::size_t i = 0; i < third; ++i) first += e_plain[i] / third, last += e_plain[e_plain.size() - 1 - i] / third;
  std::printf("order %d: dt %.3e s (stable %.3e s), %d steps: leapfrog energy %.6e J, work %.6e J, drift %.2e; "
              "plain energy within %.2f %%, last/first third %.5f\n",
              GetParam(), dt, st.dt_undamped_s, n_steps, h_ref, work, h_worst / h_ref, 100 * e_dev, last / first);
  EXPECT_LT(h_worst, 1e-9 * h_ref);
  EXPECT_NEAR(h_ref, work, 1e-9 * work);
  EXPECT_LT(e_dev, 0.05);
  EXPECT_LT(std::abs(last / first - 1), 0.01);
}

TEST(ClosedDomainConsistentMass, CentralDifferenceEnergyIsConservedAfterTheLoad) {
  const Closed& c = closed(2);
  fem::CentralDifferenceOptions o;
  o.consistent_mass = &c.sys.M;
  o.mass_solve_tol = 1e-10;
  fem::ConsistentMassSolver ms(c.sys.M, c.sys.M_lumped, o.mass_solve_tol);
  const fem::StableStep st = fem::compute_stable_step(c.sys.K, fem::SparseMatrix(), ms);
  o.stable_step = st;
  const double dt = 0.9 * st.dt_undamped_s;
  fem::CentralDifference cd(c.sys.K, c.sys.C, c.sys.M_lumped, Eigen::VectorXd(), dt, o);
  const long n_dofs = c.sys.dofs.n_dofs();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n_dofs);
  // A shorter pulse than the lumped tests' (the consistent solve costs ~60 products with M per step).
  const double T = 0.02;
  auto load = [&](double t) { return t < T ? kF0 * std::pow(std::sin(std::numbers::pi * t / T), 2) : 0.0; };
  cd.initialise(zero, zero, load(0) * c.f_unit);
  const int n_steps = static_cast<int>(std::ceil((T + 0.008) / dt));  // the pulse and ~55 free steps
  Eigen::VectorXd u_nm1 = zero;
  double work = 0, h_ref = 0, h_worst = 0;
  for (int n = 0; n < n_steps; ++n) {
    const double tn = n * dt;
    const Eigen::VectorXd u_n = cd.u();
    cd.step(load(tn) * c.f_unit);
    work += 0.5 * load(tn) * c.f_unit.dot(cd.u() - u_nm1);
    u_nm1 = u_n;
    if (tn < T + dt) continue;
    const double h = cd.leapfrog_energy_j();
    if (h_ref == 0) h_ref = h;
    h_worst = std::max(h_worst, std::abs(h - h_ref));
  }
  std::printf("order 2, consistent mass: dt %.3e s (stable %.3e s, lumped %.3e s), %d steps, %.1f CG iterations per "
              "step: leapfrog energy %.6e J, work %.6e J, drift %.2e\n",
              dt, st.dt_undamped_s, fem::compute_stable_step(c.sys.K, fem::SparseMatrix(), c.sys.M_lumped).dt_undamped_s,
              n_steps, static_cast<double>(cd.mass_solve_iterations()) / (n_steps + 1), h_ref, work, h_worst / h_ref);
  ASSERT_GT(h_ref, 0);
  EXPECT_LT(h_worst, 1e-9 * h_ref);
  EXPECT_NEAR(h_ref, work, 1e-9 * work);
}

INSTANTIATE_TEST_SUITE_P(Orders, ClosedDomain, ::testing::Values(1, 2));
