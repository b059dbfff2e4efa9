// bench_lamb: the full-size Lamb benchmark (Cs = 150 m/s, Cp = 300 m/s, rho = 1900 kg/m^3, Ricker
// f0 = 15 Hz, receivers at 8, 16, 24 m, 0-0.35 s), for the spectral-element box (order 4, explicit) at several
// element sizes and for the mesher's hemisphere with tet4 / tet10, implicit and explicit, the mass-lumped
// P2+ elements (tet15, wedge21) on the tet10 mesh, and the hexahedral hemisphere of curved spectral elements. Prints, per run:
// DOFs, nonzeros of the factor (implicit), peak memory, time per step, total wall time (mesh/setup included)
// and the worst relative L2 error of vz and vr at 8, 16, 24 m over 0-0.35 s: the figure quoted for SPECFEM3D
// (order-4 hexahedra, explicit, 2 MPI ranks on the 2 cores): ~8 % in 6 s (4 m), 1.7 % in 33 s (2.67 m),
// 0.9 % in 99 s (2 m). Then the validation case's layered soil, elastic and damped, at lamb's defaults (the
// absorbing layer included) against the layered reference at 4-24 m over 0-0.4 s.
//
//   ./build/default/bench/bench_lamb                 # the default list, each run in its own process
//   ./build/default/bench/bench_lamb layered:0       # the validation case's layered soil, elastic (layered-damped:0:
//                                                    #   beta = 6.366e-4 s), lamb's defaults, against the layered reference
//   ./build/default/bench/bench_lamb sem:2.667       # one run: sem:H (one quarter) | sem-full:H (whole box) |
//                                                    #   tet10-implicit:H | tet10-explicit:H |
//                                                    #          tet4-implicit:H | tet4-explicit:H  (H: element edge, m)
//                                                    #   tet10-explicit-lumped:H (HRZ diagonal mass; tet10-explicit:
//                                                    #   consistent mass with conjugate gradients, the default;
//                                                    #   ~5x the cost per simulated second of the HRZ run) |
//                                                    #   p2plus-explicit:H (the tet10 mesh enriched into the
//                                                    #   mass-lumped P2+ elements, nodal diagonal mass) |
//                                                    #   hex:H (the hexahedral hemisphere of curved spectral
//                                                    #   elements, order 4, R = 2 r_max) | hex-layered:0 |
//                                                    #   hex-layered-damped:0 (the same on the layered soil)
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <cstdio>
#include <fmt/format.h>
#include <sstream>
#include <string>
#include <vector>

#include "lamb_error.hpp"
#include "roadvib/common/resources.hpp"
#include "roadvib/curved_sem/point_load.hpp"
#include "roadvib/hemisphere/point_load.hpp"
#include "roadvib/sem/point_load_box.hpp"

using namespace roadvib;

namespace {

int run_one(const std::string& spec) {
  const auto colon = spec.find(':');
  const std::string method = spec.substr(0, colon);
  const double h = std::stod(spec.substr(colon + 1));
  const auto soil = fem::Material::from_speeds("halfspace", 150, 300, 1900, 0, "soil");
  std::vector<double> receivers{8, 16, 24};
  double duration = 0.35;
  const auto t_start = std::chrono::steady_clock::now();
  std::ostringstream log;
  std::vector<double> t;
  std::vector<std::vector<double>> vz, vr;
  double t0 = 0, dt = 0, per_step = 0, rss = 0;
  long dofs = 0, factor_nnz = 0;
  std::optional<reference::LayeredHalfSpace> layered;  // set: errors against the layered reference
  std::string note;
  if (method == "layered" || method == "layered-damped") {
    // The validation case's layered soil (elastic, or beta = 6.366e-4 s in every layer), Ricker 15 Hz with
    // t0 = 0.08 s, 0.4 s, receivers 4-24 m, lamb's defaults (the absorbing layer included); h = 0: the default
    // size. Errors against the layered reference over 0-0.4 s.
    const double beta = method == "layered-damped" ? 6.366e-4 : 0.0;
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<reference::SoilLayer> stack{{1.5, 130, 260, 1800, beta}, {2.5, 180, 360, 1850, beta}, {inf, 250, 500, 1900, beta}};
    sem::PointLoadBoxCase c;
    layered.emplace();
    for (const auto& l : stack) {
      c.layers.push_back({l.thickness_m, fem::Material::from_speeds("layer", l.cs_m_s, l.cp_m_s, l.rho_kg_m3, beta, "layer")});
      layered->layers.push_back({std::isfinite(l.thickness_m) ? l.thickness_m : 0.0, l.cs_m_s, l.cp_m_s, l.rho_kg_m3, beta});
    }
    receivers = {4, 8, 12, 16, 20, 24}, duration = 0.4;
    c.receiver_distances_m = receivers;
    c.t0_s = 0.08, c.duration_s = duration, c.size_m = h, c.progress = false;
    const auto r = sem::run_point_load_box(c, log);
    t = r.recorder.t_s();
    for (std::size_t k = 0; k < receivers.size(); ++k) vz.push_back(r.recorder.series(k, 5)), vr.push_back(r.recorder.series(k, 4));
    t0 = r.input.t0_s, dt = r.dt_s, per_step = r.stepping_s / double(r.n_steps), dofs = long(r.n_dofs), rss = r.peak_rss_mb;
    note = fmt::format(" at 4-24 m; h {:.3f} m, absorbing layer {:.1f} m, stepping {:.1f} s", r.input.size_m,
                       r.input.absorbing_layer_m, r.stepping_s);
  } else if (method == "hex" || method == "hex-layered" || method == "hex-layered-damped") {
    // The hexahedral hemisphere (curved spectral elements of order 4, dashpots on the sphere of 2 r_max), on the
    // homogeneous case or on the validation case's layered soil as "layered" above.
    curved_sem::HexPointLoadCase c;
    if (method == "hex") {
      c.layers = {{0, soil}};
      c.duration_s = duration;
    } else {
      const double beta = method == "hex-layered-damped" ? 6.366e-4 : 0.0;
      const double inf = std::numeric_limits<double>::infinity();
      const std::vector<reference::SoilLayer> stack{{1.5, 130, 260, 1800, beta}, {2.5, 180, 360, 1850, beta}, {inf, 250, 500, 1900, beta}};
      layered.emplace();
      for (const auto& l : stack) {
        c.layers.push_back({l.thickness_m, fem::Material::from_speeds("layer", l.cs_m_s, l.cp_m_s, l.rho_kg_m3, beta, "layer")});
        layered->layers.push_back({std::isfinite(l.thickness_m) ? l.thickness_m : 0.0, l.cs_m_s, l.cp_m_s, l.rho_kg_m3, beta});
      }
      receivers = {4, 8, 12, 16, 20, 24}, duration = 0.4;
      c.t0_s = 0.08, c.duration_s = duration;
    }
    c.receiver_distances_m = receivers;
    c.size_m = h;
    c.progress = false;
    const auto r = curved_sem::run_hex_point_load(c, log);
    t = r.recorder.t_s();
    for (std::size_t k = 0; k < receivers.size(); ++k) vz.push_back(r.recorder.series(k, 5)), vr.push_back(r.recorder.series(k, 4));
    t0 = r.input.t0_s, dt = r.dt_s, per_step = r.stepping_s / double(r.n_steps), dofs = long(r.n_dofs), rss = r.peak_rss_mb;
    note = fmt::format("; R {:g} m, core {:.3g} m, {} elements, stepping {:.1f} s", r.input.radius_m, r.input.core_m,
                       r.n_elements, r.stepping_s);
  } else if (method == "sem" || method == "sem-full") {
    sem::PointLoadBoxCase c;
    c.layers = {{0, soil}};
    c.receiver_distances_m = receivers;
    c.duration_s = duration;
    c.size_m = h;
    c.extent_m = 36;           // the box of the SPECFEM3D comparison: nothing returns from its border in 0.35 s
    c.absorbing_layer_m = 0;   // so the dashpots alone, as there
    c.quarter = method == "sem";  // sem-full: the whole box, no symmetry planes
    c.progress = false;
    const auto r = sem::run_point_load_box(c, log);
    t = r.recorder.t_s();
    for (std::size_t k = 0; k < receivers.size(); ++k) vz.push_back(r.recorder.series(k, 5)), vr.push_back(r.recorder.series(k, 4));
    t0 = r.input.t0_s, dt = r.dt_s, per_step = r.stepping_s / double(r.n_steps), dofs = long(r.n_dofs), rss = r.peak_rss_mb;
  } else {
    hemisphere::PointLoadCase c;
    c.layers = {{0, soil}};
    c.receiver_distances_m = receivers;
    c.duration_s = duration;
    c.size_m = h;
    const bool p2plus = method.rfind("p2plus", 0) == 0;
    c.order = method.rfind("tet10", 0) == 0 || p2plus ? 2 : 1;
    c.scheme = method.find("explicit") != std::string::npos ? "explicit" : "implicit";
    if (method.find("lumped") != std::string::npos) c.explicit_mass = "lumped";
    if (p2plus) c.explicit_mass = "nodal";
    c.radius_m = 40;
    c.progress = false;
    const auto r = hemisphere::run_point_load(c, log);
    t = r.recorder.t_s();
    for (std::size_t k = 0; k < receivers.size(); ++k) vz.push_back(r.recorder.series(k, 5)), vr.push_back(r.recorder.series(k, 4));
    t0 = r.input.t0_s, dt = r.dt_s, per_step = r.stepping_s / double(r.n_steps), dofs = r.n_dofs;
    factor_nnz = r.factor_nonzeros, rss = peak_rss_mb();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  std::vector<lamb::ReceiverTrace> traces;
  for (std::size_t k = 0; k < receivers.size(); ++k)
    traces.push_back({fmt::format("r{:g}m", receivers[k]), receivers[k], &vz[k], &vr[k]});
  std::ostringstream elog;
  const auto err = layered ? lamb::layered_errors(*layered, 15, t0, 1000, t, traces, elog)
                           : lamb::lamb_errors(150, 300, 1900, 15, t0, 1000, t, traces, elog);
  std::printf("%-16s h %6.3f m  DOF %9ld  factor nnz %11ld  peak %7.0f MB  dt %.3g s  %8.2f ms/step  total %7.1f s  "
              "worst error %6.2f %% (0-%.2f s), %6.2f %% (windows)%s\n",
              method.c_str(), h, dofs, factor_nnz, rss, dt, 1e3 * per_step, wall, 100 * err.worst_record, duration,
              100 * err.worst_window, note.c_str());
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) {
    try {
      return run_one(argv[1]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_lamb %s: %s\n", argv[1], e.what());
      return 1;
    }
  }
  std::printf("bench_lamb: Lamb's problem, Cs 150, Cp 300 m/s, rho 1900 kg/m^3, Ricker 15 Hz, receivers 8/16/24 m, "
              "0-0.35 s\nSPECFEM3D on this machine: ~8 %% in 6 s (4 m), 1.7 %% in 33 s (2.67 m), 0.9 %% in 99 s (2 m)\n");
  std::fflush(stdout);
  const std::vector<std::string> runs{"sem:4",           "sem:3.2",          "sem:2.667",       "sem:2",
                                      "sem-full:2.667",  "tet10-implicit:2", "tet10-explicit:2", "tet4-explicit:1",
                                      "hex:3.556",       "hex:2.667",       "hex:2",
                                      "layered:0",       "layered-damped:0", "hex-layered:0",   "hex-layered-damped:0"};
  int rc = 0;
  for (const auto& r : runs) rc |= std::system((std::string(argv[0]) + " " + r).c_str());
  return rc;
}
