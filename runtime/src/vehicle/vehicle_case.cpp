// prepare_vehicle: parameter overrides and their validation, the road profile, tyre models per axle,
// and the default run window (start on flat road, end when the last axle has settled past the obstacle).
#include "roadvib/vehicle/vehicle_case.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "roadvib/common/error.hpp"
#include "roadvib/road/road_tracks.hpp"
#include "roadvib/vehicle/wheel_layout.hpp"

namespace roadvib::vehicle {

/// The longest stretch of road a vehicle run covers (the tyres tabulate it at millimetre steps).
constexpr double kMaxRoadStretch_m = 20e3;

namespace {

bool unit_is(std::string_view u, std::initializer_list<std::string_view> any) {
  for (auto a : any)
    if (u == a) return true;
  return false;
}

// Physical sign rules by unit: masses and inertias > 0, stiffnesses and dampings >= 0.
void check_parameter(const ParameterInfo& info, double v, const std::string& where) {
  auto fail = [&](const std::string& what) {
    throw InputError("parameter " + std::string(info.name), fmt::format("{} (got {:g} {}){}", what, v, info.unit, where));
  };
  if (!std::isfinite(v)) fail("must be a finite number");
  if (unit_is(info.unit, {"kg", "kg m^2", "kg*m^2", "kg m2", "kg.m^2"}) && !(v > 0)) fail("a mass or inertia must be > 0");
  if (unit_is(info.unit, {"N/m", "N s/m", "N*s/m", "N.s/m", "N m/rad", "N m s/rad"}) && v < 0)
    fail("a stiffness or damping must be >= 0");
}

double param(const MultibodyModel& m, const char* name) {
  int i = m.parameter_index(name);
  if (i < 0) throw InputError("--model", fmt::format("model '{}' has no parameter '{}'", m.name(), name));
  return m.parameters()[i];
}

// The road and tyre layers name their own fields ("csv_path", "cam_c"); the user wrote the vehicle step's
// options. Their errors are re-thrown under the option's name (file-and-line errors of a profile CSV keep
// the column they name).
[[noreturn]] void rethrow_as_option(const InputError& e) {
  static const std::pair<const char*, const char*> options[] = {
      {"kind", "--obstacle"},           {"csv_path", "--profile-csv"},    {"iso_class", "--roughness-class"},
      {"cam_c", "--cam-exponent"},      {"cam_ls_m", "--cam-ls-m"},       {"contact_length_m", "--contact-length-m"},
      {"height_m", "--height-m"},       {"depth_m", "--height-m"},        {"length_m", "--length-m"},
      {"x_start_m", "--x-start-m"},     {"ramp_up_m", "--ramp-up-m"},     {"flat_m", "--flat-m"},
      {"ramp_down_m", "--ramp-down-m"}, {"y_from_m", "--obstacle-y-from-m"}, {"y_to_m", "--obstacle-y-to-m"},
      {"n_min_cycle_m", "--roughness-n-min-cycle-m"}, {"n_max_cycle_m", "--roughness-n-max-cycle-m"},
      {"roughness_tracks", "--roughness-tracks"}, {"tyre", "--tyre"}};
  if (e.file().empty())
    for (const auto& [field, option] : options)
      if (e.item() == field) {
        // what() is "ITEM: MESSAGE" without a file.
        const std::string what = e.what();
        throw InputError(option, what.substr(e.item().size() + 2));
      }
  throw e;
}

PreparedVehicle prepare_checked(MultibodyModel& model, const VehicleCase& c, const ItemOrigin& origin);

}  // namespace

PreparedVehicle prepare_vehicle(MultibodyModel& model, const VehicleCase& c, const ItemOrigin& origin) {
  try {
    return prepare_checked(model, c, origin);
  } catch (const InputError& e) {
    rethrow_as_option(e);
  }
}

namespace {

PreparedVehicle prepare_checked(MultibodyModel& model, const VehicleCase& c, const ItemOrigin& origin) {
  auto where = [&](const std::string& item) {
    auto it = origin.find(item);
    return it == origin.end() ? std::string() : " at " + it->second;
  };
  PreparedVehicle pv;
  auto info = model.parameter_info();
  auto values = model.parameters();
  for (const auto& [name, v] : c.parameters) {
    int i = model.parameter_index(name);
    if (i < 0) {
      std::string known;
      for (const auto& p : info) known += (known.empty() ? "" : ", ") + std::string(p.name);
      throw InputError("parameter " + name, fmt::format("unknown parameter of model '{}'{} (known: {})", model.name(),
                                                        where("parameters." + name), known));
    }
    values[i] = v;
  }
  if (!(c.speed_kmh > 0) || !std::isfinite(c.speed_kmh))
    throw InputError("--speed-kmh", fmt::format("speed must be > 0 km/h, got {:g}", c.speed_kmh));
  if (int i = model.parameter_index("speed_m_s"); i >= 0) values[i] = c.speed_kmh / 3.6;
  if (c.x0_m) {
    int i = model.parameter_index("x0_m");
    if (i < 0) throw InputError("--x0-m", fmt::format("model '{}' has no parameter x0_m", model.name()));
    values[i] = *c.x0_m;
  }
  for (std::size_t i = 0; i < info.size(); ++i) {
    check_parameter(info[i], values[i], where("parameters." + std::string(info[i].name)));
    // The speed always comes from the case (speed_kmh), x0_m when the case gives it: neither is the model's default.
    const bool set_by_case = info[i].name == "speed_m_s" || (info[i].name == "x0_m" && c.x0_m);
    if (info[i].status == "representative" && !set_by_case && !c.parameters.count(std::string(info[i].name)))
      pv.representative.emplace_back(info[i].name);
  }
  if (!(c.settle_s >= 0))
    throw InputError("--settle-s", fmt::format("must not be negative (the time after the last axle leaves the "
                                               "obstacle), got {:g} s{}", c.settle_s, where("settle_s")));
  if (!(c.dt_s > 0)) throw InputError("--dt-s", fmt::format("must be > 0, got {:g}", c.dt_s));
  if (!(c.contact_length_m > 0)) throw InputError("--contact-length-m", "must be > 0");
  if (c.tyre != "point" && c.tyre != "disc" && c.tyre != "cam")
    throw InputError("--tyre", "expected point, disc or cam, got '" + c.tyre + "'");

  // Wheels and axles from the wheel-centre points at the design configuration.
  pv.run.wheels = wheel_layout(model, c.track_width_m);
  const WheelLayout& wl = pv.run.wheels;
  const std::vector<double>& x_axle = wl.tyre_x_m;
  // The lateral distance between the left and right wheel tracks (two roughness tracks): the front axle's.
  double y_hi = -1e300, y_lo = 1e300;
  for (const auto& w : wl.wheels)
    if (w.axle == 0) y_hi = std::max(y_hi, w.y_m), y_lo = std::min(y_lo, w.y_m);
  const double spacing = y_hi - y_lo;

  // The road without roughness first: the extent of its obstacles sets the run window, which sets the
  // stretch over which the roughness (if any) is tabulated.
  road::ProfileSpec spec = c.road;
  spec.roughness.reset();
  const road::Road base = road::make_road(spec, spacing);
  const double v = c.speed_kmh / 3.6;
  double ob_begin = 1e300, ob_end = -1e300;
  for (const auto& p : base.profiles()) {
    // An exact step has x_begin = x_end but a kink.
    if (!(p->x_end_m() > p->x_begin_m() || !p->kinks_m().empty())) continue;
    ob_begin = std::min(ob_begin, p->x_begin_m());
    ob_end = std::max(ob_end, p->x_end_m());
  }
  const bool obstacle = ob_end >= ob_begin;
  const double x_front = *std::max_element(x_axle.begin(), x_axle.end());
  const double x_rear = *std::min_element(x_axle.begin(), x_axle.end());
  const double R0 = model.parameter_index("R0_m") >= 0 ? param(model, "R0_m") : 0.5;
  if (obstacle && c.road.kind != "csv" && x_front + R0 >= ob_begin)
    throw InputError(c.x0_m ? "--x0-m" : "parameter x0_m",
                     fmt::format("the vehicle must start on flat road: front axle at {:g} m, obstacle starts at {:g} m",
                                 x_front, ob_begin));
  const double x_last = obstacle ? ob_end : x_front;
  pv.run.duration_s = c.duration_s ? *c.duration_s : std::max(0.5, (x_last - x_rear) / v + c.settle_s);
  if (!(pv.run.duration_s > 0)) throw InputError("--duration-s", "must be > 0");
  pv.run.output_dt_s = c.output_dt_s;
  pv.run.integrator.dt_s = c.dt_s;
  pv.run.integrator.rho_inf = c.rho_inf;
  pv.run.progress = c.progress;

  // The road under each tyre, over the stretch the wheels travel.
  const double x_min = x_rear - 2 * R0 - 1.0, x_max = x_front + v * pv.run.duration_s + 2 * R0 + 1.0;
  // The tyres tabulate the road over this stretch at millimetre steps: a stretch of thousands of kilometres
  // (a profile point at 1e9 m, a duration of years) would not fit, so it is refused before any table.
  if (x_max - x_min > kMaxRoadStretch_m) {
    const bool from_duration = c.duration_s.has_value();
    throw InputError(from_duration ? "--duration-s" : (c.road.kind == "csv" ? "--profile-csv" : "--length-m"),
                     fmt::format("the wheels would travel {:.4g} m of road ({:g} s at {:g} km/h{}), more than the {:g} km "
                                 "the tyre models tabulate: {}",
                                 x_max - x_min, pv.run.duration_s, c.speed_kmh,
                                 from_duration ? "" : fmt::format(", to the obstacle's end at x = {:g} m", x_last),
                                 kMaxRoadStretch_m / 1e3,
                                 from_duration ? "give a shorter --duration-s" : "give a shorter road profile"));
  }
  if (c.road.roughness) {
    spec.roughness = c.road.roughness;
    spec.roughness->table_x_min_m = x_min;
    spec.roughness->table_x_max_m = x_max;
    pv.road = road::make_road(spec, spacing);
  } else {
    pv.road = base;
  }
  if (wl.planar) {
    // A planar tyre stands for a left and a right wheel: both must see the same road, and every tyre sees it.
    const double ys[2] = {0.5 * wl.track_width_m, -0.5 * wl.track_width_m};
    if (!pv.road.same_under_all(ys)) {
      const char* item = c.road.y_from_m || c.road.y_to_m ? "--obstacle-y-from-m"
                         : c.road.roughness && c.road.roughness->tracks == road::RoughnessTracks::two
                             ? "--roughness-tracks"
                             : "--profile-csv";
      throw InputError(item, fmt::format("model '{}' is planar (each tyre stands for the wheels at y = -+{:g} m), but the "
                                         "road differs between them ({}): use a 3D model, or a road that is the same "
                                         "under both wheel tracks",
                                         model.name(), 0.5 * wl.track_width_m, pv.road.describe()));
    }
    pv.tyre_profiles.assign(x_axle.size(), pv.road.under_wheel(ys[0]));
  } else {
    for (double y : wl.tyre_y_m) pv.tyre_profiles.push_back(pv.road.under_wheel(y));
  }
  auto make = [&](const ForceElementInfo& fe, int tyre_index) -> std::shared_ptr<const tyre::TyreModel> {
    const auto& profile = pv.tyre_profiles[static_cast<std::size_t>(tyre_index)];
    tyre::TyreParams tp;
    tp.k_N_m = fe.stiffness_param >= 0 ? values[fe.stiffness_param] : 0.0;
    tp.c_N_s_m = fe.damping_param >= 0 ? values[fe.damping_param] : 0.0;
    tp.R0_m = fe.length_param >= 0 ? values[fe.length_param] : R0;
    tp.contact_length_m = c.contact_length_m;
    tp.cam_c = c.cam_exponent;
    if (c.cam_ls_m) tp.cam_ls_m = *c.cam_ls_m;
    std::shared_ptr<const tyre::TyreModel> t = tyre::make_tyre(c.tyre, tp, profile, x_min, x_max);
    std::vector<std::string> ws = t->warnings();
    // The model's range against this run (speed, obstacle, steps), once per distinct message.
    const tyre::RunConditions rc{v, c.dt_s, c.output_dt_s, x_min, x_max};
    for (auto& m : tyre::validity_warnings(c.tyre, tp, *profile, rc)) ws.push_back(std::move(m));
    for (auto& w : ws)
      if (std::find(pv.warnings.begin(), pv.warnings.end(), w) == pv.warnings.end()) pv.warnings.push_back(w);
    return t;
  };
  pv.system = std::make_unique<VehicleSystem>(model, make);
  return pv;
}

}  // namespace

}  // namespace roadvib::vehicle
