// Material: conversions between (Cs, Cp, rho) and (E, nu, rho), with the validity checks (E, rho and the
// speeds positive, nu in [0, 0.5), beta >= 0).
#include "roadvib/fem/material.hpp"

#include <cmath>
#include <fmt/format.h>

#include "roadvib/common/error.hpp"

namespace roadvib::fem {

double Material::cs_m_s() const { return std::sqrt(mu_Pa() / rho_kg_m3); }
double Material::cp_m_s() const { return std::sqrt((lambda_Pa() + 2 * mu_Pa()) / rho_kg_m3); }
double Material::damping_ratio(double f_hz) const { return beta_s * M_PI * f_hz; }
double Material::beta_from_loss_factor(double eta, double f_hz) { return eta / (2 * M_PI * f_hz); }

Material Material::from_moduli(std::string name, double E_Pa, double nu, double rho, double beta, const std::string& item) {
  if (!(E_Pa > 0)) throw InputError(item, fmt::format("Young's modulus must be > 0, got {:g} Pa", E_Pa));
  if (!(rho > 0)) throw InputError(item, fmt::format("density must be > 0, got {:g} kg/m^3", rho));
  if (!(nu >= 0 && nu < 0.5)) throw InputError(item, fmt::format("Poisson's ratio must be in [0, 0.5), got {:g}", nu));
  if (!(beta >= 0)) throw InputError(item, fmt::format("damping beta must be >= 0, got {:g} s", beta));
  return Material{std::move(name), E_Pa, nu, rho, beta};
}

Material Material::from_speeds(std::string name, double cs, double cp, double rho, double beta, const std::string& item) {
  if (!(cs > 0) || !(cp > 0))
    throw InputError(item, fmt::format("wave speeds must be > 0, got Cs = {:g} m/s, Cp = {:g} m/s", cs, cp));
  if (!(rho > 0)) throw InputError(item, fmt::format("density must be > 0, got {:g} kg/m^3", rho));
  const double r2 = (cp * cp) / (cs * cs);
  const double nu = (r2 - 2) / (2 * (r2 - 1));
  if (!(r2 > 1) || !(nu >= 0 && nu < 0.5))
    throw InputError(item, fmt::format("Cs = {:g} m/s and Cp = {:g} m/s give a Poisson ratio {:.4g} outside [0, 0.5) "
                                       "(need Cp >= sqrt(2) Cs)", cs, cp, nu));
  const double mu = rho * cs * cs;
  return from_moduli(std::move(name), 2 * mu * (1 + nu), nu, rho, beta, item);
}

}  // namespace roadvib::fem
