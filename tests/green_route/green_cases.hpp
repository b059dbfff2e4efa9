// Shared pieces of the Green's-function route's tests: a synthetic two-axle contact_forces.csv (constant
// speed, each axle ringing at 3 and 7 Hz after it crosses x = 0, as after a bump), a small ground case
// resolved to 8 Hz, and the comparison of two receivers.csv in the resolved band (zero-phase Butterworth
// low-pass at 0.8 f_max: relative L2 of vx, vy, vz and the PPV of vz).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "ground_stage.hpp"
#include "roadvib/common/csv.hpp"
#include "roadvib/post/butterworth.hpp"

namespace roadvib::test {

namespace fs = std::filesystem;

inline fs::path green_work_dir() {
  static const fs::path d = fs::temp_directory_path() / ("roadvib_green_route_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

/// The front axle's x and axle a's dynamic force at time t (see write_two_axle_forces).
struct TwoAxleVehicle {
  double v_m_s, x_front0_m;
  double x(int a, double t) const { return x_front0_m - 4.0 * a + v_m_s * t; }
  double dynamic(int a, double t) const {
    const double xa = x(a, t);
    if (v_m_s <= 0 || xa <= 0) return 0;
    const double s = xa / v_m_s;  // time since the axle crossed x = 0
    return (a ? 20e3 : 12e3) * std::exp(-4 * s) * (std::sin(2 * M_PI * 3 * s) + 0.4 * std::sin(2 * M_PI * 7 * s));
  }
  static constexpr double kStatic[2] = {50e3, 80e3};
};

/// Two axles 4 m apart (static 50 and 80 kN), front axle at x = -12 m + v t, sampled every ms over
/// `length_s`; each axle's dynamic force rings after it crosses x = 0 (none while v = 0: a standing load
/// switched on by the ground stage's ramp).
inline fs::path write_two_axle_forces(const std::string& name, double v_m_s, double length_s, double x_front0_m = -12) {
  const fs::path p = green_work_dir() / name;
  std::ofstream f(p);
  f << "t_s,x_axle1_m,F_static_axle1_N,F_dynamic_axle1_N,F_axle1_N,x_axle2_m,F_static_axle2_N,F_dynamic_axle2_N,F_axle2_N\n";
  const TwoAxleVehicle veh{v_m_s, x_front0_m};
  for (int i = 0; i * 1e-3 <= length_s + 1e-12; ++i) {
    const double t = 1e-3 * i;
    f << fmt::format("{:.17g}", t);
    for (int a = 0; a < 2; ++a) {
      const double dyn = veh.dynamic(a, t), stat = TwoAxleVehicle::kStatic[a];
      f << fmt::format(",{:.17g},{:.17g},{:.17g},{:.17g}", veh.x(a, t), stat, dyn, stat + dyn);
    }
    f << "\n";
  }
  return p;
}

/// The same vehicle as a per-wheel file: each axle's wheels at y = -1 and 1 m (track 2 m), each with half
/// the axle's force, the wheels at y = 1 m times `right_scale` (1: the planar vehicle of the per-axle file).
inline fs::path write_two_axle_wheel_forces(const std::string& name, double v_m_s, double length_s, double right_scale = 1) {
  const fs::path p = green_work_dir() / name;
  std::ofstream f(p);
  f << "t_s";
  for (int w = 1; w <= 4; ++w)
    f << fmt::format(",x_wheel{0}_m,y_wheel{0}_m,F_static_wheel{0}_N,F_dynamic_wheel{0}_N,F_wheel{0}_N", w);
  f << "\n";
  const TwoAxleVehicle veh{v_m_s, -12};
  for (int i = 0; i * 1e-3 <= length_s + 1e-12; ++i) {
    const double t = 1e-3 * i;
    f << fmt::format("{:.17g}", t);
    for (int a = 0; a < 2; ++a)
      for (const double y : {-1.0, 1.0}) {
        const double k = 0.5 * (y > 0 ? right_scale : 1.0);
        const double dyn = k * veh.dynamic(a, t), stat = k * TwoAxleVehicle::kStatic[a];
        f << fmt::format(",{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", veh.x(a, t), y, stat, dyn, stat + dyn);
      }
    f << "\n";
  }
  return p;
}

/// The validation case's soil and road, resolved to 8 Hz with 12 points per wavelength at order 4, a sponge
/// layer of 3 shear wavelengths, receivers at 2, 8 and 16 m, its own cache folder.
inline stages::GroundCase small_green_case(const fs::path& forces, const std::string& out, bool road) {
  stages::GroundCase c;
  c.forces = forces.string();
  c.out = (green_work_dir() / out).string();
  c.receivers = "2,8,16";
  if (!road) c.road.clear();
  c.fmax = 8, c.ppw = 12, c.depth = 16, c.margin = 6, c.y_margin = 4, c.absorbing_layer = "48";
  c.absorbing_kind = "sponge", c.order = 4;
  c.snapshot_every = 0;
  c.green_cache = (green_work_dir() / "cache").string();
  return c;
}

inline Table run_stage(stages::GroundCase c, const std::string& method) {
  c.method = method;
  c.out += "_" + method;
  stages::run_ground_stage(c);
  return read_csv(fs::path(c.out) / "receivers.csv");
}

inline const std::vector<double>& column(const Table& t, const std::string& name) { return t.data[t.column(name)]; }

/// The zero-phase low-pass of a record that starts at rest: zeros go before it (the state before the run),
/// so that the filter's start-up does not mirror the first arrivals' onset.
inline std::vector<double> low_passed(const std::vector<double>& v, double dt, double fc) {
  const auto sos = post::butterworth(post::FilterType::lowpass, 4, fc, 1 / dt);
  const auto lead = static_cast<std::size_t>(std::ceil(4 / (fc * dt)));
  std::vector<double> padded(lead, 0.0);
  padded.insert(padded.end(), v.begin(), v.end());
  const auto y = post::filtfilt(sos, padded, post::default_pad(sos, fc, 1 / dt));
  return {y.begin() + static_cast<long>(lead), y.end()};
}

/// b's series at times `t` (Catmull-Rom cubic between b's samples: the two routes' steps differ slightly,
/// since their boxes do); times outside b's range are dropped from both (returned: the kept range of t).
inline std::vector<double> resampled(const std::vector<double>& tb, const std::vector<double>& b, const std::vector<double>& t,
                                     std::size_t& first, std::size_t& last) {
  std::vector<double> out;
  first = t.size(), last = 0;
  const double h = tb[1] - tb[0];
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double u = (t[i] - tb[0]) / h;
    const auto k = static_cast<long>(std::floor(u));
    if (k < 1 || k + 2 >= static_cast<long>(tb.size())) continue;
    const double s = u - double(k);
    const double p0 = b[std::size_t(k - 1)], p1 = b[std::size_t(k)], p2 = b[std::size_t(k + 1)], p3 = b[std::size_t(k + 2)];
    out.push_back(p1 + 0.5 * s * (p2 - p0 + s * (2 * p0 - 5 * p1 + 4 * p2 - p3 + s * (3 * (p1 - p2) + p3 - p0))));
    first = std::min(first, i), last = i;
  }
  return out;
}

struct BandComparison {
  double l2 = 0;       ///< largest relative L2 of vx, vy, vz together over the receivers
  double l2_component[3] = {0, 0, 0};  ///< largest relative L2 of vx, vy, vz each
  double ppv_z = 0;    ///< largest |PPV_z(a) / PPV_z(b) - 1|
};

/// a against the reference b, every receiver of `receivers`, in the band below lowpass_over_fmax * fmax (b
/// resampled at a's times).
inline BandComparison compare_band(const Table& a, const Table& b, const std::vector<std::string>& receivers, double fmax,
                                   double lowpass_over_fmax = 0.8) {
  BandComparison out;
  const auto& ta = column(a, "t_s");
  const auto& tb = column(b, "t_s");
  if (ta.size() < 10 || tb.size() < 10) return {1e9, 1e9};
  EXPECT_NEAR(ta.front(), tb.front(), 0.5 * (tb[1] - tb[0])) << "the two start together";
  EXPECT_NEAR(ta.back(), tb.back(), 2 * (tb[1] - tb[0])) << "and end together";
  const double dt = ta[1] - ta[0];
  for (const auto& r : receivers) {
    // A component that is zero by symmetry (u_x on the line x = 0 of a load at x = 0) holds round-off only:
    // it is left out when its peak is below 1e-6 of the receiver's largest.
    double largest = 0;
    for (const char* comp : {"vx", "vy", "vz"})
      for (double v : column(b, r + "_" + comp + "_m_s")) largest = std::max(largest, std::abs(v));
    double num = 0, den = 0;
    for (const char* comp : {"vx", "vy", "vz"}) {
      double peak_b = 0;
      for (double v : column(b, r + "_" + comp + "_m_s")) peak_b = std::max(peak_b, std::abs(v));
      if (peak_b < 1e-6 * largest) continue;
      const auto x = low_passed(column(a, r + "_" + comp + "_m_s"), dt, lowpass_over_fmax * fmax);
      const auto y0 = low_passed(column(b, r + "_" + comp + "_m_s"), tb[1] - tb[0], lowpass_over_fmax * fmax);
      std::size_t first = 0, last = 0;
      const auto y = resampled(tb, y0, ta, first, last);
      double n = 0, d = 0, px = 0, py = 0;
      for (std::size_t i = first; i <= last; ++i) {
        const double yi = y[i - first];
        n += (x[i] - yi) * (x[i] - yi), d += yi * yi;
        px = std::max(px, std::abs(x[i])), py = std::max(py, std::abs(yi));
      }
      num += n, den += d;
      const int k = comp[1] - 'x';
      out.l2_component[k] = std::max(out.l2_component[k], std::sqrt(n / d));
      if (std::string(comp) == "vz") out.ppv_z = std::max(out.ppv_z, std::abs(px / py - 1));
    }
    out.l2 = std::max(out.l2, std::sqrt(num / den));
  }
  return out;
}

}  // namespace roadvib::test
