// ground_response's surface.pvd read back by VTK itself (python3 with VTK, found at configure time): the
// snapshots are the free surface (the soil surface z = 0 beside the road, the road's top on it), and at
// every receiver, at every snapshot time, VTK's probe of the snapshot (ParaView's "Probe Location") gives
// the displacement and velocity of receivers.csv.
//
// The receivers lie on GLL nodes (element size 2 m, the road's edges and the receivers on element edges), so
// the GLL interpolation of receivers.csv and VTK's bilinear interpolation in the quads both reduce to the
// nodal value. Tolerance: 1e-9 of each value (receivers.csv has 10 significant digits, %.10g) plus 1e-12 of
// the component's peak over the run (round-off of VTK's interpolation weights at a cell's vertex).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../support/files.hpp"
#include "roadvib/common/csv.hpp"

namespace fs = std::filesystem;
using namespace roadvib;

namespace {

struct Probe {
  int valid = 0;
  double distance_m = 0;
  std::array<double, 6> values{};  // ux uy uz vx vy vz
};

struct Snapshot {
  double t_s = 0;
  std::map<std::string, Probe> probes;
};

fs::path scratch() {
  fs::path p = fs::path(ROADVIB_BINARY_DIR) / "test_scratch" / "sem_ground_vtk";
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

int run(const std::string& cmd, const fs::path& log) {
  return std::system((cmd + " > " + log.string() + " 2>&1").c_str());
}

}  // namespace

TEST(SurfaceSnapshotVtk, ProbedSnapshotsEqualTheReceiversOnTheSoilAndTheRoad) {
  const fs::path d = scratch();
  ASSERT_EQ(run(std::string(TRUCK_EXE) + " --out " + (d / "vehicle").string(), d / "vehicle.log"), 0)
      << test::slurp(d / "vehicle.log");
  // Road y -2..6 m on 2 m elements; receivers d0m on the road's top, d4m..d8m on the soil beside it.
  const fs::path out = d / "ground";
  const std::string cmd = std::string(GROUND_RESPONSE_EXE) + " --forces " + (d / "vehicle" / "contact_forces.csv").string() +
                          " --fmax-hz 8 --size-m 2 --depth-m 12 --road-width-m 8 --road-axis-y-m 2 --receivers-m 0,4,6,8"
                          " --y-margin-m 4 --margin-m 4 --absorbing-layer-m none --order 4 --duration-s 0.06 --ramp-s 0 --output-dt-s 0 --snapshot-every 4"
                          " --out " + out.string();
  ASSERT_EQ(run(cmd, d / "ground.log"), 0) << cmd << "\n" << test::slurp(d / "ground.log");
  const auto run_json = nlohmann::json::parse(test::slurp(out / "run.json"));
  const double t0 = run_json["t_begin_s"].get<double>(), dt = run_json["dt_s"].get<double>();
  const Table rec = read_csv(out / "receivers.csv");

  const std::map<std::string, double> surface_z = {{"d0m", 0.85}, {"d4m", 0.0}, {"d6m", 0.0}, {"d8m", 0.0}};
  std::string probe = std::string(ROADVIB_VTK_PYTHON) + " " + ROADVIB_SOURCE_DIR + "/tests/sem_ground/probe_surface.py " +
                      (out / "surface.pvd").string();
  for (const auto& [name, z] : surface_z) {
    const double y = -std::stod(name.substr(1));
    probe += " " + name + " 0 " + std::to_string(y) + " " + std::to_string(z);
  }
  probe += " > " + (d / "probe.txt").string() + " 2> " + (d / "probe.err").string();
  ASSERT_EQ(std::system(probe.c_str()), 0) << probe << "\n" << test::slurp(d / "probe.err");

  std::vector<Snapshot> snaps;
  double zmin = NAN, zmax = NAN;
  std::istringstream in(test::slurp(d / "probe.txt"));
  for (std::string line, key; std::getline(in, line);) {
    std::istringstream ls(line);
    ls >> key;
    if (key == "snapshot") {
      snaps.emplace_back();
      ls >> snaps.back().t_s;
    } else if (key == "zrange") {
      ls >> zmin >> zmax;
    } else if (key == "probe") {
      ASSERT_FALSE(snaps.empty()) << line;
      std::string name;
      Probe p;
      ls >> name >> p.valid >> p.distance_m;
      for (double& v : p.values) ls >> v;
      ASSERT_FALSE(ls.fail()) << line;
      snaps.back().probes[name] = p;
    }
  }
  ASSERT_GE(snaps.size(), 3u) << test::slurp(d / "probe.txt");
  EXPECT_NEAR(zmin, 0.0, 1e-12);   // the soil surface beside the road ...
  EXPECT_NEAR(zmax, 0.85, 1e-12);  // ... and the road's top (0.15 + 0.30 + 0.40 m)

  static const char* comp[6] = {"ux_m", "uy_m", "uz_m", "vx_m_s", "vy_m_s", "vz_m_s"};
  const auto& t = rec.data[rec.column("t_s")];
  for (const auto& [name, z] : surface_z) {
    std::array<const std::vector<double>*, 6> col{};
    std::array<double, 6> peak{};
    for (int c = 0; c < 6; ++c) {
      col[c] = &rec.data[rec.column(name + "_" + comp[c])];
      for (double v : *col[c]) peak[c] = std::max(peak[c], std::abs(v));
    }
    EXPECT_GT(peak[5], 0.0) << name << ": no motion at the receiver, nothing compared";
    double snap_peak_vz = 0;
    for (const auto& s : snaps) {
      const Probe& p = s.probes.at(name);
      ASSERT_EQ(p.valid, 1) << name << " at t = " << s.t_s << " s: not on the snapshot's surface";
      EXPECT_LT(p.distance_m, 1e-9) << name << ": not on a node";
      const auto it = std::min_element(t.begin(), t.end(), [&](double a, double b) {
        return std::abs(a - (s.t_s + t0)) < std::abs(b - (s.t_s + t0));
      });
      ASSERT_LT(std::abs(*it - (s.t_s + t0)), 0.25 * dt) << "no receivers.csv row at snapshot time " << s.t_s;
      const auto row = std::size_t(it - t.begin());
      for (int c = 0; c < 6; ++c) {
        const double want = (*col[c])[row];
        EXPECT_NEAR(p.values[c], want, 1e-9 * std::abs(want) + 1e-12 * peak[c])
            << name << "_" << comp[c] << " at t = " << s.t_s + t0 << " s";
      }
      snap_peak_vz = std::max(snap_peak_vz, std::abs(p.values[5]));
    }
    EXPECT_GT(snap_peak_vz, 0.0) << name << ": the snapshots show no motion there";
  }
  fs::remove_all(d);
}
