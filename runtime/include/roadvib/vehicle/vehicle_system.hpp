// A generated multibody model together with its force elements: the function the integrator solves,
//   g(q_f, q_f', q_f'', t) = r_free(q, q', q'', t) - Q_free(q, q', t) = 0,
// its Jacobians (symbolic from the generator, exact from the force elements), and the reactions
// that keep the imposed coordinates on schedule (r_imposed - Q_imposed: traction force, wheel torques).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "roadvib/vehicle/force_element.hpp"
#include "roadvib/vehicle/spring_damper.hpp"
#include "roadvib/vehicle/tyre_element.hpp"

namespace roadvib::vehicle {

struct Evaluation {
  Eigen::VectorXd g;                 // residual of the free coordinates (n_free), N or N m
  Eigen::MatrixXd G_q, G_qd, G_qdd;  // its Jacobians (n_free x n_free)
  Eigen::VectorXd reactions;         // generalized forces of the imposing actuators (n_imposed)
  double force_scale = 0;            // |Q_free|_inf: scale for convergence tolerances, N
};

/// Builds the tyre contact model for a declared tyre element (tyre_index: declaration order among the tyres).
using TyreFactory = std::function<std::shared_ptr<const tyre::TyreModel>(const ForceElementInfo&, int tyre_index)>;

class VehicleSystem {
 public:
  /// Creates the declared force elements of `model`; tyres through `make_tyre`. The model must
  /// outlive the system.
  VehicleSystem(MultibodyModel& model, const TyreFactory& make_tyre);

  MultibodyModel& model() { return model_; }
  const MultibodyModel& model() const { return model_; }
  int n_free() const { return nf_; }
  int n_all() const { return na_; }

  /// Adds a user force element (evaluated after the declared ones).
  void add_element(std::unique_ptr<ForceElement> e) { elements_.push_back(std::move(e)); }

  /// Fills the full coordinate vectors from the free parts and the imposed schedule at t.
  void set_state(double t, const Eigen::VectorXd& qf, const Eigen::VectorXd& qdf, const Eigen::VectorXd& qddf);
  /// Evaluates the residual (and Jacobians if asked) at the state last given to set_state().
  void evaluate(bool jacobian, Evaluation& out);

  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qd() const { return qd_; }
  const Eigen::VectorXd& qdd() const { return qdd_; }
  double t() const { return t_; }

  const std::vector<TyreElement*>& tyres() const { return tyres_; }
  const std::vector<SpringDamper*>& springs() const { return springs_; }

 private:
  MultibodyModel& model_;
  int nf_, ni_, na_;
  double t_ = 0;
  std::vector<std::unique_ptr<ForceElement>> elements_;
  std::vector<TyreElement*> tyres_;
  std::vector<SpringDamper*> springs_;
  Eigen::VectorXd q_, qd_, qdd_, r_;
  Eigen::MatrixXd dr_dq_, dr_dqd_, dr_dqdd_;
  ForceAccumulator acc_;
};

}  // namespace roadvib::vehicle
