// The spectral-element box split into slabs over MPI ranks (sem/slab_partition.hpp, mpi/mpi_halo.hpp) against
// the whole box stepped on one process (each rank steps the whole box too, as the reference): two materials,
// stiffness-proportional damping, dashpots and boundary springs, a vertical Ricker force off the centre, and
// (1) the sponge layer with band-limited damping, (2) the perfectly matched layer, (3) an undamped stiff road
// strip with void air beside it under local time stepping. The stable steps and the displacements and
// velocities of every owned node are equal bit for bit: the ranks draw the power iteration's start vector
// from the whole box's sequence, sum its inner products per node plane in the whole box's order and colour
// the elements by the whole box's parities, so every sum is formed in the same order. (4) A slab stepper
// resumed from its own checkpoint continues bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <unistd.h>

#include "roadvib/ground/ricker.hpp"
#include "roadvib/mpi/mpi_halo.hpp"
#include "roadvib/sem/elastic_box.hpp"
#include "roadvib/sem/explicit_stepper.hpp"
#include "roadvib/sem/run_checkpoint.hpp"

using namespace roadvib;
using namespace roadvib::sem;

namespace {

int g_rank = 0, g_size = 1;

const auto soft = fem::Material::from_speeds("soft", 150, 300, 1900, 2e-4, "soft");
const auto stiff = fem::Material::from_speeds("stiff", 250, 500, 1900, 2e-4, "stiff");
const auto asphalt = fem::Material::from_speeds("asphalt", 900, 1700, 2300, 0, "asphalt");

/// What a box is built from, so that the whole box and a slab of it are built alike.
struct BoxInputs {
  BoxGrid grid;
  std::vector<fem::Material> regions{soft, stiff, asphalt};
  std::vector<std::uint16_t> region;
  std::vector<std::uint8_t> road;  // fine elements (local time stepping)
};

/// 15 x 8 x 6 m in 1 m elements of order 3, soft above z = -3 m; with `road`, a 0.3 m asphalt strip on top
/// for |y| < 1.5 m and void air beside it.
BoxInputs make_inputs(bool road) {
  BoxInputs in;
  BoxGrid& g = in.grid;
  g.order = 3;
  g.x_m = partition(-7.5, 7.5, 1), g.y_m = partition(-4, 4, 1), g.z_m = partition(-6, 0, 1);
  if (road) g.z_m.push_back(0.3), g.y_m = partition(-4, 4, 1, {-1.5, 1.5});
  in.region.resize(g.n_elements()), in.road.assign(g.n_elements(), 0);
  for (std::size_t ez = 0; ez < g.nez(); ++ez)
    for (std::size_t ey = 0; ey < g.ney(); ++ey)
      for (std::size_t ex = 0; ex < g.nex(); ++ex) {
        const std::size_t e = g.element(ex, ey, ez);
        const double yc = 0.5 * (g.y_m[ey] + g.y_m[ey + 1]);
        if (g.z_m[ez] >= 0) {
          in.region[e] = std::abs(yc) < 1.5 ? 2 : ElasticBox::kVoid;
          in.road[e] = std::abs(yc) < 1.5;
        } else {
          in.region[e] = g.z_m[ez] >= -3 ? 0 : 1;
        }
      }
  return in;
}

struct RunSetup {
  AbsorbingLayer layer;
  double tau_s = 0;
  bool road = false;
};

std::shared_ptr<const Halo> make_halo(const BoxGrid& global) {
  return std::make_shared<mpi::MpiHalo>(MPI_COMM_WORLD, global);
}

/// The box of the inputs, whole (halo null) or this rank's slab.
ElasticBox build(const BoxInputs& in, const RunSetup& st, std::shared_ptr<const Halo> halo) {
  BoxGrid g = in.grid;
  std::vector<std::uint16_t> region = in.region;
  if (halo) g = slab_grid(in.grid, halo->layout()), region = slab_elements(in.grid, halo->layout(), in.region);
  ElasticBox box(g, in.regions, region);
  box.set_halo(halo);  // before anything that exchanges
  box.set_boundary_springs({0.5, 0.2, 0});
  if (st.layer.thickness_m > 0) box.add_absorbing_layer(st.layer);
  return box;
}

/// The stepper of the setup: 0.9 of the stable step (planned with local time stepping on the road).
ExplicitStepper make_stepper(const ElasticBox& box, const BoxInputs& in, const RunSetup& st, double& dt) {
  if (!st.road) {
    dt = 0.9 * stable_step_s(box, 1.05 * max_eigenvalue(box), st.tau_s);
    return ExplicitStepper(box, dt, 0.0, st.tau_s);
  }
  std::vector<std::uint8_t> fine = box.halo() ? slab_elements(in.grid, box.halo()->layout(), in.road) : in.road;
  const auto plan = plan_local_time_stepping(box, fine, 0.9, 0, 0, st.tau_s);
  dt = plan.dt_s;
  return ExplicitStepper(box, dt, LocalTimeStepping{fine, plan.substeps, plan.coarse_stable_dt_s}, st.tau_s);
}

/// The load's DOF: vertical, at the surface (the road's top on the road) node nearest (x, y) = (0.6, 0.3) m.
std::size_t load_node_global(const BoxGrid& g, std::size_t& ix) {
  const auto gll = make_gll(g.order);
  const auto xs = node_coordinates(g.x_m, gll), ys = node_coordinates(g.y_m, gll);
  ix = std::size_t(std::min_element(xs.begin(), xs.end(), [](double a, double b) { return std::abs(a - 0.6) < std::abs(b - 0.6); }) - xs.begin());
  const std::size_t iy = std::size_t(std::min_element(ys.begin(), ys.end(), [](double a, double b) { return std::abs(a - 0.3) < std::abs(b - 0.3); }) - ys.begin());
  return g.node(ix, iy, g.nzn() - 1);
}

/// Steps the whole box and this rank's slab side by side and checks the worst owned difference of u and v
/// over all ranks against the largest |u| and |v|.
void compare(const RunSetup& st, int steps) {
  const BoxInputs in = make_inputs(st.road);
  const ElasticBox whole = build(in, st, nullptr);
  const ElasticBox slab = build(in, st, make_halo(in.grid));
  ASSERT_TRUE(absorbing_layer_fits_slabs(in.grid, slab.halo()->layout(), st.layer.thickness_m));
  double dt_whole = 0, dt_slab = 0;
  ExplicitStepper a = make_stepper(whole, in, st, dt_whole), b = make_stepper(slab, in, st, dt_slab);
  EXPECT_EQ(dt_slab, dt_whole);
  EXPECT_EQ(a.substeps(), b.substeps());
  const SlabLayout& s = slab.halo()->layout();
  std::size_t gix = 0;
  const std::size_t gnode = load_node_global(in.grid, gix);
  std::size_t lix = 0;
  const bool here = s.local_plane(gix, lix);
  const std::size_t rest = (gnode - gix) / in.grid.nxn();  // iy + nyn iz: node = ix + nxn (iy + nyn iz)
  const std::size_t ldof = ElasticBox::dof(lix + slab.grid().nxn() * rest, 2);
  for (int n = 0; n < steps; ++n) {
    const double f = ground::ricker(a.t(), 25, 0.05, 1e4);
    a.step({{ElasticBox::dof(gnode, 2), f}});
    if (here)
      b.step({{ldof, f}});
    else
      b.step({});
  }
  const BoxGrid& gl = slab.grid();
  double du = 0, dv = 0, umax = 0, vmax = 0;
  for (std::size_t iz = 0; iz < gl.nzn(); ++iz)
    for (std::size_t iy = 0; iy < gl.nyn(); ++iy)
      for (std::size_t ix = s.own_lo; ix < s.own_hi; ++ix)
        for (int c = 0; c < 3; ++c) {
          const std::size_t i = ElasticBox::dof(gl.node(ix, iy, iz), c);
          const std::size_t j = ElasticBox::dof(in.grid.node(s.global_plane(ix), iy, iz), c);
          du = std::max(du, std::abs(b.u()[i] - a.u()[j])), dv = std::max(dv, std::abs(b.v_half()[i] - a.v_half()[j]));
          umax = std::max(umax, std::abs(a.u()[j])), vmax = std::max(vmax, std::abs(a.v_half()[j]));
        }
  const auto& h = *slab.halo();
  du = h.max(du), dv = h.max(dv), umax = h.max(umax), vmax = h.max(vmax);
  ASSERT_GT(umax, 0);
  EXPECT_EQ(du, 0) << "u: worst " << du << " of " << umax;
  EXPECT_EQ(dv, 0) << "v: worst " << dv << " of " << vmax;
  // The energy is a sum over owned nodes (in another order): the whole box's, to rounding.
  EXPECT_NEAR(b.energy_j(), a.energy_j(), 1e-10 * a.energy_j());
  if (g_rank == 0)
    std::printf("%d ranks: dt %.6e s (whole %.6e s), substeps %d, worst u %.2e of %.2e m, v %.2e of %.2e m/s\n", g_size,
                dt_slab, dt_whole, b.substeps(), du, umax, dv, vmax);
}

}  // namespace

TEST(MpiSlabs, LayoutCoversTheBoxOnce) {
  std::size_t covered = 0;
  for (int r = 0; r < g_size; ++r) {
    const auto s = slab_layout(15, 3, r, g_size);
    covered += s.own_hi - s.own_lo;
    EXPECT_EQ(s.own_lo, r > 0 ? 3u : 0u);
  }
  EXPECT_EQ(covered, 15u * 3 + 1);  // every node plane owned by one rank
}

TEST(MpiSlabs, SpongeAndBandLimitedDampingMatchTheWholeBox) {
  compare({AbsorbingLayer{3, 1e-2, 2}, 1 / (2 * 3.14159265358979 * 60), false}, 250);
}

TEST(MpiSlabs, PerfectlyMatchedLayerMatchesTheWholeBox) {
  compare({AbsorbingLayer{3, 1e-3, 2, AbsorbingLayer::Kind::pml, 60, 3}, 0, false}, 250);
}

TEST(MpiSlabs, RoadUnderLocalTimeSteppingMatchesTheWholeBox) { compare({AbsorbingLayer{}, 0, true}, 150); }

TEST(MpiSlabs, ResumedSlabContinuesBitForBit) {
  const BoxInputs in = make_inputs(false);
  const RunSetup st{AbsorbingLayer{3, 1e-3, 2, AbsorbingLayer::Kind::pml, 60, 3}, 1 / (2 * 3.14159265358979 * 60), false};
  const ElasticBox slab = build(in, st, make_halo(in.grid));
  double dt = 0;
  ExplicitStepper a = make_stepper(slab, in, st, dt);
  const auto file = std::filesystem::temp_directory_path() / ("roadvib_mpi_slab_" + std::to_string(::getpid()) + "_" +
                                                               std::to_string(g_rank) + ".ckpt");
  auto load = [&](double t) { return ground::ricker(t, 25, 0.05, 1e4); };
  const std::size_t dof = ElasticBox::dof(slab.grid().node(1, 3, slab.grid().nzn() - 1), 2);  // every rank loads one
  for (int n = 0; n < 60; ++n) a.step({{dof, load(a.t())}});
  {
    CheckpointWriter w(file);
    a.write_state(w);
    w.commit();
  }
  ExplicitStepper b = ExplicitStepper::unchecked(slab, dt, nullptr, st.tau_s);
  {
    CheckpointReader r(file, "test");
    b.read_state(r);
  }
  for (int n = 0; n < 60; ++n) a.step({{dof, load(a.t())}}), b.step({{dof, load(b.t())}});
  std::filesystem::remove(file);
  EXPECT_EQ(a.u(), b.u());
  EXPECT_EQ(a.v_half(), b.v_half());
}

int main(int argc, char** argv) {
  mpi::Session session(argc, argv);
  g_rank = session.rank(), g_size = session.size();
  ::testing::InitGoogleTest(&argc, argv);
  if (g_rank != 0) delete ::testing::UnitTest::GetInstance()->listeners().Release(
      ::testing::UnitTest::GetInstance()->listeners().default_result_printer());
  const int failed = RUN_ALL_TESTS();
  int any = 0;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return any;
}
