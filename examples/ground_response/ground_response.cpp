// ground_response: the ground step of the paper's model (issue 5). The truck's tyre forces of the vehicle step
// (a contact_forces.csv of truck_over_bump) move as tyre pressures over a layered road on layered soil; the
// free-field response is recorded every metre from the wheel path's centre line.
//
// Sample run (quick: 25 Hz resolution; the paper's 50 Hz is --fmax-hz 50):
//   ./build/default/examples/truck_over_bump --out results/vehicle
//   ./build/default/examples/ground_response --forces results/vehicle/contact_forces.csv --fmax-hz 25 --out results/ground
//
// Model (runtime/sem): spectral elements of order 4 on a box (absorbing faces with viscous springs), the road
// strip standing on the soil with its layers inside the road's elements, explicit leapfrog. Frame: x along
// the road (x = 0 at the obstacle: box x = file x + --x-shift-m), y = 0 the truck's axis, receivers at
// (--receiver-x-m, -d, surface). Soil, road, patch and track data default to the representative values of
// shared/reference/validation-case.md (printed as such).
// Writes DIR/receivers.csv (issue-4 layout, names d0m, d1m, ...; t_s in the force file's time),
// DIR/surface.pvd + DIR/snapshots/*.vtu, DIR/resolution.txt, DIR/case.toml, DIR/run.json (figures).
#include <CLI/CLI.hpp>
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
#include "roadvib/common/options.hpp"
#include "roadvib/common/output_dir.hpp"
#include "roadvib/ground/layer_text.hpp"
#include "roadvib/sem/box_resolution.hpp"
#include "roadvib/sem/contact_forces.hpp"
#include "roadvib/sem/ground_run.hpp"

namespace {

using namespace roadvib;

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

struct Options {
  std::string forces, mesh, out, receivers = "0:24", load = "total";
  std::string soil = "1.5,130,260,1800,0.06;2.5,180,360,1850,0.06;inf,250,500,1900,0.04";
  std::string road = "0.15,5e9,0.35,2300;0.30,3e8,0.35,2100;0.40,1.5e8,0.35,2000";
  double duration = 0, fmax = 50, t_start = 0, lead_m = 6, ramp = 0.5, eta_f = 15, ppw = 6, size = 0, dt = 0;
  double receiver_x = 0, x_shift = 0, margin = 8, depth = 20, y_margin = 6;
  double patch_l = 0.20, patch_w = 0.25, track = 2.0, road_width = 7.0, road_axis = 1.75;
  double output_dt = 1e-3;
  int order = 4, snapshot_every = -1;
  bool springs = true, lts = true;
  std::string damping = "band-limited";
  double cutoff = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ground_response: the tyre forces of the vehicle step as moving pressures on a layered road over layered\n"
               "soil (spectral elements, explicit); writes the free-field response at receivers every metre."};
  Options o;
  std::string case_file;
  OptionSet opts(app);
  app.add_option("--case", case_file, "TOML case file (keys = option names in snake_case)");
  opts.add("forces", o.forces, "contact_forces.csv of the vehicle step (required)");
  opts.add("mesh", o.mesh, "output directory of mesh_ground (not read by the spectral-element model; see README)");
  opts.add("out", o.out, "output directory (required)");
  opts.add("receivers_m", o.receivers, "receiver distances from the wheel path's centre line, m: list \"0,8,16\" or range "
                                       "\"0:24\" (every metre)");
  opts.add("receiver_x_m", o.receiver_x, "x of the receiver line (x = 0: the obstacle), m");
  opts.add("duration_s", o.duration, "ground run length, s (0: until the rear axle is 3 m past the obstacle + 0.5 s)");
  opts.add("t_start_s", o.t_start, "start in the force file's time, s (0: when the front axle is lead_m before the obstacle)");
  opts.add("lead_m", o.lead_m, "distance of the front axle before the obstacle at the start, m");
  opts.add("fmax_hz", o.fmax, "highest frequency of interest (resolution target), Hz");
  opts.add("load", o.load, "total (static + dynamic, as in the paper) | dynamic");
  opts.add("ramp_s", o.ramp, "raised-cosine switch-on of the loads, s");
  opts.add("viscous_springs", o.springs, "springs of the viscous-spring boundary on the absorbing faces (sustained loads)");
  opts.add("damping_model", o.damping,
           "band-limited (beta K on the velocity low-passed at the cut-off: the paper's Kelvin-Voigt damping below it, a "
           "3x larger explicit step) | kelvin-voigt (the paper's beta K at every frequency)");
  opts.add("damping_cutoff_hz", o.cutoff, "cut-off of the band-limited damping, Hz (0: 8 x f_max)");
  opts.add("local_time_stepping", o.lts,
           "substeps for the road's stiff elements (Diaz and Grote 2009); off: the whole model at the asphalt's step");
  opts.add("soil", o.soil, "soil layers \"h,cs,cp,rho,eta;...;inf,cs,cp,rho,eta\" [m, m/s, m/s, kg/m^3, -] (representative)");
  opts.add("eta_frequency_hz", o.eta_f, "frequency at which beta = eta / (2 pi f) is set (paper eq. 3), Hz");
  opts.add("road", o.road, "road layers top first \"h,E,nu,rho;...\" [m, Pa, -, kg/m^3] (representative); \"\" for no road");
  opts.add("road_width_m", o.road_width, "road width, m (representative)");
  opts.add("road_axis_y_m", o.road_axis, "y of the road axis (the truck's axis is y = 0), m (representative)");
  opts.add("patch_length_m", o.patch_l, "tyre contact patch along x, per wheel, m (representative)");
  opts.add("patch_width_m", o.patch_w, "tyre contact patch along y, per wheel, m (representative)");
  opts.add("track_width_m", o.track, "wheel centre to wheel centre, m (representative)");
  opts.add("x_shift_m", o.x_shift, "box x = force-file x + x_shift_m (the box's x = 0 is the obstacle)");
  opts.add("order", o.order, "spectral-element order");
  opts.add("points_per_wavelength", o.ppw, "GLL intervals per shear wavelength at f_max");
  opts.add("size_m", o.size, "element edge in x and y, m (0: from the resolution target)");
  opts.add("dt_s", o.dt, "time step, s (0: 0.9 of the stable step)");
  opts.add("margin_m", o.margin, "box margin around the load path in x, m");
  opts.add("y_margin_m", o.y_margin, "box margin beyond the last receiver and the road edge, m");
  opts.add("depth_m", o.depth, "box depth, m");
  opts.add("output_dt_s", o.output_dt, "sampling of receivers.csv, s: block means of the steps in each interval (a "
                                       "boxcar anti-alias filter); 0: every step");
  opts.add("snapshot_every", o.snapshot_every, "surface VTU every N steps (-1: every 0.02 s; 0: none)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (!case_file.empty()) opts.apply_toml(case_file);
    require(!o.forces.empty(), "--forces", "a contact_forces.csv of the vehicle step is required");
    require(!o.out.empty(), "--out", "an output directory is required");
    require(o.mesh.empty(), "--mesh",
            "reading mesh_ground's tetrahedral mesh is not supported by the spectral-element ground model (it builds its "
            "own box from --soil, --road and the resolution target); leave --mesh out");
    require(o.output_dt >= 0, "--output-dt-s", "must not be negative");
    const auto load_part = sem::parse_load_part(o.load);
    auto forces = sem::read_contact_forces(o.forces);
    // Receivers.
    std::vector<double> dist;
    if (o.receivers.find(':') != std::string::npos) {
      const auto f = ground::split(o.receivers, ':', true);
      require(f.size() == 2, "--receivers-m", "a range reads FIRST:LAST (every metre)");
      for (double d = ground::number(f[0], "--receivers-m"); d <= ground::number(f[1], "--receivers-m") + 1e-9; d += 1)
        dist.push_back(d);
    } else {
      for (const auto& s : ground::split(o.receivers, ',', true)) dist.push_back(ground::number(s, "--receivers-m"));
    }
    require(!dist.empty(), "--receivers-m", "at least one receiver");
    for (double d : dist) require(d >= 0, "--receivers-m", "distances must not be negative");
    const double rmax = *std::max_element(dist.begin(), dist.end());
    // Time window in the force file's time.
    const auto& front = forces.axles.front();
    const auto& rear = forces.axles.back();
    const double t0 = o.t_start > 0 ? o.t_start : std::max(forces.t_s.front(), time_at(forces.t_s, front.x_m, -o.lead_m - o.x_shift));
    const double dur = o.duration > 0 ? o.duration : time_at(forces.t_s, rear.x_m, 3.0 - o.x_shift) + 0.5 - t0;
    require(dur > 0, "--duration-s", "the run would have no length");
    // Box around the load path and the receivers.
    double xlo = 1e300, xhi = -1e300;
    for (const auto& a : forces.axles)
      for (std::size_t i = 0; i < forces.t_s.size(); ++i)
        if (forces.t_s[i] >= t0 - 1e-9 && forces.t_s[i] <= t0 + dur + 1e-9)
          xlo = std::min(xlo, a.x_m[i] + o.x_shift), xhi = std::max(xhi, a.x_m[i] + o.x_shift);
    require(xlo <= xhi, "--forces", fmt::format("{}: no samples between t = {:g} and {:g} s", o.forces, t0, t0 + dur));
    sem::GroundModelSpec ms;
    ms.soil = ground::parse_soil_layers(o.soil, o.eta_f, "--soil");
    ms.road = ground::parse_road_layers(o.road, "--road");
    ms.road_width_m = o.road_width, ms.road_axis_y_m = o.road_axis;
    ms.x_min_m = std::min(xlo, o.receiver_x) - o.margin, ms.x_max_m = std::max(xhi, o.receiver_x) + o.margin;
    ms.y_min_m = -rmax - o.y_margin;
    ms.y_max_m = std::max(o.road_axis + 0.5 * o.road_width, 0.5 * o.track + o.patch_w) + o.y_margin;
    ms.depth_m = o.depth, ms.order = o.order, ms.fmax_hz = o.fmax, ms.points_per_wavelength = o.ppw, ms.size_m = o.size;
    ms.x_breaks_m = {o.receiver_x};
    auto model = sem::build_ground_model(ms);
    if (load_part == sem::LoadPart::total && o.springs)
      model.box.set_boundary_springs({0.5 * (xlo + xhi), 0.0, 0.0});
    sem::MovingLoadOptions lo;
    lo.patch_length_m = o.patch_l, lo.patch_width_m = o.patch_w, lo.track_width_m = o.track, lo.y_path_m = 0;
    lo.x_shift_m = o.x_shift, lo.load = load_part;
    if (!ms.road.empty()) lo.y_road_min_m = model.road_y_min_m, lo.y_road_max_m = model.road_y_max_m;
    const sem::MovingTyreLoads loads(model.box, forces, lo);
    sem::GroundRunCase gc;
    gc.t_begin_s = t0, gc.duration_s = dur, gc.ramp_s = o.ramp, gc.dt_s = o.dt;
    for (double d : dist) gc.receivers.push_back({fmt::format("d{:g}m", d), {o.receiver_x, -d, model.surface_z_m(-d)}});
    loads.validate(t0, t0 + dur);  // before the output directory exists
    for (const auto& [name, p] : gc.receivers) (void)sem::locate_receiver(model.box, name, p);
    OutputDir dir(o.out);
    std::printf("ground_response: soil, road, tyre patch and track are the REPRESENTATIVE data of "
                "shared/reference/validation-case.md unless set (not measured)\n");
    std::printf("loads: %s force of %zu axles from %s, t = %.3f..%.3f s, load path x = %.2f..%.2f m; box x %.1f..%.1f, "
                "y %.1f..%.1f, depth %.1f m\n",
                sem::to_string(load_part), forces.n_axles(), o.forces.c_str(), t0, t0 + dur, xlo, xhi, ms.x_min_m, ms.x_max_m,
                ms.y_min_m, ms.y_max_m, ms.depth_m);
    // Resolution check before stepping.
    std::vector<std::string> warnings;
    gc.local_time_stepping = o.lts;
    require(o.damping == "band-limited" || o.damping == "kelvin-voigt", "--damping-model",
            "expected band-limited or kelvin-voigt, got '" + o.damping + "'");
    require(o.cutoff >= 0, "--damping-cutoff-hz", "must not be negative");
    const double fc = o.damping == "kelvin-voigt" ? 0.0 : (o.cutoff > 0 ? o.cutoff : 8 * o.fmax);
    require(fc == 0 || fc >= 2 * o.fmax, "--damping-cutoff-hz",
            fmt::format("{:g} Hz is too close to f_max = {:g} Hz (the damping would differ from the paper's inside the "
                        "band): use at least 2 f_max", fc, o.fmax));
    gc.damping_cutoff_hz = fc;
    gc.steps = sem::plan_ground_steps(model, o.dt, o.lts, fc);
    const double dt = gc.steps.dt_s;
    gc.dt_s = dt;
    const auto report = sem::box_resolution(model.box, o.fmax, o.eta_f, dt,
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
                  fc, lower(o.eta_f), faster(o.eta_f), o.eta_f, lower(o.fmax), faster(o.fmax));
    } else {
      std::printf("  damping model: Kelvin-Voigt (the paper's beta K at every frequency)\n");
    }
    for (const auto& w : warnings) std::printf("warning: %s\n", w.c_str());
    gc.snapshot_every = o.snapshot_every >= 0 ? o.snapshot_every : std::max(1, int(std::lround(0.02 / dt)));
    std::fflush(stdout);
    auto res = sem::run_ground(model, loads, gc, std::cout, &dir);
    // receivers.csv in the force file's time, decimated to output_dt by block means (centred in each block).
    Table full = res.recorder.table();
    const auto k = o.output_dt > 0 ? std::max<std::size_t>(1, std::size_t(std::lround(o.output_dt / res.dt_s))) : 1;
    Table table;
    for (std::size_t c = 0; c < full.columns.size(); ++c) {
      std::vector<double> col;
      for (std::size_t i = 0; i + k <= full.data[c].size(); i += k) {
        double m = 0;
        for (std::size_t j = 0; j < k; ++j) m += full.data[c][i + j];
        col.push_back(m / double(k));
      }
      table.add_column(full.columns[c], col);
    }
    for (double& t : table.data[0]) t += t0;
    write_csv(dir.file("receivers.csv"), table);
    {
      std::ofstream f(dir.file("resolution.txt"));
      for (const auto& l : resolution) f << l << "\n";
      for (const auto& w : warnings) f << "warning: " << w << "\n";
    }
    {
      std::ofstream f(dir.file("case.toml"));
      f << "# ground_response " << ROADVIB_VERSION << ": resolved options of this run\n" << opts.to_toml();
    }
    nlohmann::json j;
    j["representative_data"] = true;
    j["load"] = sem::to_string(load_part);
    j["t_begin_s"] = t0, j["duration_s"] = dur, j["dt_s"] = res.dt_s, j["stable_dt_s"] = res.stable_dt_s;
    j["road_substeps"] = res.substeps;
    j["damping_model"] = fc > 0 ? "band-limited" : "kelvin-voigt", j["damping_cutoff_hz"] = fc;
    j["elements"] = res.n_elements - res.n_void, j["nodes"] = res.n_nodes, j["dofs"] = res.n_dofs, j["steps"] = res.n_steps;
    j["setup_s"] = res.setup_s, j["stepping_s"] = res.stepping_s, j["peak_memory_mb"] = res.peak_rss_mb;
    j["fmax_hz"] = o.fmax, j["warnings"] = warnings, j["output_dt_s"] = double(k) * res.dt_s;
    std::ofstream(dir.file("run.json")) << j.dump(2) << "\n";
    dir.commit();
    std::printf("wrote %s (and surface.pvd, resolution.txt, case.toml, run.json)\n", dir.final_path("receivers.csv").c_str());
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "ground_response: input error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ground_response: error: %s\n", e.what());
    return 1;
  }
}
