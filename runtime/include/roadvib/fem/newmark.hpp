// Implicit Newmark time stepping, average acceleration (beta = 1/4, gamma = 1/2: unconditionally
// stable, second order, no numerical damping), for the linear system M u'' + C u' + K u = f(t) with a
// constant step: the effective matrix K + (2/dt) C + (4/dt^2) M is factorised once (the paper's
// scheme; period elongation about (omega dt)^2 / 12: +0.5 % at 25 steps per period).
#pragma once

#include <memory>

#include "roadvib/fem/linear_solver.hpp"

namespace roadvib::fem {

class NewmarkAverageAcceleration {
 public:
  /// Factorises the effective matrix with `solver` (CHOLMOD by default).
  NewmarkAverageAcceleration(const SparseMatrix& K, const SparseMatrix& C, const SparseMatrix& M, double dt_s,
                             std::unique_ptr<SpdSolver> solver = make_cholmod_solver());
  /// Initial state; the initial acceleration solves M a0 = f0 - C v0 - K u0 (one more factorisation).
  void initialise(const Eigen::VectorXd& u0, const Eigen::VectorXd& v0, const Eigen::VectorXd& f0);
  /// Advances by dt with the load f(t_{n+1}).
  void step(const Eigen::VectorXd& f_next);

  const Eigen::VectorXd& u() const { return u_; }
  const Eigen::VectorXd& v() const { return v_; }
  const Eigen::VectorXd& a() const { return a_; }
  double t() const { return t_; }
  double dt() const { return dt_; }
  const SpdSolver& solver() const { return *solver_; }

 private:
  const SparseMatrix &K_, &C_, &M_;
  double dt_, t_ = 0;
  std::unique_ptr<SpdSolver> solver_;
  Eigen::VectorXd u_, v_, a_, rhs_, un_, tmp_;
};

}  // namespace roadvib::fem
