// Tyre-road contact models in the vertical x-z plane, one wheel: point follower (Lombaert's lumped tyre),
// rolling rigid disc, tandem elliptical cams (Schmeitz 2004; Pacejka, Tire and Vehicle Dynamics 3rd ed., 10.1).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "roadvib/road/profile.hpp"

namespace roadvib::tyre {

struct TyreParams {
  double k_N_m = 0;             // radial stiffness K, N/m
  double c_N_s_m = 0;           // radial damping C, N s/m
  double R0_m = 0;              // unloaded radius, m
  double cam_a_m = 0;           // cam half length a_e (0: = R0)          (Schmeitz 2004; Pacejka 10.1.3)
  double cam_b_m = 0;           // cam half height b_e (0: = R0)
  double cam_c = 1.8;           // cam exponent c_e (>= 1: convex)
  double cam_ls_m = 0;          // distance between the two cams l_s (0: 0.8 x contact length)
  double contact_length_m = 0.20;  // contact patch length, m (validation case, representative)
};

/// Force of the road ON the wheel, ground frame, and its derivatives for the Newton Jacobian.
/// Every model has deflection_m = z_road_m - (z_w - R0) (signed: negative = gap), where z_road_m is the
/// effective road height the model sees under the centre (point: h(x_w); disc: envelope z_c(x_w);
/// cam: w(x_w)). in_contact is true when the tyre transmits a force (deflection > 0 and
/// K rho + C rho' > 0); otherwise forces and derivatives are 0 (lift-off; a tyre never pulls).
struct ContactForce {
  double Fx_N = 0, Fz_N = 0;       // Fz >= 0 always
  double dF_dpos[2][2] = {};       // d(Fx,Fz)/d(x_w,z_w), N/m
  double dF_dvel[2][2] = {};       // d(Fx,Fz)/d(vx_w,vz_w), N s/m
  bool in_contact = false;
  double deflection_m = 0;         // radial deflection rho, m
  double x_contact_m = 0;          // contact point along the road (disc: x_w + xi*; point, cam: x_w), m
  double z_road_m = 0;             // effective road height under the centre, m
};

class TyreModel {
 public:
  virtual ~TyreModel() = default;
  /// Contact force for wheel centre (x_w, z_w) in m and velocity (vx_w, vz_w) in m/s.
  virtual ContactForce evaluate(double x_w, double z_w, double vx_w, double vz_w) const = 0;
  virtual std::string name() const = 0;      // "point", "disc", "cam"
  virtual std::string describe() const = 0;  // one line, every parameter with its unit
  /// Validity warnings (cam: obstacle steps above the validated 25 mm). Empty when none.
  virtual std::vector<std::string> warnings() const { return {}; }
};

/// The limits of the tyre models' range (validity.cpp gives the grounds): the speed up to which the
/// quasi-static models are taken to hold, km/h; the obstacle's height (the road's rise or fall along the
/// path) over the unloaded radius; the steepest slope the point follower (no enveloping) takes as a road.
inline constexpr double kQuasiStaticSpeedLimit_kmh = 100;
inline constexpr double kObstacleHeightLimit = 0.5;
inline constexpr double kPointFollowerSlopeLimit = 1.0;

/// What a run asks of a tyre model: its speed, integration step and output step, and the stretch of road the
/// wheel centre travels.
struct RunConditions {
  double speed_m_s = 0, dt_s = 0, output_dt_s = 0;
  double x_min_m = 0, x_max_m = 0;
};

/// Warnings (empty when none) for a run beyond the range of the `kind` model with parameters `p` on `road`:
/// a speed beyond kQuasiStaticSpeedLimit_kmh, an obstacle higher than kObstacleHeightLimit times the radius,
/// a step under the point follower, an integration or output step too coarse for the road's shortest
/// feature.
std::vector<std::string> validity_warnings(const std::string& kind, const TyreParams& p, const road::Profile& road,
                                           const RunConditions& run);

/// kind "point" | "disc" | "cam". The disc and cam tabulate their envelopes along [x_min_m, x_max_m]
/// (the wheel-centre path) once; evaluating outside it throws InputError("x_w_m").
/// Bad parameters throw InputError naming the field ("k_N_m", "R0_m", ...; "tyre" for the kind).
std::unique_ptr<TyreModel> make_tyre(const std::string& kind, const TyreParams& params,
                                     std::shared_ptr<const road::Profile> profile, double x_min_m,
                                     double x_max_m);

}  // namespace roadvib::tyre
