// The vehicle stage: schema, case checks and run (static equilibrium, linearisation, time integration).
#include "vehicle_stage.hpp"

#include <cstdio>
#include <fmt/format.h>
#include <fstream>

#include "model_list.hpp"
#include "registry.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/common/estimate.hpp"
#include "roadvib/common/output_dir.hpp"
#include "roadvib/vehicle/vehicle_outputs.hpp"
#include "roadvib/vehicle/wheel_layout.hpp"

namespace roadvib::stages {

void vehicle_schema(Schema& s, VehicleStageCase& c) {
  auto& vc = c.vehicle;
  s.add_path("out", c.out, "output directory", "-");
  s.add("model", vc.model, "vehicle model (" + model_names_text() + "; truck_over_bump --list-models describes them)");
  s.add("tyre", vc.tyre, "tyre model: point (point follower), disc (rolling rigid disc), cam (tandem elliptical cams)");
  s.add("speed_kmh", vc.speed_kmh, "constant forward speed, km/h", "speed_km_h");
  s.add("x0_m", vc.x0_m, "front axle position at t = 0, m (default: the model's x0_m)");
  s.add("obstacle", vc.road.kind, "obstacle: trapezoid | half-sine | cosine | flat | step | pothole | csv", "obstacle.type");
  s.add("height_m", vc.road.height_m, "obstacle height (pothole: depth), m", "obstacle.height_m");
  s.add("length_m", vc.road.length_m, "obstacle length, m", "obstacle.length_m");
  s.add("ramp_up_m", vc.road.ramp_up_m, "trapezoid: rising ramp length, m (give all three or none)", "obstacle.ramp_up_m");
  s.add("flat_m", vc.road.flat_m, "trapezoid: flat top length, m", "obstacle.flat_m");
  s.add("ramp_down_m", vc.road.ramp_down_m, "trapezoid: falling ramp length, m", "obstacle.ramp_down_m");
  s.add("x_start_m", vc.road.x_start_m, "where the obstacle starts, m", "obstacle.x_start_m");
  s.add_path("profile_csv", vc.road.csv_path,
        "obstacle csv: file with columns x_m,z_m (every wheel) or x_m,z_left_m,z_right_m (wheels with y > 0, y < 0)",
        "obstacle.profile_csv");
  s.add("obstacle_y_from_m", vc.road.y_from_m,
        "lateral extent of the obstacle, from (vehicle frame, y to the left, 0 on the centre line): a wheel whose "
        "centre has y in [from, to] gets the obstacle, any other a flat road, m (default: the whole width)",
        "obstacle.y_from_m");
  s.add("obstacle_y_to_m", vc.road.y_to_m, "lateral extent of the obstacle, to, m (default: the whole width)",
        "obstacle.y_to_m");
  s.add("roughness_class", c.roughness_class, "add ISO 8608 roughness of class A..H (class means) to the obstacle",
        "obstacle.roughness_class");
  s.add("roughness_seed", c.roughness_seed, "seed of the roughness phases (default 1)", "obstacle.roughness_seed");
  s.add("roughness_n_min_cycle_m", c.roughness.n_min_cycle_m, "lowest spatial frequency of the roughness, cycle/m",
        "obstacle.roughness_n_min_cycle_m");
  s.add("roughness_n_max_cycle_m", c.roughness.n_max_cycle_m, "highest spatial frequency of the roughness, cycle/m",
        "obstacle.roughness_n_max_cycle_m");
  s.add("roughness_tracks", c.roughness_tracks,
        "roughness tracks: auto (one for planar models, two for 3D), one (the same under every wheel) or two "
        "(left and right tracks, isotropic coherence)",
        "obstacle.roughness_tracks");
  s.add("duration_s", vc.duration_s, "simulated time, s (default: until the last axle is settle_s past the obstacle)");
  s.add("settle_s", vc.settle_s, "time after the last axle leaves the obstacle, s");
  s.add("dt_s", vc.dt_s, "integration step, s");
  s.add("output_dt_s", vc.output_dt_s, "output step of the force history, s (a multiple of dt_s)");
  s.add("rho_inf", vc.rho_inf, "generalized-alpha spectral radius (1 = trapezoidal, no numerical damping)");
  s.add("contact_length_m", vc.contact_length_m, "tyre contact patch length, m (representative)");
  s.add("cam_exponent", vc.cam_exponent, "elliptical cam exponent c_e (Schmeitz: 1.8)");
  s.add("cam_ls_m", vc.cam_ls_m, "tandem cam spacing, m (default 0.8 x contact length)");
  s.add("track_width_m", vc.track_width_m,
        "planar models: wheel centre to wheel centre, m (default 2; representative); each tyre of a planar model "
        "stands for two wheels at -+track/2. A 3D model's wheels have their own y: giving it is an error",
        "vehicle.track_width_m");
  s.add_table("parameters", "--param", vc.parameters, "set a model parameter");
}

std::string model_parameter_list(const std::string& model) {
  std::string out;
  for (const auto& p : models::make_model(model)->parameter_info())
    out += fmt::format("{:<22} {:>12g} {:<10} {:<15} {}\n", std::string(p.name), p.default_value, std::string(p.unit),
                       std::string(p.status), std::string(p.description));
  return out;
}

namespace {

/// The vehicle case of `c` with its roughness options applied (InputError naming the option).
vehicle::VehicleCase with_roughness(const VehicleStageCase& c, const vehicle::MultibodyModel& model) {
  vehicle::VehicleCase vc = c.vehicle;
  require(!c.out.empty(), "--out", "an output directory is required");
  if (!vc.road.csv_path.empty() && vc.road.kind != "csv")
    throw InputError("--profile-csv",
                     "a profile file is read only with --obstacle csv (the obstacle is '" + vc.road.kind +
                         "'): give --obstacle csv, or drop the file");
  if (!c.roughness_class.empty()) {
    road::RoughnessSpec rs = c.roughness;
    if (c.roughness_class.size() != 1) throw InputError("--roughness-class", "expected one letter A..H");
    rs.iso_class = c.roughness_class[0];
    if (c.roughness_seed) rs.seed = static_cast<std::uint64_t>(*c.roughness_seed);
    // "auto": one track under every wheel for a planar model, two coherent tracks for a 3D model.
    const bool three_d = !vehicle::wheel_layout(model, std::nullopt).planar;
    try {
      rs.tracks = road::roughness_tracks_from(c.roughness_tracks, three_d);
    } catch (const InputError& e) {
      // The road layer names its field; the user wrote the option.
      throw InputError("--roughness-tracks", message_of(e));
    }
    vc.road.roughness = rs;
  }
  return vc;
}

}  // namespace

void check_vehicle_case(const VehicleStageCase& c, const vehicle::ItemOrigin& origin) {
  auto model = models::make_model(c.vehicle.model);
  (void)vehicle::prepare_vehicle(*model, with_roughness(c, *model), origin);
}

void run_vehicle_stage(const VehicleStageCase& c, const vehicle::ItemOrigin& origin) {
  auto model = models::make_model(c.vehicle.model);
  const vehicle::VehicleCase vc = with_roughness(c, *model);
  // The generated model with the case applied and checked: nothing is written before this.
  auto prepared = vehicle::prepare_vehicle(*model, vc, origin);
  // What the run will take, before it allocates: refused when it would not fit.
  const Estimate estimate = vehicle::estimate_vehicle_run(*prepared.system, prepared.run);
  std::printf("%s\n", format_estimate(estimate).c_str());
  std::fflush(stdout);
  require_memory(estimate, "--output-dt-s", "a larger --output-dt-s or a shorter --duration-s");
  auto result = vehicle::run_vehicle(*prepared.system, prepared.run);
  auto lin = vehicle::linearise(*prepared.system, prepared.run.t0_s, result.q_static);

  OutputDir out(c.out);
  if (vc.road.kind == "csv") out.keep(vc.road.csv_path, "--profile-csv");
  vehicle::VehicleReport rep{*model, vc, prepared, result, lin, &estimate};
  vehicle::write_vehicle_outputs(out, rep);
  std::ofstream(out.file("resolved_case.toml"))
      << "# roadvib " << ROADVIB_VERSION << " truck_over_bump: the resolved case (every default filled in)\n"
      << resolved_case_toml("truck_over_bump", "vehicle", vehicle_schema, c);
  out.commit();
  std::printf("%s", vehicle::vehicle_summary_text(rep).c_str());
  std::printf("wrote %s (+ body_motion.csv, parameters.csv, modes.csv, vehicle_summary.json, resolved_case.toml, "
              "contact_forces.png)\n", out.final_path("contact_forces.csv").c_str());
  std::fflush(stdout);
}

}  // namespace roadvib::stages
