// The spectral-element box split into slabs over MPI ranks (sem/slab_partition.hpp, mpi/mpi_halo.hpp) against
// the whole box stepped on one process (each rank steps the whole box too, as the reference): two materials,
// stiffness-proportional damping, dashpots and boundary springs, a vertical Ricker force off the centre, and
// (1) the sponge layer with band-limited damping, (2) the perfectly matched layer, (3) an undamped stiff road
// strip with void air beside it under local time stepping. The stable steps and the displacements and
// velocities of every owned node are equal bit for bit: the ranks draw the power iteration's start vector
// from the whole box's sequence, sum its inner products per node plane in the whole box's order and colour
// the elements by the whole box's parities, so every sum is formed in the same order. (4) A slab stepper
// resumed from its own checkpoint continues bit for bit. (5) The snapshots' pieces, gathered and written by
// rank 0 with a .pvtu, are together the whole box's snapshot.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <unistd.h>

#include "../common_vtk/vtu_arrays.hpp"
#include "../support/files.hpp"
#include "roadvib/common/output_dir.hpp"
#include "roadvib/ground/ricker.hpp"
#include "roadvib/mpi/mpi_halo.hpp"
#include "roadvib/sem/box_snapshots.hpp"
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

/// One step of the whole box and of the slab under the Ricker force (on the slab where it holds the node).
class SideBySide {
 public:
  SideBySide(const BoxInputs& in, const ElasticBox& slab) {
    const SlabLayout& s = slab.halo()->layout();
    std::size_t gix = 0, lix = 0;
    const std::size_t gnode = load_node_global(in.grid, gix);
    here_ = s.local_plane(gix, lix);
    const std::size_t rest = (gnode - gix) / in.grid.nxn();  // iy + nyn iz: node = ix + nxn (iy + nyn iz)
    whole_dof_ = ElasticBox::dof(gnode, 2), slab_dof_ = ElasticBox::dof(lix + slab.grid().nxn() * rest, 2);
  }
  void step(ExplicitStepper& whole, ExplicitStepper& slab) const {
    const double f = ground::ricker(whole.t(), 25, 0.05, 1e4);
    whole.step({{whole_dof_, f}});
    if (here_)
      slab.step({{slab_dof_, f}});
    else
      slab.step({});
  }

 private:
  std::size_t whole_dof_ = 0, slab_dof_ = 0;
  bool here_ = false;
};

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
  const SideBySide load(in, slab);
  for (int n = 0; n < steps; ++n) load.step(a, b);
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

/// A .vtu file's points, point data, cell count and cell centroids (each the sum of its nodes' coordinates,
/// formed in the file's node order), read back by the independent reader of tests/common_vtk.
struct VtuContent {
  std::vector<std::array<double, 3>> points;
  std::map<std::string, std::vector<double>> data;
  std::vector<std::array<double, 3>> centroids;
};

VtuContent read_vtu(const std::filesystem::path& file) {
  const auto doc = test::parse_xml(test::slurp(file));
  VtuContent c;
  const auto xyz = test::values<double>(doc->only("Points").only("DataArray"));
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) c.points.push_back({xyz[i], xyz[i + 1], xyz[i + 2]});
  for (const char* name : {"displacement_m", "velocity_m_s"})
    c.data[name] = test::values<double>(doc->only("PointData").only("DataArray", name));
  const auto conn = test::values<std::int64_t>(doc->only("Cells").only("DataArray", "connectivity"));
  const auto offsets = test::values<std::int64_t>(doc->only("Cells").only("DataArray", "offsets"));
  std::int64_t from = 0;
  for (std::int64_t to : offsets) {
    std::array<double, 3> sum{0, 0, 0};
    for (std::int64_t k = from; k < to; ++k)
      for (int d = 0; d < 3; ++d) sum[std::size_t(d)] += c.points[std::size_t(conn[std::size_t(k)])][std::size_t(d)];
    c.centroids.push_back(sum), from = to;
  }
  return c;
}

/// The surface and volume snapshots of the slabs, gathered by rank 0 into one .vtu piece per rank and a .pvtu,
/// against the whole box's snapshot: every cell once, every point of the pieces a point of the whole box
/// with its values bit for bit, every point of the whole box in a piece.
TEST(MpiSlabs, SnapshotPiecesMakeTheWholeBoxSnapshot) {
  namespace fs = std::filesystem;
  const BoxInputs in = make_inputs(true);  // the road strip: side faces in the surface
  const RunSetup st{AbsorbingLayer{}, 0, true};
  const ElasticBox whole = build(in, st, nullptr);
  const ElasticBox slab = build(in, st, make_halo(in.grid));
  double dt = 0;
  ExplicitStepper a = make_stepper(whole, in, st, dt), b = make_stepper(slab, in, st, dt);
  const SideBySide load(in, slab);
  const fs::path root = fs::temp_directory_path() / ("roadvib_mpi_snapshots_" + std::to_string(g_size));
  const bool writer = g_rank == 0;
  if (writer) fs::remove_all(root);
  slab.halo()->barrier();
  {
    std::optional<OutputDir> whole_dir, slab_dir;
    if (writer) whole_dir.emplace(root / "whole"), slab_dir.emplace(root / "slabs");
    std::optional<BoxSnapshots> ws, wv;  // the whole box's: rank 0 only
    if (writer)
      ws.emplace(whole, *whole_dir, BoxSnapshots::Part::surface, 10, "surface"),
          wv.emplace(whole, *whole_dir, BoxSnapshots::Part::volume, 10, "volume");
    BoxSnapshots ss(slab, writer ? &*slab_dir : nullptr, BoxSnapshots::Part::surface, 10, "surface");
    BoxSnapshots sv(slab, writer ? &*slab_dir : nullptr, BoxSnapshots::Part::volume, 10, "volume");
    for (int n = 0; n < 25; ++n) {
      load.step(a, b);
      if (writer) ws->record(a), wv->record(a);
      ss.record(b), sv.record(b);
    }
    EXPECT_EQ(ss.written().back().second, "snapshots/surface_00002.pvtu");
    EXPECT_EQ(ss.files(2).front(), ss.written().back().second);
    EXPECT_EQ(ss.files(2).size(), std::size_t(g_size) + 1);
    if (writer) {
      ws->finish(), wv->finish(), ss.finish(), sv.finish();
      whole_dir->commit(), slab_dir->commit();
    }
  }
  if (writer) {
    using Key = std::array<double, 3>;
    for (const char* part : {"surface", "volume"}) {
      SCOPED_TRACE(part);
      const std::string k = std::string(part) + "_00002";
      const VtuContent w = read_vtu(root / "whole" / "snapshots" / (k + ".vtu"));
      std::map<Key, std::size_t> index;
      for (std::size_t i = 0; i < w.points.size(); ++i) index[w.points[i]] = i;
      const auto pvtu = test::parse_xml(test::slurp(root / "slabs" / "snapshots" / (k + ".pvtu")));
      std::vector<const test::XmlNode*> sources;
      pvtu->find_all("Piece", sources);
      ASSERT_EQ(sources.size(), std::size_t(g_size));
      std::vector<Key> centroids;
      std::set<std::size_t> covered;
      std::size_t mismatched = 0;
      for (const auto* src : sources) {
        const VtuContent p = read_vtu(root / "slabs" / "snapshots" / src->attrs.at("Source"));
        centroids.insert(centroids.end(), p.centroids.begin(), p.centroids.end());
        for (std::size_t i = 0; i < p.points.size(); ++i) {
          const auto it = index.find(p.points[i]);
          ASSERT_NE(it, index.end()) << "a piece's point is not a point of the whole box";
          covered.insert(it->second);
          for (const auto& [name, values] : p.data)
            for (std::size_t c = 0; c < 3; ++c) mismatched += values[3 * i + c] != w.data.at(name)[3 * it->second + c];
        }
      }
      EXPECT_EQ(mismatched, 0u);
      EXPECT_EQ(covered.size(), w.points.size());
      auto wc = w.centroids;
      std::sort(wc.begin(), wc.end()), std::sort(centroids.begin(), centroids.end());
      EXPECT_EQ(centroids, wc) << "the pieces' cells are not the whole box's, each once";
    }
    std::printf("%d ranks: surface and volume snapshot pieces equal the whole box's\n", g_size);
    fs::remove_all(root);
  }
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
