// Error of a `lamb` run against the closed form or the layered-soil reference (see the header).
#include "lamb_error.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <fmt/format.h>

#include "roadvib/reference/lamb.hpp"
#include "roadvib/reference/layered.hpp"

namespace roadvib::lamb {

namespace {

using Reference = std::function<std::vector<std::array<double, 2>>(std::size_t trace)>;

// Errors of every trace against ref(trace), window [t0 + r / cp - 1.5 / f0, t0 + r / cr + 1.5 / f0].
LambErrors trace_errors(const Reference& ref, double cp, double cr, double f0, double t0, const std::vector<double>& t,
                        const std::vector<ReceiverTrace>& traces, std::ostream& log) {
  LambErrors out;
  out.reference.add_column("t_s", t);
  std::vector<double> dist, ez, er, w0, w1, fz, fr;
  for (std::size_t i = 0; i < traces.size(); ++i) {
    const auto& tr = traces[i];
    if (tr.distance_m <= 0) continue;
    const auto v = ref(i);
    std::vector<double> rz, rr;
    for (const auto& x : v) rz.push_back(x[0]), rr.push_back(x[1]);
    out.reference.add_column(tr.name + "_vz_m_s", rz);
    out.reference.add_column(tr.name + "_vr_m_s", rr);
    const double a = std::max(0.0, t0 + tr.distance_m / cp - 1.5 / f0);
    const double b = std::min(t.back(), t0 + tr.distance_m / cr + 1.5 / f0);
    const double e_z = reference::relative_l2_error(t, *tr.vz, rz, a, b);
    const double e_r = reference::relative_l2_error(t, *tr.vr, rr, a, b);
    const double f_z = reference::relative_l2_error(t, *tr.vz, rz, 0, t.back());
    const double f_r = reference::relative_l2_error(t, *tr.vr, rr, 0, t.back());
    log << fmt::format("  {:>6}: window {:.3f}-{:.3f} s  vz {:6.2f} %  vr {:6.2f} %   record 0-{:.3f} s  vz {:6.2f} %  vr {:6.2f} %\n",
                       tr.name, a, b, 100 * e_z, 100 * e_r, t.back(), 100 * f_z, 100 * f_r);
    dist.push_back(tr.distance_m), ez.push_back(e_z), er.push_back(e_r), w0.push_back(a), w1.push_back(b);
    fz.push_back(f_z), fr.push_back(f_r);
    out.worst_window = std::max({out.worst_window, e_z, e_r});
    out.worst_record = std::max({out.worst_record, f_z, f_r});
  }
  out.errors.add_column("distance_m", dist);
  out.errors.add_column("rel_l2_error_vz_1", ez);
  out.errors.add_column("rel_l2_error_vr_1", er);
  out.errors.add_column("window_start_s", w0);
  out.errors.add_column("window_end_s", w1);
  out.errors.add_column("rel_l2_error_record_vz_1", fz);
  out.errors.add_column("rel_l2_error_record_vr_1", fr);
  log << fmt::format("  worst: {:.2f} % (windows), {:.2f} % (whole record)\n", 100 * out.worst_window, 100 * out.worst_record);
  return out;
}

}  // namespace

LambErrors lamb_errors(double cs, double cp, double rho, double f0, double t0, double F0, const std::vector<double>& t,
                       const std::vector<ReceiverTrace>& traces, std::ostream& log) {
  const reference::HalfSpace hs{cs, cp, rho};
  const double cr = cs * reference::rayleigh_speed_ratio(reference::poisson_ratio(hs));
  log << "relative L2 error of the surface velocity against Lamb's problem (Kausel 2013):\n"
         "  window = P arrival - 1.5/f0 .. Rayleigh arrival + 1.5/f0;  record = 0 .. end of run\n";
  return trace_errors(
      [&](std::size_t i) { return reference::lamb_ricker_velocity(hs, traces[i].distance_m, f0, t0, F0, t); }, cp, cr,
      f0, t0, t, traces, log);
}

LambErrors layered_errors(const reference::LayeredHalfSpace& soil, double f0, double t0, double F0,
                          const std::vector<double>& t, const std::vector<ReceiverTrace>& traces, std::ostream& log,
                          double load_radius_m) {
  double cp_max = 0, cr_min = std::numeric_limits<double>::infinity();
  for (const auto& l : soil.layers) {
    cp_max = std::max(cp_max, l.cp_m_s);
    const double nu = reference::poisson_ratio({l.cs_m_s, l.cp_m_s, l.rho_kg_m3});
    cr_min = std::min(cr_min, l.cs_m_s * reference::rayleigh_speed_ratio(nu));
  }
  std::vector<double> r;
  for (const auto& tr : traces) r.push_back(tr.distance_m > 0 ? tr.distance_m : 1.0);
  reference::LayeredSettings given;
  given.load_radius_m = load_radius_m;
  const auto s = reference::resolved_settings(soil, r, f0, t, given);
  const auto v = reference::layered_ricker_velocity(soil, r, f0, t0, F0, t, s);
  log << fmt::format("relative L2 error of the surface velocity against the layered-soil reference (exact layer "
                     "stiffness matrices, discrete wavenumber integration at complex frequency; dk {:.4g} /m, "
                     "k_max {:.4g} /m, period {:.3g} s, f_max {:.3g} Hz{}):\n"
                     "  window = P arrival (fastest Cp) - 1.5/f0 .. Rayleigh arrival (slowest layer) + 1.5/f0;  "
                     "record = 0 .. end of run\n",
                     s.dk_per_m, s.kmax_per_m, s.period_s, s.fmax_hz,
                     s.load_radius_m > 0 ? fmt::format("; Gaussian load of radius {:g} m", s.load_radius_m) : "");
  return trace_errors([&](std::size_t i) { return v[i]; }, cp_max, cr_min, f0, t0, t, traces, log);
}

}  // namespace roadvib::lamb
