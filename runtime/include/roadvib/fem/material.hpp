// Isotropic linear elastic material of one region of the ground model, with the paper's
// stiffness-proportional viscous damping C = beta K (Ducarne et al., eqs. 1-3: alpha = 0,
// beta = eta / (2 pi f) for a loss factor eta at the dominant frequency f).
#pragma once

#include <string>

namespace roadvib::fem {

struct Material {
  std::string name;
  double E_Pa = 0, nu = 0, rho_kg_m3 = 0;
  double beta_s = 0;  // stiffness-proportional damping coefficient, s

  double lambda_Pa() const { return E_Pa * nu / ((1 + nu) * (1 - 2 * nu)); }
  double mu_Pa() const { return E_Pa / (2 * (1 + nu)); }
  double cs_m_s() const;
  double cp_m_s() const;
  /// Damping ratio of C = beta K at frequency f: xi(f) = beta pi f (grows with frequency: the
  /// loss factor 2 xi is right only near the f that set beta).
  double damping_ratio(double f_hz) const;

  /// From wave speeds; throws InputError(item) when Cp <= Cs sqrt(2) is violated so that nu is
  /// outside [0, 0.5) (nu = (Cp^2 - 2 Cs^2) / (2 (Cp^2 - Cs^2))), or for non-positive values.
  static Material from_speeds(std::string name, double cs_m_s, double cp_m_s, double rho_kg_m3, double beta_s,
                              const std::string& item);
  /// From Young's modulus and Poisson's ratio; InputError(item) for nu outside [0, 0.5) or E, rho <= 0.
  static Material from_moduli(std::string name, double E_Pa, double nu, double rho_kg_m3, double beta_s,
                              const std::string& item);
  /// beta = eta / (2 pi f) (paper eq. 3).
  static double beta_from_loss_factor(double eta, double f_hz) ;
};

}  // namespace roadvib::fem
