// Point follower (Lombaert's lumped tyre): spring-damper to the road height under the wheel centre,
// rho = h(x_w) - (z_w - R0), F = K rho + C rho', rho' = h'(x_w) vx - vz, clamped so that F >= 0.
#include <fmt/format.h>

#include "contact_force.hpp"
#include "models.hpp"

namespace roadvib::tyre::detail {

namespace {
class PointFollower final : public TyreModel {
 public:
  PointFollower(const TyreParams& p, std::shared_ptr<const road::Profile> road) : p_(p), road_(std::move(road)) {}
  ContactForce evaluate(double x, double z, double vx, double vz) const override {
    // dh'/dx by a central difference of the slope over 2e-6 m (only enters dF/dx_w; zero on straight
    // segments, meaningless within 1e-6 m of a kink where h'' is a delta).
    constexpr double e = 1e-6;
    const double m = road_->slope(x);
    const double dm = (road_->slope(x + e) - road_->slope(x - e)) / (2 * e);
    return radial_force(p_, {road_->height_m(x), m, dm, 0.0, 0.0}, x, z, vx, vz);
  }
  std::string name() const override { return "point"; }
  std::string describe() const override {
    return fmt::format("point follower: K {} N/m, C {} N s/m, R0 {} m (vertical force only)", p_.k_N_m,
                       p_.c_N_s_m, p_.R0_m);
  }

 private:
  TyreParams p_;
  std::shared_ptr<const road::Profile> road_;
};
}  // namespace

std::unique_ptr<TyreModel> make_point_follower(const TyreParams& p, std::shared_ptr<const road::Profile> road) {
  return std::make_unique<PointFollower>(p, std::move(road));
}

}  // namespace roadvib::tyre::detail
