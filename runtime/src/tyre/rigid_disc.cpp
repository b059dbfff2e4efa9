// Rolling rigid disc: z_c(x_w) = max over |xi| <= R0 of [h(x_w + xi) + sqrt(R0^2 - xi^2)] - R0,
// rho = z_c + R0 - z_w, force along the radius to the contact point, n = (-xi*, sqrt(R0^2 - xi*^2))/R0
// (the envelope of the wheel circle over the road). Since the envelope slope is
// z_c' = xi*/sqrt(R0^2 - xi*^2) (envelope.hpp), n is the normal of the envelope:
// Fx = -F z_c'/sqrt(1 + z_c'^2) = -F xi*/R0.
#include <cmath>

#include <fmt/format.h>

#include "contact_force.hpp"
#include "models.hpp"
#include "roadvib/tyre/envelope.hpp"

namespace roadvib::tyre::detail {

namespace {
class RigidDisc final : public TyreModel {
 public:
  RigidDisc(const TyreParams& p, std::shared_ptr<const road::Profile> road, double x0, double x1)
      : p_(p), table_(std::move(road), CamShape{p.R0_m, p.R0_m, 2.0}, x0, x1) {}
  ContactForce evaluate(double x, double z, double vx, double vz) const override {
    const auto v = table_.at(x);
    ContactForce f = radial_force(p_, {v.w_m, v.slope, v.dslope_dx, v.slope, v.dslope_dx}, x, z, vx, vz);
    f.x_contact_m = x + p_.R0_m * v.slope / std::sqrt(1.0 + v.slope * v.slope);  // x_w + xi*
    return f;
  }
  std::string name() const override { return "disc"; }
  std::string describe() const override {
    return fmt::format("rolling rigid disc: K {} N/m, C {} N s/m, R0 {} m, envelope tabulated on [{:.6g}, {:.6g}] m "
                       "({} nodes, Hermite)",
                       p_.k_N_m, p_.c_N_s_m, p_.R0_m, table_.x_min_m(), table_.x_max_m(), table_.size());
  }

 private:
  TyreParams p_;
  EnvelopeTable table_;
};
}  // namespace

std::unique_ptr<TyreModel> make_rigid_disc(const TyreParams& p, std::shared_ptr<const road::Profile> road,
                                           double x_min_m, double x_max_m) {
  return std::make_unique<RigidDisc>(p, std::move(road), x_min_m, x_max_m);
}

}  // namespace roadvib::tyre::detail
