// The ground stage: its schema and the run of the paper's model on the spectral-element box (runtime/sem):
// the receivers, the time window in the force file's time, the box around the load path, the moving tyre
// loads, the resolution check, the stepping and the output files.
#include "ground_stage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "roadvib/common/csv.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/common/output_dir.hpp"
#include "roadvib/ground/layer_text.hpp"
#include "roadvib/ground/resolution.hpp"
#include "roadvib/sem/box_memory.hpp"
#include "roadvib/sem/box_resolution.hpp"
#include "roadvib/sem/contact_forces.hpp"
#include "roadvib/sem/ground_run.hpp"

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

/// Soil layers -> materials (beta = eta / (2 pi f_eta), paper eq. 3).
std::vector<ground::Layer> soil_materials(const std::vector<LayerSpec>& layers, double f_eta) {
  std::vector<ground::Layer> out;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto& L = layers[i];
    const std::string item = fmt::format("--soil layer {}", i + 1);
    require(L.eta >= 0, item, "the loss factor must not be negative");
    out.push_back({L.thickness_m,
                   fem::Material::from_speeds(L.name, L.shear_speed(), L.compression_speed(), L.rho_kg_m3,
                                              fem::Material::beta_from_loss_factor(L.eta, f_eta), item)});
  }
  return out;
}

/// Road layers -> materials (undamped: the validation case gives no road damping).
std::vector<ground::Layer> road_materials(const std::vector<LayerSpec>& layers) {
  std::vector<ground::Layer> out;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto& L = layers[i];
    out.push_back({L.thickness_m, fem::Material::from_moduli(L.name, L.young_modulus(), L.poisson_ratio(), L.rho_kg_m3, 0.0,
                                                            fmt::format("--road layer {}", i + 1))});
  }
  return out;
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

std::vector<double> parse_distances(const std::string& text, const std::string& item) {
  std::vector<double> dist;
  const char sep = text.find(':') != std::string::npos ? ':' : ',';
  const auto f = ground::split(text, sep, true);
  if (sep == ':') {
    require(f.size() == 2, item, "a range reads FIRST:LAST (every metre)");
    const double a = parse_number(f[0], item), b = parse_number(f[1], item);
    require(b >= a && b - a <= 1e5, item, "a range FIRST:LAST needs FIRST <= LAST");
    for (double d = a; d <= b + 1e-9; d += 1) dist.push_back(d);
  } else {
    for (const auto& s : f) dist.push_back(parse_number(s, item));
  }
  require(!dist.empty(), item, "at least one receiver");
  for (double& d : dist) d += 0.0;  // -0 + 0 = +0 (IEEE 754 round to nearest): "-0" is the receiver d0m
  std::vector<double> sorted = dist;
  std::sort(sorted.begin(), sorted.end());
  const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
  require(twice == sorted.end(), item,
          fmt::format("the distance {:g} m is given twice (one receiver per distance)", twice == sorted.end() ? 0.0 : *twice));
  return dist;
}

std::string receiver_name(double d) { return fmt::format("d{:g}m", d + 0.0); }

void ground_schema(Schema& s, GroundCase& c) {
  s.add("forces", c.forces, "contact_forces.csv of the vehicle step (required)", "-");
  s.add("mesh", c.mesh, "output directory of mesh_ground (not read by the spectral-element model; see README)", "-");
  s.add("out", c.out, "output directory (required)", "-");
  s.add_text("receivers_m", "receiver distances from the vehicle's centre line, m (receiver at y = -d: negative d on the "
             "+y side): list \"-8,0,8,16\" or range \"0:24\" (every metre)",
             [&c](const std::string& t, const std::string& item) { (void)parse_distances(t, item), c.receivers = t; },
             [&c] { return c.receivers; }, "receivers.distances_m");
  s.add("receiver_x_m", c.receiver_x, "x of the receiver line (x = 0: the obstacle), m", "receivers.x_m");
  s.add("duration_s", c.duration, "ground run length, s (0: until the rear axle is 3 m past the obstacle + 0.5 s)");
  s.add("t_start_s", c.t_start, "start in the force file's time, s (0: when the front axle is lead_m before the obstacle)");
  s.add("lead_m", c.lead_m, "distance of the front axle before the obstacle at the start, m");
  s.add("fmax_hz", c.fmax, "highest frequency of interest (resolution target), Hz");
  s.add("load", c.load, "total (static + dynamic, as in the paper) | dynamic");
  s.add("ramp_s", c.ramp, "raised-cosine switch-on of the loads, s");
  s.add("viscous_springs", c.springs, "springs of the viscous-spring boundary on the absorbing faces (sustained loads)");
  s.add("damping_model", c.damping,
           "band-limited (beta K on the velocity low-passed at the cut-off: the paper's Kelvin-Voigt damping below it, a "
           "3x larger explicit step) | kelvin-voigt (the paper's beta K at every frequency)");
  s.add("absorbing_layer_m", c.absorbing_layer,
        "absorbing layer added outside the margins (mass-proportional damping growing towards the box's faces), m | "
        "auto (7.5 shear wavelengths at f_max of the slowest soil layer) | none");
  s.add("absorbing_amplitude", c.absorbing_amplitude, "amplitude left after a shear wave's round trip through the absorbing layer");
  s.add("absorbing_growth", c.absorbing_growth, "element size at the box's faces over the size inside (elements grow through the layer)");
  s.add("damping_cutoff_hz", c.cutoff, "cut-off of the band-limited damping, Hz (0: 8 x f_max)");
  s.add("local_time_stepping", c.lts,
           "substeps for the road's stiff elements (Diaz and Grote 2009); off: the whole model at the asphalt's step");
  s.add("eta_frequency_hz", c.eta_f, "frequency at which beta = eta / (2 pi f) is set (paper eq. 3), Hz", "soil.eta_frequency_hz");
  s.add("road_width_m", c.road_width, "road width, m (representative)", "road.width_m");
  s.add("road_axis_y_m", c.road_axis, "y of the road axis (the truck's axis is y = 0), m (representative)", "road.axis_y_m");
  s.add("patch_length_m", c.patch_l, "tyre contact patch along x, per wheel, m (representative)", "vehicle.patch_length_m");
  s.add("patch_width_m", c.patch_w, "tyre contact patch along y, per wheel, m (representative)", "vehicle.patch_width_m");
  // The whole-run case's vehicle.track_width_m is the vehicle stage's: its contact_forces.csv has per-wheel y.
  s.add("track_width_m", c.track,
        "wheel centre to wheel centre for a per-axle contact_forces.csv (two wheels per axle at -+track/2, half the "
        "force each), m (representative; unset: 2); not with a per-wheel file (its y_wheel{j}_m give each wheel's y)",
        "-");
  s.add("x_shift_m", c.x_shift, "box x = force-file x + x_shift_m (the box's x = 0 is the obstacle)");
  s.add("order", c.order, "spectral-element order");
  s.add("points_per_wavelength", c.ppw, "GLL intervals per shear wavelength at f_max");
  s.add("size_m", c.size, "element edge in x and y, m (0: from the resolution target)");
  s.add("dt_s", c.dt, "time step, s (0: 0.9 of the stable step)");
  s.add("margin_m", c.margin, "box margin around the load path in x, m");
  s.add("y_margin_m", c.y_margin, "box margin beyond the last receiver and the road edge, m");
  s.add("depth_m", c.depth, "box depth, m");
  s.add("output_dt_s", c.output_dt, "sampling of receivers.csv, s: block means of the steps in each interval (a "
                                       "boxcar anti-alias filter); 0: every step");
  s.add("snapshot_every", c.snapshot_every, "surface VTU every N steps (-1: every 0.02 s; 0: none)", "output.snapshot_every");
  s.add_text("soil", "soil layers \"h,cs,cp,rho,eta;...;inf,cs,cp,rho,eta\" [m, m/s, m/s, kg/m^3, -] (representative)",
             [&c](const std::string& t, const std::string& item) { c.soil = parse_soil_layers(t, item); },
             [&c] { return soil_layers_text(c.soil); }, "soil.layers");
  s.add_text("road", "road layers top first \"h,E,nu,rho;...\" [m, Pa, -, kg/m^3] (representative); \"\" for no road",
             [&c](const std::string& t, const std::string& item) { c.road = parse_road_layers(t, item); },
             [&c] { return road_layers_text(c.road); }, "road.layers");
}

void run_ground_stage(const GroundCase& c) {
    require(!c.forces.empty(), "--forces", "a contact_forces.csv of the vehicle step is required");
    require(!c.out.empty(), "--out", "an output directory is required");
    require(c.mesh.empty(), "--mesh",
            "reading mesh_ground's tetrahedral mesh is not supported by the spectral-element ground model (it builds its "
            "own box from --soil, --road and the resolution target); leave --mesh out");
    require(c.output_dt >= 0, "--output-dt-s", "must not be negative");
    // The box and the resolution target, checked here under the options' names before any work.
    auto got = [](double v) { return fmt::format(", got {:g}", v); };
    require(c.fmax > 0, "--fmax-hz", "must be > 0" + got(c.fmax));
    require(c.ppw > 0, "--points-per-wavelength", "must be > 0" + got(c.ppw));
    require(c.order >= 1 && c.order <= 8, "--order", "must be 1..8" + got(c.order));
    require(c.size >= 0, "--size-m", "must not be negative (0: from the resolution target)" + got(c.size));
    require(c.dt >= 0, "--dt-s", "must not be negative (0: 0.9 of the stable step)" + got(c.dt));
    require(c.depth > 0, "--depth-m", "must be > 0" + got(c.depth));
    require(c.margin >= 0, "--margin-m", "must not be negative" + got(c.margin));
    require(c.y_margin >= 0, "--y-margin-m", "must not be negative" + got(c.y_margin));
    require(c.road_width > 0, "--road-width-m", "must be > 0" + got(c.road_width));
    require(c.patch_l > 0, "--patch-length-m", "must be > 0" + got(c.patch_l));
    require(c.patch_w > 0, "--patch-width-m", "must be > 0" + got(c.patch_w));
    require(c.ramp >= 0, "--ramp-s", "must not be negative" + got(c.ramp));
    require(c.t_start >= 0, "--t-start-s", "must not be negative (0: automatic)" + got(c.t_start));
    require(c.eta_f > 0, "--eta-frequency-hz", "must be > 0" + got(c.eta_f));
    const auto load_part = sem::parse_load_part(c.load);
    const auto forces = sem::read_wheel_forces(c.forces, c.track.value_or(kDefaultTrackWidth_m));
    if (forces.per_wheel && c.track)
      throw InputError("--track-width-m",
                       fmt::format("{} has per-wheel columns: its y_wheel{{j}}_m give each wheel's lateral position, so a "
                                   "track width does not apply (it is used for per-axle files only); leave "
                                   "--track-width-m out",
                                   c.forces));
    const std::vector<double> dist = parse_distances(c.receivers, "--receivers-m");
    const double rmax = *std::max_element(dist.begin(), dist.end());
    const double rmin = *std::min_element(dist.begin(), dist.end());
    // Time window in the force file's time (wheels are numbered front to rear).
    const auto& front = forces.wheels.front();
    const auto& rear = forces.wheels.back();
    const double t0 = c.t_start > 0 ? c.t_start : std::max(forces.t_s.front(), time_at(forces.t_s, front.x_m, -c.lead_m - c.x_shift));
    require(c.duration >= 0, "--duration-s", fmt::format("must not be negative (0: automatic), got {:g} s", c.duration));
    const double dur = c.duration > 0 ? c.duration : time_at(forces.t_s, rear.x_m, 3.0 - c.x_shift) + 0.5 - t0;
    require(dur > 0, "--duration-s", "the run would have no length");
    // Box around the load path and the receivers; each wheel's y range over the run.
    double xlo = 1e300, xhi = -1e300;
    std::vector<std::pair<double, double>> wheel_y(forces.n_wheels(), {1e300, -1e300});
    for (std::size_t j = 0; j < forces.n_wheels(); ++j) {
      const auto& w = forces.wheels[j];
      for (std::size_t i = 0; i < forces.t_s.size(); ++i)
        if (forces.t_s[i] >= t0 - 1e-9 && forces.t_s[i] <= t0 + dur + 1e-9) {
          xlo = std::min(xlo, w.x_m[i] + c.x_shift), xhi = std::max(xhi, w.x_m[i] + c.x_shift);
          wheel_y[j].first = std::min(wheel_y[j].first, w.y_m[i]), wheel_y[j].second = std::max(wheel_y[j].second, w.y_m[i]);
        }
    }
    require(xlo <= xhi, "--forces", fmt::format("{}: no samples between t = {:g} and {:g} s", c.forces, t0, t0 + dur));
    double ywlo = 1e300, ywhi = -1e300;
    for (const auto& [lo, hi] : wheel_y) ywlo = std::min(ywlo, lo), ywhi = std::max(ywhi, hi);
    sem::GroundModelSpec ms;
    ms.soil = soil_materials(c.soil, c.eta_f);
    ms.road = road_materials(c.road);
    ms.road_width_m = c.road_width, ms.road_axis_y_m = c.road_axis;
    ms.x_min_m = std::min(xlo, c.receiver_x) - c.margin, ms.x_max_m = std::max(xhi, c.receiver_x) + c.margin;
    // y: the receivers on both sides (receiver at y = -d), the wheels' patches (a patch width beyond the
    // wheels' centres) and the road strip, each with the margin. Without a road, symmetric wheels and
    // receivers give a box symmetric about the centre line y = 0.
    const bool road = !ms.road.empty();
    const double inf = std::numeric_limits<double>::infinity();
    ms.y_min_m = std::min({-rmax, ywlo - c.patch_w, road ? c.road_axis - 0.5 * c.road_width : inf}) - c.y_margin;
    ms.y_max_m = std::max({-rmin, ywhi + c.patch_w, road ? c.road_axis + 0.5 * c.road_width : -inf}) + c.y_margin;
    // The absorbing layer lies outside the margins: each absorbing face moves out by its thickness.
    double cs_min = std::numeric_limits<double>::infinity();
    for (const auto& l : ms.soil) cs_min = std::min(cs_min, l.material.cs_m_s());
    const double layer = ground::absorbing_layer_thickness(c.absorbing_layer, "--absorbing-layer-m", 7.5 * cs_min / c.fmax);
    require(c.absorbing_amplitude > 0 && c.absorbing_amplitude < 1, "--absorbing-amplitude", "must lie in (0, 1)" + got(c.absorbing_amplitude));
    require(c.absorbing_growth >= 1 && c.absorbing_growth <= 10, "--absorbing-growth", "must lie in [1, 10]" + got(c.absorbing_growth));
    ms.x_min_m -= layer, ms.x_max_m += layer, ms.y_min_m -= layer, ms.y_max_m += layer;
    ms.absorbing_layer_m = layer, ms.absorbing_amplitude = c.absorbing_amplitude, ms.absorbing_growth = c.absorbing_growth;
    ms.depth_m = c.depth + layer, ms.order = c.order, ms.fmax_hz = c.fmax, ms.points_per_wavelength = c.ppw, ms.size_m = c.size;
    ms.x_breaks_m = {c.receiver_x};
    auto model = sem::build_ground_model(ms);
    if (load_part == sem::LoadPart::total && c.springs)
      model.box.set_boundary_springs({0.5 * (xlo + xhi), 0.0, 0.0});
    sem::MovingLoadOptions lo;
    lo.patch_length_m = c.patch_l, lo.patch_width_m = c.patch_w, lo.y_path_m = 0;
    lo.x_shift_m = c.x_shift, lo.load = load_part;
    if (road) lo.y_road_min_m = model.road_y_min_m, lo.y_road_max_m = model.road_y_max_m;
    const sem::MovingTyreLoads loads(model.box, forces, lo);
    sem::GroundRunCase gc;
    gc.t_begin_s = t0, gc.duration_s = dur, gc.ramp_s = c.ramp, gc.dt_s = c.dt;
    for (double d : dist) gc.receivers.push_back({receiver_name(d), {c.receiver_x, -d, model.surface_z_m(-d)}});
    loads.validate(t0, t0 + dur);  // before the output directory exists
    for (const auto& [name, p] : gc.receivers) (void)sem::locate_receiver(model.box, name, p);
    OutputDir dir(c.out);
    const std::string wheels = wheels_text(forces, wheel_y);
    std::printf("ground_response: soil, road, tyre patch and track are the REPRESENTATIVE data of "
                "shared/reference/validation-case.md unless set (not measured)\n");
    std::printf("loads: %s force of %s from %s, t = %.3f..%.3f s, load path x = %.2f..%.2f m; box x %.1f..%.1f, "
                "y %.1f..%.1f, depth %.1f m, absorbing layer %.1f m\n",
                sem::to_string(load_part), wheels.c_str(), c.forces.c_str(), t0, t0 + dur, xlo, xhi, ms.x_min_m,
                ms.x_max_m, ms.y_min_m, ms.y_max_m, ms.depth_m, ms.absorbing_layer_m);
    // Resolution check before stepping.
    std::vector<std::string> warnings;
    gc.local_time_stepping = c.lts;
    require(c.damping == "band-limited" || c.damping == "kelvin-voigt", "--damping-model",
            "expected band-limited or kelvin-voigt, got '" + c.damping + "'");
    require(c.cutoff >= 0, "--damping-cutoff-hz", "must not be negative");
    const double fc = c.damping == "kelvin-voigt" ? 0.0 : (c.cutoff > 0 ? c.cutoff : 8 * c.fmax);
    require(fc == 0 || fc >= 2 * c.fmax, "--damping-cutoff-hz",
            fmt::format("{:g} Hz is too close to f_max = {:g} Hz (the damping would differ from the paper's inside the "
                        "band): use at least 2 f_max", fc, c.fmax));
    gc.damping_cutoff_hz = fc;
    gc.steps = sem::plan_ground_steps(model, c.dt, c.lts, fc);
    const double dt = gc.steps.dt_s;
    gc.dt_s = dt;
    const auto report = sem::box_resolution(model.box, c.fmax, c.eta_f, dt,
                                            gc.steps.fine_element.empty() ? nullptr : &gc.steps.fine_element,
                                            gc.steps.substeps);
    const auto resolution = ground::format_resolution(report);
    warnings = ground::resolution_warnings(report);
    for (const auto& l : resolution) std::printf("%s\n", l.c_str());
    if (fc > 0) {
      // Loss tangent and modulus of the band-limited model against Kelvin-Voigt (ExplicitStepper's header):
      // M* = M (1 + i w beta / (1 + i w tau)); damping lower by 1 - 1 / (1 + (w tau)^2 + beta w^2 tau), speed
      // higher by ~ beta w^2 tau / (2 (1 + (w tau)^2)).
      auto lower = [&](double f) {
        const double wt = f / fc, bw = 2 * max_damping_ratio(model.box, f);
        return 100 * (1 - 1 / (1 + wt * wt + bw * wt));
      };
      auto faster = [&](double f) {
        const double wt = f / fc, bw = 2 * max_damping_ratio(model.box, f);
        return 50 * bw * wt / (1 + wt * wt);
      };
      std::printf("  damping model: band-limited at %g Hz (the paper's Kelvin-Voigt below it; damping %.2f %% lower and waves "
                  "%.2f %% faster than the paper's at %g Hz, %.1f %% and %.2f %% at f_max)\n",
                  fc, lower(c.eta_f), faster(c.eta_f), c.eta_f, lower(c.fmax), faster(c.fmax));
    } else {
      std::printf("  damping model: Kelvin-Voigt (the paper's beta K at every frequency)\n");
    }
    // Memory before the stepper allocates: refused, with the figures, when it would not fit.
    const auto memory = sem::estimate_box_memory(model.box.grid().n_nodes(),
                                                 static_cast<std::size_t>(std::ceil(dur / dt)) + 1, gc.receivers.size(),
                                                 gc.steps.damping_tau_s > 0, !gc.steps.fine_element.empty());
    std::printf("%s\n", sem::format_memory_estimate(memory).c_str());
    sem::require_memory(memory, "--fmax-hz", "a lower --fmax-hz, smaller margins or fewer receivers");
    for (const auto& w : warnings) std::printf("warning: %s\n", w.c_str());
    gc.snapshot_every = c.snapshot_every >= 0 ? c.snapshot_every : std::max(1, int(std::lround(0.02 / dt)));
    std::fflush(stdout);
    auto res = sem::run_ground(model, loads, gc, std::cout, &dir);
    // receivers.csv in the force file's time, decimated to output_dt by block means (centred in each block).
    Table full = res.recorder.table();
    const auto k = c.output_dt > 0 ? std::max<std::size_t>(1, std::size_t(std::lround(c.output_dt / res.dt_s))) : 1;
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
    for (double& t : table.data[0]) t += t0;
    write_csv(dir.file("receivers.csv"), table);
    {
      std::ofstream f(dir.file("resolution.txt"));
      for (const auto& l : resolution) f << l << "\n";
      for (const auto& w : warnings) f << "warning: " << w << "\n";
    }
    {
      // A per-axle file ran with the track width it was split over (written out, as every default is).
      GroundCase resolved = c;
      if (!forces.per_wheel) resolved.track = forces.track_width_m;
      std::ofstream f(dir.file("case.toml"));
      f << "# ground_response " << ROADVIB_VERSION << ": resolved options of this run\n"
        << "# loads: " << wheels << "\n"
        << resolved_case_toml("ground_response", "ground", ground_schema, resolved);
    }
    nlohmann::json j;
    j["representative_data"] = true;
    j["load"] = sem::to_string(load_part);
    j["wheel_columns"] = forces.per_wheel;  // false: per-axle columns, two wheels per axle at -+track/2
    j["track_width_m"] = forces.per_wheel ? nlohmann::json(nullptr) : nlohmann::json(forces.track_width_m);
    j["wheels"] = nlohmann::json::array();
    for (std::size_t w = 0; w < forces.n_wheels(); ++w) {
      nlohmann::json jw = {{"y_min_m", wheel_y[w].first}, {"y_max_m", wheel_y[w].second}};
      if (forces.per_wheel) jw["wheel"] = w + 1; else jw["axle"] = forces.wheels[w].axle;
      j["wheels"].push_back(jw);
    }
    j["t_begin_s"] = t0, j["duration_s"] = dur, j["dt_s"] = res.dt_s, j["stable_dt_s"] = res.stable_dt_s;
    j["road_substeps"] = res.substeps;
    j["damping_model"] = fc > 0 ? "band-limited" : "kelvin-voigt", j["damping_cutoff_hz"] = fc;
    j["elements"] = res.n_elements - res.n_void, j["nodes"] = res.n_nodes, j["dofs"] = res.n_dofs, j["steps"] = res.n_steps;
    j["setup_s"] = res.setup_s, j["stepping_s"] = res.stepping_s, j["peak_memory_mb"] = res.peak_rss_mb;
    j["fmax_hz"] = c.fmax, j["warnings"] = warnings, j["output_dt_s"] = double(k) * res.dt_s;
    std::ofstream(dir.file("run.json")) << j.dump(2) << "\n";
    dir.commit();
    std::printf("wrote %s (and %sresolution.txt, case.toml, run.json)\n", dir.final_path("receivers.csv").c_str(),
                gc.snapshot_every > 0 ? "surface.pvd, " : "");
}

}  // namespace roadvib::stages
