// The exact model of Baird's counterexample for tests (Sutton & Barto 2nd ed., §11.2, §11.7):
// target π = always solid, so every state moves to the lower state 6 and the Bellman error is
// δ̄(s) = γ v(6) − v(s) (r = 0); the weighting is the behaviour's state distribution, uniform
// over the 7 states; the projection is Π = Φ (ΦᵀDΦ)⁺ ΦᵀD; the value error is against v_π = 0.
#pragma once

#include <Eigen/Dense>

#include "core/environments/baird_counterexample.h"

namespace horde::baird_model {

using Baird = BairdCounterexample;
inline constexpr double kGamma = 0.99;

inline Eigen::MatrixXd features() {
  Eigen::MatrixXd Phi(Baird::kStates, Baird::kFeatures);
  for (std::size_t s = 0; s < Baird::kStates; ++s)
    for (std::size_t k = 0; k < Baird::kFeatures; ++k) Phi(s, k) = Baird::feature(s, k);
  return Phi;
}

inline Eigen::VectorXd behaviour_distribution() { return Eigen::VectorXd::Constant(Baird::kStates, 1.0 / Baird::kStates); }

// P_π: under the target every state moves to the lower state.
inline Eigen::MatrixXd target_transitions() {
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(Baird::kStates, Baird::kStates);
  P.col(Baird::kStates - 1).setOnes();
  return P;
}

inline Eigen::VectorXd initial_weights() {
  Eigen::VectorXd w(8);
  w << 1, 1, 1, 1, 1, 1, 10, 1;
  return w;
}

inline Eigen::VectorXd bellman_error(const Eigen::VectorXd& w) {
  const Eigen::VectorXd v = features() * w;
  return kGamma * target_transitions() * v - v;
}

// Mean squared projected Bellman error ‖Π δ̄‖²_D.
inline double projected_bellman_error(const Eigen::VectorXd& w) {
  const Eigen::MatrixXd Phi = features();
  const Eigen::MatrixXd D = behaviour_distribution().asDiagonal();
  const Eigen::MatrixXd gram = Phi.transpose() * D * Phi;
  const Eigen::MatrixXd projection = Phi * gram.completeOrthogonalDecomposition().pseudoInverse() * Phi.transpose() * D;
  const Eigen::VectorXd projected = projection * bellman_error(w);
  return projected.dot(D * projected);
}

// Mean squared value error ‖v_w − v_π‖²_D, v_π = 0.
inline double value_error(const Eigen::VectorXd& w) {
  const Eigen::VectorXd v = features() * w;
  return v.dot(behaviour_distribution().asDiagonal() * v);
}

}  // namespace horde::baird_model
