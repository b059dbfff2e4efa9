// The resolution report's derived figures, text and warnings (see resolution.hpp).
#include "roadvib/ground/resolution.hpp"

#include <fmt/format.h>

namespace roadvib::ground {

double ResolutionReport::checked_points_per_wavelength(const RegionResolution& r) const {
  return target_on_largest ? r.points_per_wavelength_worst(fmax_hz) : r.points_per_wavelength(fmax_hz);
}

std::vector<std::string> format_resolution(const ResolutionReport& rep) {
  const bool expl = rep.dt_s > 0;
  std::string step;
  if (expl) {
    step = fmt::format("; explicit step dt = {:.4g} s", rep.dt_s);
    if (rep.substeps > 1)
      step += fmt::format(", local time stepping: {} substeps of {:.4g} s in the fine elements", rep.substeps,
                          rep.dt_s / rep.substeps);
  }
  std::vector<std::string> lines;
  lines.push_back(fmt::format("resolution check at f_max = {:g} Hz (shear wavelength lambda_S = Cs / f_max; {}; "
                              "target >= {:g} points per wavelength on the {} element{}):",
                              rep.fmax_hz, rep.elements, rep.target_points_per_wavelength,
                              rep.target_on_largest ? "largest" : "mean", step));
  lines.push_back(fmt::format("  {:<16} {:>8} {:>5} {:>8} {:>9} {:>8} {:>8} {:>8} {:>9} {:>10} {:>10}{} {:>9} {:>10} "
                              "{:>10}",
                              "region", "elements", "order", "Cs_m_s", "lambda_m", "h_min_m", "h_mean_m", "h_max_m",
                              "el/lambda", "pts/lambda", "worst_pts", expl ? fmt::format(" {:>8}", "Courant") : "",
                              "beta_s", fmt::format("xi({:g}Hz)", rep.f_ref_hz), "xi(f_max)"));
  const RegionResolution* coarsest = nullptr;
  for (const auto& r : rep.regions) {
    if (r.n_elements == 0) continue;
    const double f = rep.fmax_hz;
    lines.push_back(fmt::format(
        "  {:<16} {:>8} {:>5} {:>8.1f} {:>9.3f} {:>8.3f} {:>8.3f} {:>8.3f} {:>9.2f} {:>10.2f} {:>10.2f}{} {:>9.3g} {:>10.4f} "
        "{:>10.4f}{}",
        r.material.name, r.n_elements, r.order, r.material.cs_m_s(), r.wavelength_m(f), r.h_min_m, r.h_mean_m, r.h_max_m,
        r.elements_per_wavelength(f), r.points_per_wavelength(f), r.points_per_wavelength_worst(f),
        expl ? fmt::format(" {:>8.3f}", r.courant) : "", r.material.beta_s, r.material.damping_ratio(rep.f_ref_hz),
        r.material.damping_ratio(f), rep.coarse(r) ? "  TOO COARSE" : ""));
    if (!coarsest || rep.checked_points_per_wavelength(r) < rep.checked_points_per_wavelength(*coarsest)) coarsest = &r;
  }
  if (coarsest)
    lines.push_back(fmt::format("coarsest resolution at f_max: {}, {:.1f} points per shear wavelength (target {:g})",
                                coarsest->material.name, rep.checked_points_per_wavelength(*coarsest),
                                rep.target_points_per_wavelength));
  return lines;
}

std::vector<std::string> resolution_warnings(const ResolutionReport& rep) {
  std::vector<std::string> out;
  for (const auto& r : rep.regions) {
    if (r.n_elements == 0 || !rep.coarse(r)) continue;
    const double ppw = rep.checked_points_per_wavelength(r);
    out.push_back(fmt::format("{}: {:.1f} points per shear wavelength at {:g} Hz (< {:g}): refine the elements or trust the "
                              "results only below {:.3g} Hz",
                              r.material.name, ppw, rep.fmax_hz, rep.target_points_per_wavelength,
                              rep.fmax_hz * ppw / rep.target_points_per_wavelength));
  }
  return out;
}

}  // namespace roadvib::ground
