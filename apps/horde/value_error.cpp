#include "apps/horde/value_error.h"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "apps/horde/sample_evaluation.h"
#include "core/horde/learner_kinds.h"

namespace horde {
namespace {

// The constant of signal `slot`, if it is a derived constant.
std::optional<double> constant_signal(const HordeModel& model, Index slot) {
  const std::size_t first = model.first_derived_signal();
  if (slot < first || slot - first >= model.derived_signals().size()) return std::nullopt;
  return model.derived_signals()[slot - first].constant;
}

// π(·) of a state-independent policy; empty when it depends on the state or on a demon.
std::vector<double> fixed_probabilities(const PolicyDecl& p, std::size_t actions) {
  switch (p.kind) {
    case PolicyKind::uniform: return std::vector<double>(actions, 1.0 / static_cast<double>(actions));
    case PolicyKind::fixed: return p.distribution;
    case PolicyKind::constant_action: {
      std::vector<double> one(actions, 0.0);
      one.at(p.action) = 1;
      return one;
    }
    default: return {};
  }
}

}  // namespace

std::optional<double> value_error(const Horde& horde, Index demon, const KnownDynamics& dynamics) {
  const HordeModel& model = horde.model();
  const CompiledDemon& d = model.demons().at(demon);
  if (learner_kind(d.decl.learner).solo()) return std::nullopt;  // state-value predictions only
  if (d.reward != model.reward_signal() || d.target == kNone) return std::nullopt;
  const auto gamma = constant_signal(model, d.gamma), z = constant_signal(model, d.z);
  if (!gamma || !z) return std::nullopt;
  const std::vector<double> pi = fixed_probabilities(model.policies()[d.target].decl, model.actions());
  if (pi.size() != model.actions()) return std::nullopt;

  // (I − γ P_π) v = r_π + (ending probability)·z
  const std::size_t n = dynamics.known_states();
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  Eigen::VectorXd b = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  for (std::size_t s = 0; s < n; ++s)
    for (std::size_t act = 0; act < pi.size(); ++act)
      for (const KnownOutcome& o : dynamics.outcomes(s, static_cast<Index>(act))) {
        const double p = pi[act] * o.probability;
        b(static_cast<Eigen::Index>(s)) += p * (o.reward + (o.next ? 0.0 : *z));
        if (o.next) a(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(*o.next)) -= p * *gamma;
      }
  const Eigen::VectorXd v = a.partialPivLu().solve(b);

  const FeatureMap& features = *model.feature_maps().at(d.features).map;
  SparseVector phi(features.max_active());
  double squares = 0;
  for (std::size_t s = 0; s < n; ++s) {
    std::vector<double> observation(model.environment_signals());
    dynamics.observe_state(s, observation);
    const std::vector<double> signals = state_signals(model, observation);
    phi.clear();
    features.encode(signals, phi);
    double predicted = 0;
    for (std::size_t k = 0; k < phi.size(); ++k)
      predicted += static_cast<double>(phi.values()[k]) * static_cast<double>(horde.weight(demon, phi.indices()[k]));
    const double e = predicted - v(static_cast<Eigen::Index>(s));
    squares += e * e;
  }
  return std::sqrt(squares / static_cast<double>(n));
}

}  // namespace horde
