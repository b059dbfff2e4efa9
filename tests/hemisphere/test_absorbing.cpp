// Absorbing ring: energy reflected back into the domain by the Lysmer-Kuhlemeyer dashpots
// against what a fixed border reflects. A small hemisphere (point-load mesh, tet4), a Ricker point force at the
// surface centre, implicit Newmark, undamped soil; the same mesh run twice: with the ring dashpots, and
// with every node of the ring's outer faces fixed (no dashpots). E = 1/2 v'Mv + 1/2 u'Ku over the domain.
//
// "After the direct wave has left", from travel times: the force is negligible after t_end = t0 + 1.5 / f0
// (Ricker envelope exp(-pi^2 f0^2 (t - t0)^2) < 3e-10 there), and the slowest direct wave, the Rayleigh wave
// (c_R > 0.87 Cs for every Poisson ratio, Viktorov's c_R / Cs = (0.87 + 1.12 nu) / (1 + nu)), has crossed the
// outer radius R by t_after = t_end + R / (0.87 Cs). What is inside from then on is reflected (or trapped)
// energy; its largest value over [t_after, t_after + R / Cs] is compared. With the fixed border all of it
// stays; with the dashpots it must be below 5 % of that.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "roadvib/fem/newmark.hpp"
#include "roadvib/ground/ricker.hpp"
#include "roadvib/hemisphere/point_load.hpp"

using namespace roadvib;
using namespace roadvib::hemisphere;

namespace {

struct EnergyHistory {
  std::vector<double> t_s, energy_j;
};

/// The submatrix of the DOFs k with index[k] >= 0, renumbered index[k] (S^T A S for the selection S).
SparseMatrix restrict_to(const SparseMatrix& A, const std::vector<int>& index, int n_kept) {
  std::vector<Eigen::Triplet<double>> t;
  for (long c = 0; c < A.outerSize(); ++c) {
    if (index[static_cast<std::size_t>(c)] < 0) continue;
    for (SparseMatrix::InnerIterator it(A, c); it; ++it)
      if (const int r = index[static_cast<std::size_t>(it.row())]; r >= 0)
        t.emplace_back(r, index[static_cast<std::size_t>(c)], it.value());
  }
  SparseMatrix B(n_kept, n_kept);
  B.setFromTriplets(t.begin(), t.end());
  return B;
}

EnergyHistory newmark_energy(const SparseMatrix& K, const SparseMatrix& C, const SparseMatrix& M, const Eigen::VectorXd& f_unit,
                   const PointLoadCase& c, double t_end_s) {
  EnergyHistory r;
  fem::NewmarkAverageAcceleration nm(K, C, M, c.dt_s);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(K.rows());
  nm.initialise(zero, zero, ground::ricker(0, c.f0_hz, c.t0_s, c.force_N) * f_unit);
  const int n_steps = static_cast<int>(std::ceil(t_end_s / c.dt_s));
  for (int n = 1; n <= n_steps; ++n) {
    const double t = n * c.dt_s;
    nm.step(ground::ricker(t, c.f0_hz, c.t0_s, c.force_N) * f_unit);
    r.t_s.push_back(t);
    r.energy_j.push_back(0.5 * nm.v().dot(M * nm.v()) + 0.5 * nm.u().dot(K * nm.u()));
  }
  return r;
}

double max_in(const EnergyHistory& r, double a, double b) {
  double m = 0;
  for (std::size_t i = 0; i < r.t_s.size(); ++i)
    if (r.t_s[i] >= a && r.t_s[i] <= b) m = std::max(m, r.energy_j[i]);
  return m;
}

}  // namespace

TEST(GroundAbsorbingRing, ReflectsBelowFivePercentOfAFixedBorder) {
  // R = 8 m, tet4 of 0.7 m, Cs = 150 m/s, Cp = 260 m/s (nu = 0.25), f0 = 20 Hz: 10 elements per shear
  // wavelength at f0, R = 1.07 lambda_S(f0) (a severe case for a local absorbing border).
  PointLoadCase in;
  in.layers = {{0, fem::Material::from_speeds("halfspace", 150, 260, 1900, 0, "halfspace")}};
  in.f0_hz = 20;
  in.radius_m = 8;
  in.size_m = 0.7;
  in.order = 1;
  in.receiver_distances_m = {4};
  in.dt_s = 2e-3;  // omega dt = 0.25 at f0: ample for an energy balance (Newmark adds no damping)
  const PointLoadCase c = resolved(in);
  const mesh::GroundMesh m = mesh::build_ground_mesh(point_load_mesh_spec(c));
  const RegionMaterials mats = point_load_materials(c);
  const GroundSystem sys = assemble_ground_system(m, mats, {true, false});
  ASSERT_GT(sys.n_dashpot_faces, 0u);
  const Eigen::VectorXd f_unit = point_force(sys.dofs, m.node_sets.at("load").at(0), {0, 0, -1});

  const double cs = c.layers[0].material.cs_m_s();
  const double t_end = c.t0_s + 1.5 / c.f0_hz, t_after = t_end + c.radius_m / (0.87 * cs);
  const double t_stop = t_after + c.radius_m / cs;

  const EnergyHistory absorbing = newmark_energy(sys.K, sys.C, sys.M, f_unit, c, t_stop);

  // Fixed border: the DOFs of every node on the ring's outer faces removed.
  std::vector<int> index(static_cast<std::size_t>(sys.dofs.n_dofs()), 0);
  for (const auto& f : m.ring.faces)
    for (int a = 0; a < f.n_nodes; ++a)
      for (int d = 0; d < 3; ++d) index[static_cast<std::size_t>(3 * sys.dofs.reduced_node(f.nodes[static_cast<std::size_t>(a)]) + d)] = -1;
  int n_kept = 0;
  for (auto& i : index)
    if (i == 0) i = n_kept++;
  const SparseMatrix Kf = restrict_to(sys.K, index, n_kept), Mf = restrict_to(sys.M, index, n_kept);
  const SparseMatrix Cf(n_kept, n_kept);
  Eigen::VectorXd ff(n_kept);
  for (std::size_t k = 0; k < index.size(); ++k)
    if (index[k] >= 0) ff[index[k]] = f_unit[static_cast<long>(k)];
  const EnergyHistory fixed = newmark_energy(Kf, Cf, Mf, ff, c, t_stop);

  const double e_abs = max_in(absorbing, t_after, t_stop), e_fix = max_in(fixed, t_after, t_stop);
  const double e_in_abs = max_in(absorbing, 0, t_after), e_in_fix = max_in(fixed, 0, t_after);
  std::printf("%ld unknowns; t_end %.3f s, t_after %.3f s, to %.3f s; peak energy before t_after: dashpots %.4e J, "
              "fixed %.4e J; largest after: dashpots %.4e J, fixed %.4e J; ratio %.2f %%\n",
              static_cast<long>(sys.dofs.n_dofs()), t_end, t_after, t_stop, e_in_abs, e_in_fix, e_abs, e_fix,
              100 * e_abs / e_fix);
  ASSERT_GT(e_fix, 0.5 * e_in_fix);  // the fixed border keeps the energy
  EXPECT_LT(e_abs, 0.05 * e_fix);
}
