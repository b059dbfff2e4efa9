// VehicleSystem: assembles the generated residual and the force elements (virtual power principle:
// r = M q'' + h = Q) for the free coordinates, and the imposed-coordinate reactions.
#include "roadvib/vehicle/vehicle_system.hpp"

#include "roadvib/common/error.hpp"

namespace roadvib::vehicle {

VehicleSystem::VehicleSystem(MultibodyModel& model, const TyreFactory& make_tyre)
    : model_(model), nf_(model.n_free()), ni_(model.n_imposed()), na_(model.n_all()) {
  q_.setZero(na_);
  qd_.setZero(na_);
  qdd_.setZero(na_);
  r_.setZero(na_);
  dr_dq_.setZero(nf_, nf_);
  dr_dqd_.setZero(nf_, nf_);
  dr_dqdd_.setZero(nf_, nf_);
  acc_.reset(na_, nf_);
  int tyre_index = 0;
  for (const auto& fe : model.force_elements()) {
    if (fe.type == "spring_damper") {
      auto s = std::make_unique<SpringDamper>(std::string(fe.name), model, fe.point_a, fe.point_b, fe.stiffness_param,
                                              fe.damping_param, fe.length_param);
      springs_.push_back(s.get());
      elements_.push_back(std::move(s));
    } else if (fe.type == "tyre") {
      auto t = std::make_unique<TyreElement>(std::string(fe.name), model, fe.point_a, make_tyre(fe, tyre_index++));
      tyres_.push_back(t.get());
      elements_.push_back(std::move(t));
    } else if (fe.type == "user") {
      // resolved by the application through add_element()
    } else {
      throw InputError(std::string(fe.name), "unknown force element type '" + std::string(fe.type) + "'");
    }
  }
}

void VehicleSystem::set_state(double t, const Eigen::VectorXd& qf, const Eigen::VectorXd& qdf,
                              const Eigen::VectorXd& qddf) {
  t_ = t;
  q_.head(nf_) = qf;
  qd_.head(nf_) = qdf;
  qdd_.head(nf_) = qddf;
  if (ni_ > 0) model_.imposed(t, q_.data() + nf_, qd_.data() + nf_, qdd_.data() + nf_);
}

void VehicleSystem::evaluate(bool jacobian, Evaluation& out) {
  model_.residual(t_, q_.data(), qd_.data(), qdd_.data(), r_.data());
  acc_.Q.setZero();
  if (jacobian) {
    acc_.dQ_dq.setZero();
    acc_.dQ_dqd.setZero();
  }
  ForceContext ctx{model_, t_, q_.data(), qd_.data(), jacobian};
  for (auto& e : elements_) e->add(ctx, acc_);
  out.g = r_.head(nf_) - acc_.Q.head(nf_);
  out.reactions = r_.tail(ni_) - acc_.Q.tail(ni_);
  out.force_scale = acc_.Q.head(nf_).lpNorm<Eigen::Infinity>();
  if (jacobian) {
    model_.jacobians(t_, q_.data(), qd_.data(), qdd_.data(), dr_dq_.data(), dr_dqd_.data(), dr_dqdd_.data());
    out.G_q = dr_dq_ - acc_.dQ_dq.topRows(nf_);
    out.G_qd = dr_dqd_ - acc_.dQ_dqd.topRows(nf_);
    out.G_qdd = dr_dqdd_;
  }
}

}  // namespace roadvib::vehicle
