// The ground stage's shared setup: option checks, the force file and its window, the box around the load
// path, the plausibility warnings, the resolution and damping report, the estimate (memory checked, time),
// and resolution.txt, case.toml and run.json.
#include "ground_setup.hpp"

#include "ground_checkpoint.hpp"
#include "plausibility.hpp"
#include "process_ranks.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <limits>

#include "roadvib/common/error.hpp"
#include "roadvib/common/resources.hpp"
#include "roadvib/ground/layer.hpp"
#include "roadvib/ground/layer_text.hpp"
#include "roadvib/ground/resolution.hpp"
#include "roadvib/sem/box_memory.hpp"
#include "roadvib/sem/box_resolution.hpp"
#include "roadvib/sem/box_time.hpp"

namespace roadvib::stages {

namespace {

/// The largest damping ratio of the model's regions at f (Material::damping_ratio, paper eq. 2).
double max_damping_ratio(const sem::ElasticBox& box, double f_hz) {
  double xi = 0;
  for (const auto& m : box.regions()) xi = std::max(xi, m.damping_ratio(f_hz));
  return xi;
}

/// First time at which x(t) >= x (linear interpolation); the last time if never.
double time_at(const std::vector<double>& t, const std::vector<double>& x, double target) {
  for (std::size_t i = 1; i < t.size(); ++i)
    if (x[i] >= target) return t[i - 1] + (t[i] - t[i - 1]) * (target - x[i - 1]) / std::max(1e-300, x[i] - x[i - 1]);
  return t.back();
}

/// Road layers -> materials (undamped: the validation case gives no road damping).
std::vector<ground::Layer> road_materials(const std::vector<LayerSpec>& layers) {
  std::vector<ground::Layer> out;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto& L = layers[i];
    const std::string item = fmt::format("--road layer {}", i + 1);
    check_layer(L, false, [&](const std::string&, const std::string& m) { throw InputError(item, m); });
    out.push_back({L.thickness_m,
                   fem::Material::from_moduli(L.name, L.young_modulus(), L.poisson_ratio(), L.rho_kg_m3, 0.0, item)});
  }
  return out;
}

/// The least number of elements over [0, length] of size h inside, growing to h * growth through an absorbing
/// layer of thickness `layer` at `ends` of its ends (sem::partition places at least this many).
double least_elements(double length, double h, double layer, int ends, double growth) {
  const double inner = std::max(0.0, length - ends * layer);
  return std::max(1.0, std::ceil(inner / h - 1e-9) + ends * std::ceil(layer / (h * growth) - 1e-9));
}

/// Nodes of the smallest box of any run of `c` (the wheels' path only adds to it): along x the receiver line
/// with its margins, along y [y_lo, y_hi] with the margins, down to the depth; element sizes of the resolution
/// target (sem::build_ground_model).
double least_box_nodes(const GroundCase& c, const std::vector<ground::Layer>& soil, double y_lo, double y_hi,
                       const GroundBorder& border) {
  auto h_of = [&](double cs) { return c.size > 0 ? c.size : c.order * cs / c.fmax / c.ppw; };
  const double hxy = h_of(soil.front().material.cs_m_s()), layer = border.layer_m;
  const double nx = least_elements(2 * border.margin_m + 2 * layer, hxy, layer, 2, c.absorbing_growth);
  const double ny = least_elements(y_hi - y_lo + 2 * border.y_margin_m + 2 * layer, hxy, layer, 2, c.absorbing_growth);
  double nz = 0, top = 0;
  for (std::size_t i = 0; i < soil.size(); ++i) {
    const bool last = i + 1 == soil.size();
    const double t = last ? c.depth + layer - top : soil[i].thickness_m;
    nz += least_elements(t, h_of(soil[i].material.cs_m_s()), last ? layer : 0.0, last ? 1 : 0, c.absorbing_growth);
    top += t;
  }
  const double n = c.order;
  return (nx * n + 1) * (ny * n + 1) * (nz * n + 1);
}

/// The memory estimate of a box of `nodes` nodes (the model and the stepper, as sem::build_ground_model checks it).
sem::BoxMemoryEstimate box_memory(double nodes) {
  return sem::estimate_box_memory(static_cast<std::size_t>(std::min(nodes, 1e15)), 0, 0, false, false);
}

/// The loads line's wheels: "4 wheels (the file's per-wheel columns) at y = 1, -1, 1, -1 m" or "2 axles as 4
/// wheels at y = -1, 1, -1, 1 m (track 2 m)"; a wheel whose y varies over the run shows its range LO..HI.
std::string wheels_text(const sem::WheelForces& f, const std::vector<std::pair<double, double>>& y) {
  std::string ys;
  for (const auto& [lo, hi] : y)
    ys += (ys.empty() ? "" : ", ") + (lo == hi ? fmt::format("{:g}", lo) : fmt::format("{:g}..{:g}", lo, hi));
  if (f.per_wheel) return fmt::format("{} wheels (the file's per-wheel columns) at y = {} m", f.n_wheels(), ys);
  return fmt::format("{} axles as {} wheels at y = {} m (track {:g} m)", f.n_wheels() / 2, f.n_wheels(), ys,
                     f.track_width_m);
}

}  // namespace

std::vector<ground::Layer> soil_materials(const std::vector<LayerSpec>& layers, double f_eta) {
  std::vector<ground::Layer> out;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto& L = layers[i];
    const std::string item = fmt::format("--soil layer {}", i + 1);
    check_layer(L, true, [&](const std::string&, const std::string& m) { throw InputError(item, m); });
    out.push_back({L.thickness_m,
                   fem::Material::from_speeds(L.name, L.shear_speed(), L.compression_speed(), L.rho_kg_m3,
                                              fem::Material::beta_from_loss_factor(L.eta, f_eta), item)});
  }
  return out;
}

GroundBorder ground_border(const GroundCase& c, double cs_min_m_s) {
  const bool pml_kind = sem::parse_absorbing_kind(c.absorbing_kind) == sem::AbsorbingLayer::Kind::pml;
  GroundBorder b;
  const double wavelength = cs_min_m_s / c.fmax;
  b.layer_m = ground::absorbing_layer_thickness(c.absorbing_layer, "--absorbing-layer-m",
                                                (pml_kind ? kPmlAutoWavelengths : kSpongeAutoWavelengths) * wavelength);
  b.pml = pml_kind && b.layer_m > 0;
  b.amplitude = c.absorbing_amplitude.value_or(pml_kind ? kPmlAmplitude : kSpongeAmplitude);
  b.margin_m = c.margin.value_or(b.pml ? 0.0 : kDashpotMargin_m);
  b.y_margin_m = c.y_margin.value_or(b.pml ? 0.0 : kDashpotYMargin_m);
  return b;
}

void check_ground_case(const GroundCase& c) {
  require(c.method == "direct" || c.method == "green", "--method",
          "expected direct (the moving-load run) or green (convolution with the Green's functions of the road's wheel "
          "tracks), got '" + c.method + "'");
  require(c.method != "green" || ground_ranks() == 1, "--method",
          fmt::format("the Green's-function route runs on one process, not on {} (mpirun -np): use the moving-load run "
                      "(--method direct; in a whole-run case --direct or method = \"direct\"), or start it without mpirun",
                      ground_ranks()));
  require(!c.forces.empty(), "--forces", "a contact_forces.csv of the vehicle step is required");
  require(!c.out.empty(), "--out", "an output directory is required");
  require(c.mesh.empty() || c.method == "direct", "--mesh",
          "the hexahedral hemisphere (--mesh) runs the moving loads directly; the Green's functions (--method green) "
          "need the box: give --method direct or leave --mesh out");
  require(c.mesh.empty() || ground_ranks() == 1, "--mesh",
          fmt::format("the hexahedral hemisphere (--mesh) runs on one process, not on {} (mpirun -np)", ground_ranks()));
  require(c.output_dt >= 0, "--output-dt-s", "must not be negative");
  (void)checkpoint_folder(c);  // --checkpoint-every-s, --resume
  // The box and the resolution target, checked here under the options' names before any work.
  auto got = [](double v) { return fmt::format(", got {:g}", v); };
  require(c.fmax > 0, "--fmax-hz", "must be > 0" + got(c.fmax));
  require(c.ppw > 0, "--points-per-wavelength", "must be > 0" + got(c.ppw));
  require(c.order >= 1 && c.order <= 8, "--order", "must be 1..8" + got(c.order));
  require(c.size >= 0, "--size-m", "must not be negative (0: from the resolution target)" + got(c.size));
  require(c.dt >= 0, "--dt-s", "must not be negative (0: 0.9 of the stable step)" + got(c.dt));
  require(c.depth > 0, "--depth-m", "must be > 0" + got(c.depth));
  require(c.margin.value_or(0) >= 0, "--margin-m", "must not be negative" + got(c.margin.value_or(0)));
  require(c.y_margin.value_or(0) >= 0, "--y-margin-m", "must not be negative" + got(c.y_margin.value_or(0)));
  require(c.road_width > 0, "--road-width-m", "must be > 0" + got(c.road_width));
  require(c.patch_l > 0, "--patch-length-m", "must be > 0" + got(c.patch_l));
  require(c.patch_w > 0, "--patch-width-m", "must be > 0" + got(c.patch_w));
  require(c.ramp >= 0, "--ramp-s", "must not be negative" + got(c.ramp));
  require(c.t_start >= 0, "--t-start-s", "must not be negative (0: automatic)" + got(c.t_start));
  require(c.eta_f > 0, "--eta-frequency-hz", "must be > 0" + got(c.eta_f));
  require(c.duration >= 0, "--duration-s", fmt::format("must not be negative (0: automatic), got {:g} s", c.duration));
  (void)sem::parse_load_part(c.load);
  const auto dist = parse_distances(c.receivers, "--receivers-m");
  // The layers' physics (Poisson's ratio in [0, 0.5), Cp >= sqrt(2) Cs, positive density and moduli).
  const auto soil = soil_materials(c.soil, c.eta_f);
  (void)road_materials(c.road);
  double interfaces = 0;
  for (std::size_t i = 0; i + 1 < c.soil.size(); ++i) interfaces += c.soil[i].thickness_m;
  require(c.depth > interfaces, "--depth-m",
          fmt::format("the box ({:g} m deep) must reach below the last soil layer interface ({:g} m down)", c.depth,
                      interfaces));
  const GroundBorder border = ground_border(c, ground::slowest_shear_speed(soil));  // InputError for a bad thickness or kind
  require(border.amplitude > 0 && border.amplitude < 1, "--absorbing-amplitude", "must lie in (0, 1)" + got(border.amplitude));
  require(c.absorbing_growth >= 1 && c.absorbing_growth <= 10, "--absorbing-growth", "must lie in [1, 10]" + got(c.absorbing_growth));
  require(std::isfinite(c.pml_kappa) && c.pml_kappa >= 1, "--pml-kappa", "must be >= 1 (1: no real stretch)" + got(c.pml_kappa));
  require(std::isfinite(c.pml_alpha) && c.pml_alpha >= 0, "--pml-alpha-per-s", "must be >= 0 (0: automatic)" + got(c.pml_alpha));
  require(c.damping == "band-limited" || c.damping == "kelvin-voigt", "--damping-model",
          "expected band-limited or kelvin-voigt, got '" + c.damping + "'");
  require(c.cutoff >= 0, "--damping-cutoff-hz", "must not be negative");
  const double fc = c.damping == "kelvin-voigt" ? 0.0 : (c.cutoff > 0 ? c.cutoff : 8 * c.fmax);
  require(fc == 0 || fc >= 2 * c.fmax, "--damping-cutoff-hz",
          fmt::format("{:g} Hz is too close to f_max = {:g} Hz (the damping would differ from the paper's inside the "
                      "band): use at least 2 f_max", fc, c.fmax));
  if (c.method == "green") {
    require(c.green_compute == "missing" || c.green_compute == "never" || c.green_compute == "always", "--green-compute",
            "expected missing, never or always, got '" + c.green_compute + "'");
    require(c.green_x_max >= 0, "--green-x-max-m",
            fmt::format("must not be negative (0: automatic), got {:g}", c.green_x_max));
    require(c.green_duration >= 0, "--green-duration-s",
            fmt::format("must not be negative (0: automatic), got {:g}", c.green_duration));
  }
  // The receivers must lie in a model this machine can hold: the smallest box of any run (the receivers, the
  // road strip and the margins; the wheels' path only adds to it) against the memory available now.
  const double avail = available_memory_mb();
  const double rmax = *std::max_element(dist.begin(), dist.end()), rmin = *std::min_element(dist.begin(), dist.end());
  const bool road = !c.road.empty();
  const double road_lo = road ? c.road_axis - 0.5 * c.road_width : -rmin, road_hi = road ? c.road_axis + 0.5 * c.road_width : -rmin;
  const auto least = box_memory(least_box_nodes(c, soil, std::min(-rmax, road_lo), std::max(-rmin, road_hi), border));
  if (avail > 0 && least.total_mb() > kUsableMemoryFraction * avail) {
    const auto without = box_memory(least_box_nodes(c, soil, road_lo, road_hi, border));
    const double far = std::max(std::abs(rmax), std::abs(rmin));
    if (without.total_mb() <= kUsableMemoryFraction * avail)
      throw InputError("--receivers-m",
                       fmt::format("a receiver {:g} m from the wheel path lies beyond any model this machine can hold: "
                                   "the smallest box that reaches it needs about {:.0f} MB, more than the {:.0f} MB "
                                   "available; nearer receivers, a lower --fmax-hz or a larger --size-m",
                                   far, least.total_mb(), avail));
    sem::require_memory(least, c.size > 0 ? "--size-m" : "--fmax-hz", "a lower --fmax-hz, fewer --points-per-wavelength, a larger --size-m or smaller margins");
  }
}

GroundSetup prepare_ground(const GroundCase& c) {
  check_ground_case(c);
  GroundSetup s;
  s.load_part = sem::parse_load_part(c.load);
  s.forces = sem::read_wheel_forces(c.forces, c.track.value_or(kDefaultTrackWidth_m));
  const auto& forces = s.forces;
  if (forces.per_wheel && c.track)
    throw InputError("--track-width-m",
                     fmt::format("{} has per-wheel columns: its y_wheel{{j}}_m give each wheel's lateral position, so a "
                                 "track width does not apply (it is used for per-axle files only); leave "
                                 "--track-width-m out",
                                 c.forces));
  s.distances_m = parse_distances(c.receivers, "--receivers-m");
  const auto& dist = s.distances_m;
  const double rmax = *std::max_element(dist.begin(), dist.end());
  const double rmin = *std::min_element(dist.begin(), dist.end());
  // Time window in the force file's time (wheels are numbered front to rear).
  const auto& front = forces.wheels.front();
  const auto& rear = forces.wheels.back();
  const double t0 = c.t_start > 0 ? c.t_start : std::max(forces.t_s.front(), time_at(forces.t_s, front.x_m, -c.lead_m - c.x_shift));
  const double dur = c.duration > 0 ? c.duration : time_at(forces.t_s, rear.x_m, 3.0 - c.x_shift) + 0.5 - t0;
  require(dur > 0, "--duration-s", "the run would have no length");
  s.t0_s = t0, s.duration_s = dur;
  // Box around the load path and the receivers; each wheel's y range over the run.
  double xlo = 1e300, xhi = -1e300;
  s.wheel_y_m.assign(forces.n_wheels(), {1e300, -1e300});
  auto& wheel_y = s.wheel_y_m;
  for (std::size_t j = 0; j < forces.n_wheels(); ++j) {
    const auto& w = forces.wheels[j];
    for (std::size_t i = 0; i < forces.t_s.size(); ++i)
      if (forces.t_s[i] >= t0 - 1e-9 && forces.t_s[i] <= t0 + dur + 1e-9) {
        xlo = std::min(xlo, w.x_m[i] + c.x_shift), xhi = std::max(xhi, w.x_m[i] + c.x_shift);
        wheel_y[j].first = std::min(wheel_y[j].first, w.y_m[i]), wheel_y[j].second = std::max(wheel_y[j].second, w.y_m[i]);
      }
  }
  require(xlo <= xhi, "--forces", fmt::format("{}: no samples between t = {:g} and {:g} s", c.forces, t0, t0 + dur));
  s.x_lo_m = xlo, s.x_hi_m = xhi;
  double ywlo = 1e300, ywhi = -1e300;
  for (const auto& [lo, hi] : wheel_y) ywlo = std::min(ywlo, lo), ywhi = std::max(ywhi, hi);
  sem::GroundModelSpec& ms = s.model;
  ms.soil = soil_materials(c.soil, c.eta_f);
  ms.road = road_materials(c.road);
  ms.road_width_m = c.road_width, ms.road_axis_y_m = c.road_axis;
  const GroundBorder border = ground_border(c, ground::slowest_shear_speed(ms.soil));
  s.border = border;
  ms.x_min_m = std::min(xlo, c.receiver_x) - border.margin_m, ms.x_max_m = std::max(xhi, c.receiver_x) + border.margin_m;
  // y: the receivers on both sides (receiver at y = -d), the wheels' patches (a patch width beyond the
  // wheels' centres) and the road strip, each with the margin. Without a road, symmetric wheels and
  // receivers give a box symmetric about the centre line y = 0.
  const bool road = !ms.road.empty();
  const double inf = std::numeric_limits<double>::infinity();
  ms.y_min_m = std::min({-rmax, ywlo - c.patch_w, road ? c.road_axis - 0.5 * c.road_width : inf}) - border.y_margin_m;
  ms.y_max_m = std::max({-rmin, ywhi + c.patch_w, road ? c.road_axis + 0.5 * c.road_width : -inf}) + border.y_margin_m;
  // The absorbing layer lies outside the margins: each absorbing face moves out by its thickness.
  const double layer = border.layer_m;
  ms.x_min_m -= layer, ms.x_max_m += layer, ms.y_min_m -= layer, ms.y_max_m += layer;
  ms.absorbing_layer_m = layer, ms.absorbing_amplitude = border.amplitude, ms.absorbing_growth = c.absorbing_growth;
  ms.absorbing_kind = sem::parse_absorbing_kind(c.absorbing_kind);
  ms.pml_alpha_per_s = c.pml_alpha, ms.pml_kappa_max = c.pml_kappa;
  ms.depth_m = c.depth + layer, ms.order = c.order, ms.fmax_hz = c.fmax, ms.points_per_wavelength = c.ppw, ms.size_m = c.size;
  // Along x a lattice of equal elements with an edge at the receiver line: the receivers sit on element edges,
  // and the Green's-function route's impulse runs (on the same lattice about the load) are this model shifted.
  ms.x_lattice_origin_m = c.receiver_x;
  s.damping_cutoff_hz = c.damping == "kelvin-voigt" ? 0.0 : (c.cutoff > 0 ? c.cutoff : 8 * c.fmax);
  s.wheels = wheels_text(forces, wheel_y);
  // Plausibility, before any work: the forces, the wheels' speed, the receivers in the box.
  s.warnings = force_warnings(forces, t0, t0 + dur, ms.soil);
  ReceiverLayout layout;
  for (double d : dist) layout.receivers.push_back({receiver_name(d), {c.receiver_x, -d}});
  // The border a receiver must keep clear of: the layer's inner face, or, inside a perfectly matched layer
  // (matched to the soil at that face), the box's faces.
  const double inner = border.pml ? 0.0 : layer;
  layout.x_min_m = ms.x_min_m + inner, layout.x_max_m = ms.x_max_m - inner;
  layout.y_min_m = ms.y_min_m + inner, layout.y_max_m = ms.y_max_m - inner;
  layout.wavelength_m = ms.soil.front().material.cs_m_s() / c.fmax;
  for (auto& w : receiver_warnings(layout, wheel_y, dur, ms.soil)) s.warnings.push_back(std::move(w));
  for (const auto& w : s.warnings) std::printf("warning: %s\n", w.c_str());
  std::fflush(stdout);
  s.rss_start_mb = rss_mb();
  return s;
}

ModelReport report_model(const GroundCase& c, const GroundSetup& s, const sem::GroundModel& model,
                         const sem::GroundSteps& steps, std::size_t n_records, std::size_t n_receivers, std::size_t runs,
                         std::size_t n_steps, const Estimate& extra) {
  ModelReport out;
  const double fc = s.damping_cutoff_hz;
  const auto report = sem::box_resolution(model.box, c.fmax, c.eta_f, steps.dt_s,
                                          steps.fine_element.empty() ? nullptr : &steps.fine_element, steps.substeps);
  out.resolution = ground::format_resolution(report);
  out.warnings = ground::resolution_warnings(report);
  for (const auto& l : out.resolution) std::printf("%s\n", l.c_str());
  if (fc > 0) {
    // Loss tangent and modulus of the band-limited model against Kelvin-Voigt (ExplicitStepper's header):
    // M* = M (1 + i w beta H), H = (1 + 3 x^2 - 2 i x^3) / (1 + x^2)^2, x = w T = 2 f / f_c; the loss tangent
    // Im M* / Re M* against w beta, the speed from Re M* (to first order).
    auto modulus = [&](double f) {
      const double x = 2 * f / fc, bw = 2 * max_damping_ratio(model.box, f);
      const std::complex<double> h = std::complex<double>(1 + 3 * x * x, -2 * x * x * x) / ((1 + x * x) * (1 + x * x));
      return std::pair{bw, 1.0 + std::complex<double>(0, bw) * h};
    };
    auto damping_pct = [&](double f) {
      const auto [bw, m] = modulus(f);
      return 100 * (m.imag() / m.real() / bw - 1);
    };
    auto speed_pct = [&](double f) { return 50 * (modulus(f).second.real() - 1); };
    std::printf("  damping model: band-limited at %g Hz (the paper's Kelvin-Voigt below it; damping %+.2f %% and wave "
                "speed %+.3f %% against the paper's at %g Hz, %+.1f %% and %+.2f %% at f_max)\n",
                fc, damping_pct(c.eta_f), speed_pct(c.eta_f), c.eta_f, damping_pct(c.fmax), speed_pct(c.fmax));
  } else {
    std::printf("  damping model: Kelvin-Voigt (the paper's beta K at every frequency)\n");
  }
  // Memory before the stepper allocates: refused, with the figures, when it would not fit; then the time,
  // from the kernel timed on this model (on arrays no larger than the stepper's own).
  const auto memory = sem::estimate_box_memory(model.box.grid().n_nodes(), runs > 0 ? n_records : 0, n_receivers,
                                               steps.damping_tau_s > 0, !steps.fine_element.empty(),
                                               model.box.pml() ? model.box.pml()->n_memory_values() : 0);
  Estimate& e = out.estimate;
  e = sem::to_estimate(memory);
  if (runs == 0) e.set_memory("stepping", 0);  // every impulse run cached: no stepper
  // The base: the program, the forces and what the process held before (earlier stages of a whole run).
  e.set_memory("base", std::max(e.memory_part_mb("base"), s.rss_start_mb));
  for (const auto& m : extra.memory_mb) e.memory_mb.push_back(m);
  require_memory(e, c.size > 0 ? "--size-m" : "--fmax-hz",
                 "a lower --fmax-hz (or a larger --size-m), smaller margins or fewer receivers");
  const bool band_limited = steps.damping_tau_s > 0;
  const sem::BoxStepCost cost =
      runs > 0 ? sem::time_box_step(model.box, steps.fine_element, steps.substeps, band_limited) : sem::BoxStepCost{};
  e.add_time("setup so far", s.clock.seconds());
  if (runs > 0) sem::add_box_time(e, cost, n_steps > 0 ? n_steps : n_records, runs);
  for (const auto& t : extra.time_s) e.time_s.push_back(t);
  std::printf("%s\n", format_estimate(e).c_str());
  for (const auto& w : out.warnings) std::printf("warning: %s\n", w.c_str());
  std::fflush(stdout);
  return out;
}

void print_representative_data_notice() {
  std::printf("ground_response: soil, road, tyre patch and track are the REPRESENTATIVE data of "
              "shared/reference/validation-case.md unless set (not measured)\n");
}

Table decimated_receivers(const ground::ReceiverRecorder& recorder, double dt_s, double output_dt_s, double t0_s) {
  const Table full = recorder.table();
  const auto k = output_dt_s > 0 ? std::max<std::size_t>(1, std::size_t(std::lround(output_dt_s / dt_s))) : 1;
  Table table;
  for (std::size_t q = 0; q < full.columns.size(); ++q) {
    std::vector<double> col;
    for (std::size_t i = 0; i + k <= full.data[q].size(); i += k) {
      double m = 0;
      for (std::size_t j = 0; j < k; ++j) m += full.data[q][i + j];
      col.push_back(m / double(k));
    }
    table.add_column(full.columns[q], col);
  }
  for (double& t : table.data[0]) t += t0_s;
  return table;
}

void write_run_files(OutputDir& dir, const GroundCase& c, const GroundSetup& s, const ModelReport& report,
                     const nlohmann::json& extra) {
  {
    std::ofstream f(dir.file("resolution.txt"));
    for (const auto& l : report.resolution) f << l << "\n";
    for (const auto& w : report.warnings) f << "warning: " << w << "\n";
  }
  {
    // A per-axle file ran with the track width it was split over (written out, as every default is).
    GroundCase resolved = c;
    if (!s.forces.per_wheel) resolved.track = s.forces.track_width_m;
    resolved.checkpoint_every = 0, resolved.resume.clear(), resolved.checkpoint_dir.clear();  // how it ran, not what
    std::ofstream f(dir.file("case.toml"));
    f << "# ground_response " << ROADVIB_VERSION << ": resolved options of this run\n"
      << "# loads: " << s.wheels << "\n"
      << resolved_case_toml("ground_response", "ground", ground_schema, resolved);
  }
  nlohmann::json j;
  j["representative_data"] = true;
  j["load"] = sem::to_string(s.load_part);
  j["wheel_columns"] = s.forces.per_wheel;  // false: per-axle columns, two wheels per axle at -+track/2
  j["track_width_m"] = s.forces.per_wheel ? nlohmann::json(nullptr) : nlohmann::json(s.forces.track_width_m);
  j["wheels"] = nlohmann::json::array();
  for (std::size_t w = 0; w < s.forces.n_wheels(); ++w) {
    nlohmann::json jw = {{"y_min_m", s.wheel_y_m[w].first}, {"y_max_m", s.wheel_y_m[w].second}};
    if (s.forces.per_wheel) jw["wheel"] = w + 1; else jw["axle"] = s.forces.wheels[w].axle;
    j["wheels"].push_back(jw);
  }
  j["t_begin_s"] = s.t0_s, j["duration_s"] = s.duration_s;
  j["damping_model"] = s.damping_cutoff_hz > 0 ? "band-limited" : "kelvin-voigt", j["damping_cutoff_hz"] = s.damping_cutoff_hz;
  std::vector<std::string> warnings = s.warnings;
  warnings.insert(warnings.end(), report.warnings.begin(), report.warnings.end());
  j["fmax_hz"] = c.fmax, j["warnings"] = warnings;
  j.update(extra);
  // The estimate made before the stepping, beside the measured figures (setup_s, stepping_s, peak_memory_mb,
  // the Green's functions' green_s and convolution_s) and the stage's whole time.
  j["estimate"] = estimate_json(report.estimate);
  j["seconds"] = s.clock.seconds();
  std::ofstream(dir.file("run.json")) << j.dump(2) << "\n";
}

}  // namespace roadvib::stages
