// bench_moving_load: the road-less moving-load case against the independent layered reference. The truck rolls
// over the 1.7 m x 54 mm plateau at 30 km/h with point tyres (vehicle stage); the ground stage loads the layered,
// damped soil (no road) with the wheels' dynamic forces; the reference (tests/reference, wavenumber integration
// with exact layer stiffness matrices) sums the same moving point loads on the same soil. Both vertical and
// lateral velocities are low-passed by a zero-phase 4th-order Butterworth at 0.8 f_max. Prints, per receiver
// (x = 0, y = -d), the PPV_z and PPV_y errors and the relative L2 errors of vx, vy, vz over the whole record, then
// the ground step's time and memory; writes the compared records to DIR/comparison.csv.
//
//   ./build/default/bench/bench_moving_load                                  # 50 Hz, the ground stage's defaults
//   ./build/default/bench/bench_moving_load --absorbing-layer-m auto         # with the absorbing layer
//   ./build/default/bench/bench_moving_load --fmax-hz 25 --receivers-m 8,16  # a quicker look
//   ./build/default/bench/bench_moving_load --method green                   # the Green's-function route
//   ./build/default/bench/bench_moving_load --fmax-hz 25 --mesh DIR          # the hexahedral hemisphere of DIR
//
// The soil (loss factor 0.06 in every layer at 15 Hz, beta = eta / (2 pi 15 Hz)) is the validation case's
// representative data. The ground stage's damping is its band-limited model (Kelvin-Voigt below 8 f_max); the
// reference's is exactly C = beta K.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <functional>
#include <limits>
#include <numbers>

#include "ground_stage.hpp"
#include "layer_spec.hpp"
#include "roadvib/common/csv.hpp"
#include "roadvib/ground/layer_text.hpp"
#include "roadvib/post/butterworth.hpp"
#include "roadvib/post/peak.hpp"
#include "roadvib/reference/lamb.hpp"
#include "roadvib/reference/layered.hpp"
#include "roadvib/sem/contact_forces.hpp"
#include "bench_stages.hpp"
#include "vehicle_stage.hpp"

namespace {

using namespace roadvib;

/// Linear interpolation of (t, y) at time t (clamped at the ends).
double at(const std::vector<double>& t, const std::vector<double>& y, double x) {
  if (x <= t.front()) return y.front();
  if (x >= t.back()) return y.back();
  const auto i = std::size_t(std::upper_bound(t.begin(), t.end(), x) - t.begin()) - 1;
  const double f = (x - t[i]) / (t[i + 1] - t[i]);
  return y[i] + f * (y[i + 1] - y[i]);
}

/// PPV of a record (post::peak_abs; the time of the peak is not needed here).
double peak(const std::vector<double>& v) { return post::peak_abs(v, 0, 1).value; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_moving_load: ground_response --road \"\" under the moving truck against the layered reference"};
  const stages::GroundCase stage_defaults;  // the ground stage's own border unless an option sets it
  std::string out = "/tmp/roadvib_bench_moving_load", receivers = "4,8,12,16,20,24", layer = stage_defaults.absorbing_layer;
  std::string damping = "band-limited", method = "direct", green_cache, kind = stage_defaults.absorbing_kind;
  double pml_alpha = 0, pml_kappa = roadvib::sem::kPmlKappaMax;
  std::string soil = "1.5,130,260,1800,0.06;2.5,180,360,1850,0.06;inf,250,500,1900,0.06";
  double fmax = 50, speed = 30, margin = -1, y_margin = -1, depth = -1, size = 0, growth = 0, amplitude = 0;
  double ppw = 0;
  int order = 0;
  reference::LayeredSettings ref_settings;
  app.add_option("--out", out, "work directory (overwritten)");
  app.add_option("--fmax-hz", fmax, "resolution target, Hz (50); the comparison low-pass is 0.8 f_max");
  app.add_option("--speed-kmh", speed, "truck speed, km/h (30)");
  app.add_option("--receivers-m", receivers, "receiver distances from the centre line, m");
  app.add_option("--soil", soil, "soil layers h,cs,cp,rho,eta (ground_response's --soil)");
  app.add_option("--absorbing-layer-m", layer, "the ground stage's absorbing layer: none | auto | thickness (default: the stage's)");
  app.add_option("--absorbing-growth", growth, "the ground stage's element growth through the absorbing layer (default: the stage's)");
  app.add_option("--absorbing-amplitude", amplitude, "the ground stage's absorbing layer: amplitude left after a round trip (default: the stage's)");
  app.add_option("--absorbing-kind", kind, "the ground stage's absorbing layer: pml | sponge (default: the stage's)");
  app.add_option("--pml-alpha-per-s", pml_alpha, "the ground stage's PML frequency shift, 1/s (0: its own)");
  app.add_option("--pml-kappa", pml_kappa, "the ground stage's PML real stretch at the faces");
  app.add_option("--margin-m", margin, "the ground stage's x margin, m (default: the stage's)");
  app.add_option("--y-margin-m", y_margin, "the ground stage's y margin, m (default: the stage's)");
  app.add_option("--method", method, "the ground stage's route: direct (moving-load run) | green (Green's functions)");
  std::string mesh_dir;
  app.add_option("--mesh", mesh_dir, "the hexahedral hemisphere of this folder (mesh_ground --elements hexahedral --no-road) "
                                     "instead of the box (the moving-load run)");
  app.add_option("--green-cache", green_cache, "the ground stage's Green's-function cache (default: its own)");
  app.add_option("--damping-model", damping, "the ground stage's damping model: band-limited | kelvin-voigt");
  app.add_option("--size-m", size, "the ground stage's element edge, m (0: from its resolution target)");
  app.add_option("--order", order, "the ground stage's spectral-element order (default: the stage's)");
  app.add_option("--points-per-wavelength", ppw, "the ground stage's GLL intervals per shear wavelength at f_max (default: the stage's)");
  app.add_option("--depth-m", depth, "the ground stage's box depth, m (default: the stage's)");
  app.add_option("--ref-dk-per-m", ref_settings.dk_per_m, "reference: wavenumber step, 1/m (0: automatic)");
  app.add_option("--ref-kmax-per-m", ref_settings.kmax_per_m, "reference: highest wavenumber, 1/m (0: automatic)");
  app.add_option("--ref-period-s", ref_settings.period_s, "reference: period of the frequency sum, s (0: automatic)");
  CLI11_PARSE(app, argc, argv);

  const bench::BenchStages work(out);
  const auto& dir = work.dir();
  auto stage = [&](const std::string& name, const std::function<void()>& body) { return work.run(name, body); };
  stages::VehicleStageCase vc;
  vc.vehicle.speed_kmh = speed, vc.vehicle.tyre = "point", vc.out = (dir / "vehicle").string();
  stage("truck_over_bump", [&] { stages::run_vehicle_stage(vc); });
  stages::GroundCase gc;
  gc.forces = (dir / "vehicle" / "contact_forces.csv").string(), gc.fmax = fmax, gc.receivers = receivers;
  gc.road = {}, gc.load = "dynamic", gc.soil = stages::parse_soil_layers(soil, "--soil"), gc.absorbing_layer = layer;
  gc.snapshot_every = 0, gc.out = (dir / "ground").string();
  if (margin >= 0) gc.margin = margin;
  if (y_margin >= 0) gc.y_margin = y_margin;
  if (depth >= 0) gc.depth = depth;
  if (order > 0) gc.order = order;
  if (ppw > 0) gc.ppw = ppw;
  if (growth > 0) gc.absorbing_growth = growth;
  if (amplitude > 0) gc.absorbing_amplitude = amplitude;
  gc.absorbing_kind = kind, gc.pml_alpha = pml_alpha, gc.pml_kappa = pml_kappa;
  gc.size = size, gc.damping = damping, gc.method = method, gc.green_cache = green_cache;
  if (!mesh_dir.empty()) gc.mesh = mesh_dir, gc.method = "direct";
  const auto gr = stage("ground_response", [&] { stages::run_ground_stage(gc); });

  // The ground stage's record: receivers.csv in the force file's time, output step gc.output_dt.
  const Table rec = read_csv(dir / "ground" / "receivers.csv");
  const auto& t = rec.data[rec.column("t_s")];
  const double dt = t[1] - t[0], t0 = t.front();
  const auto forces = sem::read_wheel_forces(gc.forces, stages::kDefaultTrackWidth_m);
  // The reference: the same wheels as point loads, dynamic force with the stage's raised-cosine switch-on.
  reference::MovingLoadCase mc;
  mc.dt_s = dt, mc.samples = t.size();
  mc.fpass_hz = 0.9 * fmax, mc.fstop_hz = 1.2 * fmax;  // above the 0.8 f_max low-pass of the comparison
  mc.settings = ref_settings;  // the convergence check of the reference: denser settings than its defaults
  for (const auto& w : forces.wheels) {
    reference::MovingPointLoad l;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double tr = double(k) * dt;  // time since the start of the ground run
      const double ramp = gc.ramp > 0 && tr < gc.ramp ? 0.5 * (1 - std::cos(std::numbers::pi * tr / gc.ramp)) : 1.0;
      l.force_N.push_back(ramp * at(forces.t_s, w.F_dynamic_N, t0 + tr));
      l.x_m.push_back(at(forces.t_s, w.x_m, t0 + tr) + gc.x_shift);
    }
    l.y_m = w.y_m.front();
    mc.loads.push_back(std::move(l));
  }
  std::vector<double> dist;
  for (const auto& s : ground::split(receivers, ',')) dist.push_back(ground::number(s, "--receivers-m"));
  for (double d : dist) mc.receivers_m.push_back({gc.receiver_x, -d});
  reference::LayeredHalfSpace model;
  for (const auto& l : gc.soil)
    model.layers.push_back({std::isfinite(l.thickness_m) ? l.thickness_m : 0.0, l.shear_speed(), l.compression_speed(),
                            l.rho_kg_m3, l.eta / (2 * std::numbers::pi * gc.eta_f)});
  std::printf("computing the layered reference (%zu wheels, %zu receivers, %zu samples) ...\n", mc.loads.size(), dist.size(),
              mc.samples);
  std::fflush(stdout);
  const auto ref = reference::moving_load_velocity(model, mc);

  const double fc = 0.8 * fmax, fs = 1 / dt;
  const auto sos = post::butterworth(post::FilterType::lowpass, 4, fc, fs);
  const long pad = post::default_pad(sos, fc, fs);
  auto lp = [&](const std::vector<double>& x) { return post::filtfilt(sos, x, pad); };
  std::printf("\nbench_moving_load: truck at %g km/h over the plateau, point tyres, dynamic loads, no road; soil %s; "
              "f_max %g Hz, absorbing layer %s, route %s; both low-passed at %g Hz (zero-phase Butterworth, order 4); "
              "record %.3f..%.3f s\n",
              speed, soil.c_str(), fmax, layer.c_str(), method.c_str(), fc, t.front(), t.back());
  std::printf("  %8s %12s %12s %9s %12s %9s %9s %9s %9s\n", "d_m", "PPVz_ref", "PPVz", "dPPVz_%", "PPVy_ref", "dPPVy_%",
              "L2_vz_%", "L2_vy_%", "L2_vx_%");
  double worst_ppv = 0, worst_l2 = 0;
  Table cmp;  // the compared (low-passed) records, for plots
  cmp.add_column("t_s", t);
  for (std::size_t r = 0; r < dist.size(); ++r) {
    const std::string name = stages::receiver_name(dist[r]);
    std::vector<double> sz = lp(rec.data[rec.column(name + "_vz_m_s")]), sy = lp(rec.data[rec.column(name + "_vy_m_s")]),
                        sx = lp(rec.data[rec.column(name + "_vx_m_s")]);
    std::vector<double> rz, ry, rx;
    for (const auto& v : ref[r]) rz.push_back(v[0]), rx.push_back(v[1]), ry.push_back(v[2]);
    rz = lp(rz), ry = lp(ry), rx = lp(rx);
    cmp.add_column(name + "_vz_ref_m_s", rz), cmp.add_column(name + "_vz_m_s", sz);
    cmp.add_column(name + "_vy_ref_m_s", ry), cmp.add_column(name + "_vy_m_s", sy);
    cmp.add_column(name + "_vx_ref_m_s", rx), cmp.add_column(name + "_vx_m_s", sx);
    const double pz = peak(rz), py = peak(ry);
    const double ez = 100 * (peak(sz) / pz - 1), ey = 100 * (peak(sy) / py - 1);
    const double lz = 100 * reference::relative_l2_error(t, sz, rz, t.front(), t.back());
    const double ly = 100 * reference::relative_l2_error(t, sy, ry, t.front(), t.back());
    const double lx = 100 * reference::relative_l2_error(t, sx, rx, t.front(), t.back());
    worst_ppv = std::max({worst_ppv, std::abs(ez), std::abs(ey)}), worst_l2 = std::max({worst_l2, lz, ly, lx});
    std::printf("  %8g %12.4g %12.4g %+9.2f %12.4g %+9.2f %9.2f %9.2f %9.2f\n", dist[r], pz, peak(sz), ez, py, ey, lz, ly, lx);
  }
  write_csv(dir / "comparison.csv", cmp);
  std::printf("  compared records (low-passed): %s\n", (dir / "comparison.csv").c_str());
  std::printf("  worst: PPV %.2f %% (target 2 %%), relative L2 %.2f %% (target 5 %%)\n", worst_ppv, worst_l2);
  std::printf("  ground step: wall %.1f s, peak %.0f MB (run.json in %s has the stepping time)\n", gr.seconds,
              gr.peak_memory_mb, (dir / "ground").c_str());
  return 0;
}
