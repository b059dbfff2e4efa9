// TyreElement: the planar contact force (Fx, Fz) of the road on the wheel, applied at the wheel centre
// (the disc and cam models give a force through the centre: along the radius, resp. the effective
// plane normal), with its position and velocity derivatives mapped to 3D (x, z).
#include "roadvib/vehicle/tyre_element.hpp"

namespace roadvib::vehicle {

TyreElement::TyreElement(std::string name, const MultibodyModel& m, int wheel_point,
                         std::shared_ptr<const tyre::TyreModel> tyre)
    : name_(std::move(name)), point_(wheel_point), tyre_(std::move(tyre)) {
  ps_.resize(m.n_all(), m.n_free());
  scratch_.setZero(m.n_all(), m.n_free());
}

void TyreElement::add(const ForceContext& ctx, ForceAccumulator& acc) {
  ctx.model.point(point_, ctx.t, ctx.q, ctx.qd, ps_.k);
  last_ = tyre_->evaluate(ps_.k.pos[0], ps_.k.pos[2], ps_.k.vel[0], ps_.k.vel[2]);
  const Eigen::Vector3d F(last_.Fx_N, 0.0, last_.Fz_N);
  Eigen::Matrix3d dF_dpos = Eigen::Matrix3d::Zero(), dF_dvel = Eigen::Matrix3d::Zero();
  const int idx[2] = {0, 2};  // planar model: x and z
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      dF_dpos(idx[i], idx[j]) = last_.dF_dpos[i][j];
      dF_dvel(idx[i], idx[j]) = last_.dF_dvel[i][j];
    }
  add_point_force(ctx, point_, ps_, F, dF_dpos, dF_dvel, acc, scratch_);
}

}  // namespace roadvib::vehicle
