// The table of scalar keys of the whole-run case and the stage option each becomes. Keys left unset take
// the stage program's own default, which the resolved case then records (resolved_case.cpp).
#include <algorithm>

#include "run_case.hpp"

namespace roadvib::pipeline {

namespace {

using T = ValueType;
using S = Stage;

std::vector<Setting> make_settings() {
  return {
      {"", "roadvib_version", T::text, S::none, "", "version that wrote a resolved case (informative)"},
      {"", "speed_km_h", T::number, S::vehicle, "speed_kmh", "constant truck speed, km/h"},
      {"vehicle", "model", T::text, S::vehicle, "model", "truck_2d | quarter_car | truck_3axle_2d"},
      {"vehicle", "tyre", T::text, S::vehicle, "tyre", "tyre model: point | disc | cam"},
      {"vehicle", "x0_m", T::number, S::vehicle, "x0_m", "front axle position at t = 0, m"},
      {"vehicle", "duration_s", T::number, S::vehicle, "duration_s", "vehicle simulated time, s"},
      {"vehicle", "settle_s", T::number, S::vehicle, "settle_s", "time after the last axle leaves the obstacle, s"},
      {"vehicle", "dt_s", T::number, S::vehicle, "dt_s", "vehicle integration step, s"},
      {"vehicle", "output_dt_s", T::number, S::vehicle, "output_dt_s", "output step of the contact forces, s"},
      {"vehicle", "rho_inf", T::number, S::vehicle, "rho_inf", "generalized-alpha spectral radius"},
      {"vehicle", "contact_length_m", T::number, S::vehicle, "contact_length_m", "tyre contact length (cam model), m"},
      {"vehicle", "cam_exponent", T::number, S::vehicle, "cam_exponent", "elliptical cam exponent"},
      {"vehicle", "cam_ls_m", T::number, S::vehicle, "cam_ls_m", "tandem cam spacing, m"},
      {"vehicle", "patch_length_m", T::number, S::ground, "patch_length_m", "tyre pressure patch along x per wheel, m"},
      {"vehicle", "patch_width_m", T::number, S::ground, "patch_width_m", "tyre pressure patch along y per wheel, m"},
      {"vehicle", "track_width_m", T::number, S::ground, "track_width_m", "wheel centre to wheel centre, m"},
      {"vehicle", "contact_forces_csv", T::text, S::none, "",
       "re-run from this contact_forces.csv instead of running the vehicle step"},
      {"obstacle", "type", T::text, S::vehicle, "obstacle", "trapezoid | half-sine | cosine | flat | step | pothole | csv"},
      {"obstacle", "height_m", T::number, S::vehicle, "height_m", "obstacle height, m"},
      {"obstacle", "length_m", T::number, S::vehicle, "length_m", "obstacle length, m"},
      {"obstacle", "ramp_up_m", T::number, S::vehicle, "ramp_up_m", "trapezoid rising ramp, m"},
      {"obstacle", "flat_m", T::number, S::vehicle, "flat_m", "trapezoid flat top, m"},
      {"obstacle", "ramp_down_m", T::number, S::vehicle, "ramp_down_m", "trapezoid falling ramp, m"},
      {"obstacle", "x_start_m", T::number, S::vehicle, "x_start_m", "where the obstacle starts, m"},
      {"obstacle", "profile_csv", T::text, S::vehicle, "profile_csv", "obstacle csv: file with columns x_m,z_m"},
      {"obstacle", "roughness_class", T::text, S::vehicle, "roughness_class", "ISO 8608 class A..H added"},
      {"obstacle", "roughness_seed", T::number, S::vehicle, "roughness_seed", "seed of the roughness phases"},
      {"obstacle", "roughness_n_min_cycle_m", T::number, S::vehicle, "roughness_n_min_cycle_m", "cycle/m"},
      {"obstacle", "roughness_n_max_cycle_m", T::number, S::vehicle, "roughness_n_max_cycle_m", "cycle/m"},
      {"road", "width_m", T::number, S::ground, "road_width_m", "road width, m"},
      {"road", "axis_y_m", T::number, S::ground, "road_axis_y_m", "y of the road axis (truck's axis y = 0), m"},
      {"soil", "eta_frequency_hz", T::number, S::ground, "eta_frequency_hz", "beta = eta / (2 pi f) at this f, Hz"},
      {"ground", "fmax_hz", T::number, S::ground, "fmax_hz", "resolution target, Hz"},
      {"ground", "duration_s", T::number, S::ground, "duration_s", "ground run length, s (0: automatic)"},
      {"ground", "t_start_s", T::number, S::ground, "t_start_s", "start in the force file's time, s (0: automatic)"},
      {"ground", "lead_m", T::number, S::ground, "lead_m", "front axle before the obstacle at the start, m"},
      {"ground", "load", T::text, S::ground, "load", "total | dynamic"},
      {"ground", "ramp_s", T::number, S::ground, "ramp_s", "switch-on of the loads, s"},
      {"ground", "viscous_springs", T::boolean, S::ground, "viscous_springs", "viscous-spring boundary"},
      {"ground", "x_shift_m", T::number, S::ground, "x_shift_m", "box x = force-file x + x_shift_m"},
      {"ground", "order", T::integer, S::ground, "order", "spectral-element order"},
      {"ground", "points_per_wavelength", T::number, S::ground, "points_per_wavelength", "GLL intervals per wavelength"},
      {"ground", "size_m", T::number, S::ground, "size_m", "element edge in x and y, m (0: from fmax_hz)"},
      {"ground", "dt_s", T::number, S::ground, "dt_s", "ground time step, s (0: 0.9 of the stable step)"},
      {"ground", "margin_m", T::number, S::ground, "margin_m", "box margin around the load path in x, m"},
      {"ground", "y_margin_m", T::number, S::ground, "y_margin_m", "box margin beyond the last receiver, m"},
      {"ground", "depth_m", T::number, S::ground, "depth_m", "box depth, m"},
      {"ground", "output_dt_s", T::number, S::ground, "output_dt_s", "sampling of receivers.csv, s"},
      {"receivers", "x_m", T::number, S::ground, "receiver_x_m", "x of the receiver line (0: the obstacle), m"},
      {"post", "highpass_hz", T::number, S::post, "highpass_hz", "high-pass corner, Hz (0: none)"},
      {"post", "highpass_order", T::integer, S::post, "highpass_order", "high-pass order of each pass"},
      {"post", "lowpass_hz", T::number, S::post, "lowpass_hz", "low-pass corner, Hz (0: none)"},
      {"post", "lowpass_order", T::integer, S::post, "lowpass_order", "low-pass order of each pass"},
      {"post", "pad_pow2", T::boolean, S::post, "pad_pow2", "zero-pad the spectra to a power of two"},
      {"output", "dir", T::text, S::none, "", "output directory"},
      {"output", "snapshot_every", T::integer, S::ground, "snapshot_every", "surface VTU every N steps (-1: 0.02 s)"},
  };
}

}  // namespace

const std::vector<Setting>& settings() {
  static const std::vector<Setting> s = make_settings();
  return s;
}

const Setting* find_setting(const std::string& id) {
  const auto& s = settings();
  auto it = std::find_if(s.begin(), s.end(), [&](const Setting& x) { return x.id() == id; });
  return it == s.end() ? nullptr : &*it;
}

}  // namespace roadvib::pipeline
