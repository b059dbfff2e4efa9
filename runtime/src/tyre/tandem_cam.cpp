// Enveloping tandem elliptical cams (Schmeitz, PhD thesis TU Delft 2004; Pacejka, Tire and Vehicle
// Dynamics 3rd ed., 10.1.2-10.1.5). One cam's effective height w_c(x_c) is the
// superellipse envelope (envelope.hpp); cams at x_w +- l_s/2 give
//   w = (w_c(x_f) + w_c(x_r))/2,  tan(beta) = (w_c(x_f) - w_c(x_r))/l_s,
// rho = w - (z_w - R0), F_n = K rho + C rho' along the effective-plane normal:
//   Fx = -F_n sin(beta), Fz = F_n cos(beta).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "contact_force.hpp"
#include "models.hpp"
#include "roadvib/tyre/envelope.hpp"

namespace roadvib::tyre::detail {

namespace {
constexpr double kValidatedStep_m = 0.025;  // obstacle steps validated up to about 25 mm (Schmeitz 2004)

// Largest height change of the road within any window of length L (sampled every 1 mm).
double largest_step_m(const road::Profile& p, double x0, double x1, double L) {
  constexpr double ds = 1e-3;
  const long n = static_cast<long>(std::ceil((x1 - x0) / ds)) + 1;
  const long w = std::max(1L, static_cast<long>(std::lround(L / ds)));
  std::vector<double> h(n);
  for (long i = 0; i < n; ++i) h[i] = p.height_m(x0 + i * ds);
  double step = 0;
  for (long i = 0; i < n; ++i) {
    double lo = h[i], hi = h[i];
    for (long j = i + 1; j < std::min(n, i + w + 1); ++j) lo = std::min(lo, h[j]), hi = std::max(hi, h[j]);
    step = std::max(step, hi - lo);
  }
  return step;
}

class TandemCam final : public TyreModel {
 public:
  TandemCam(const TyreParams& p, std::shared_ptr<const road::Profile> road, double x0, double x1)
      : p_(p),
        ls_(p.cam_ls_m > 0 ? p.cam_ls_m : 0.8 * p.contact_length_m),
        table_(road, CamShape{p.cam_a_m > 0 ? p.cam_a_m : p.R0_m, p.cam_b_m > 0 ? p.cam_b_m : p.R0_m, p.cam_c},
               x0 - 0.5 * ls_, x1 + 0.5 * ls_) {
    step_m_ = largest_step_m(*road, x0 - 0.5 * ls_ - table_.shape().a_m, x1 + 0.5 * ls_ + table_.shape().a_m,
                             p.contact_length_m);
  }
  ContactForce evaluate(double x, double z, double vx, double vz) const override {
    const auto f = table_.at(x + 0.5 * ls_), r = table_.at(x - 0.5 * ls_);
    const EffectiveRoad e{0.5 * (f.w_m + r.w_m), 0.5 * (f.slope + r.slope), 0.5 * (f.dslope_dx + r.dslope_dx),
                          (f.w_m - r.w_m) / ls_, (f.slope - r.slope) / ls_};
    return radial_force(p_, e, x, z, vx, vz);
  }
  std::string name() const override { return "cam"; }
  std::string describe() const override {
    const auto& s = table_.shape();
    return fmt::format(
        "tandem elliptical cams (Schmeitz 2004): K {} N/m, C {} N s/m, R0 {} m, a_e {} m, b_e {} m, c_e {}, "
        "l_s {:.6g} m (contact length {} m), cam envelope tabulated on [{:.6g}, {:.6g}] m ({} nodes); largest "
        "road step within one contact length {:.6g} m",
        p_.k_N_m, p_.c_N_s_m, p_.R0_m, s.a_m, s.b_m, s.c, ls_, p_.contact_length_m, table_.x_min_m(),
        table_.x_max_m(), table_.size(), step_m_);
  }
  std::vector<std::string> warnings() const override {
    if (step_m_ <= kValidatedStep_m) return {};
    return {fmt::format("tandem cam model: the road rises or falls {:.1f} mm within one contact length ({} m), "
                        "beyond the validated range of about {:.0f} mm (Schmeitz 2004)",
                        1e3 * step_m_, p_.contact_length_m, 1e3 * kValidatedStep_m)};
  }

 private:
  TyreParams p_;
  double ls_;
  EnvelopeTable table_;
  double step_m_ = 0;
};
}  // namespace

std::unique_ptr<TyreModel> make_tandem_cam(const TyreParams& p, std::shared_ptr<const road::Profile> road,
                                           double x_min_m, double x_max_m) {
  return std::make_unique<TandemCam>(p, std::move(road), x_min_m, x_max_m);
}

}  // namespace roadvib::tyre::detail
