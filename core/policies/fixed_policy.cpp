#include "core/policies/fixed_policy.h"

#include <cmath>
#include <sstream>
#include <string>

#include "core/check.h"

namespace horde {
namespace {

Index validated_size(std::span<const Real> distribution) {
  require_at_least_one("FixedPolicy", "actions", static_cast<long long>(distribution.size()));
  double sum = 0;
  for (std::size_t a = 0; a < distribution.size(); ++a) {
    require_non_negative("FixedPolicy", "distribution[" + std::to_string(a) + "]", distribution[a]);
    sum += distribution[a];
  }
  require_positive("FixedPolicy", "sum of distribution", sum);
  return static_cast<Index>(distribution.size());
}

}  // namespace

FixedPolicy::FixedPolicy(std::span<const Real> distribution)
    : Policy(validated_size(distribution)), distribution_(distribution.begin(), distribution.end()) {
  double sum = 0;
  for (Real p : distribution_) sum += p;
  for (Real& p : distribution_) p = static_cast<Real>(p / sum);
}

void FixedPolicy::compute(const Real*, Real* probs) const noexcept {
  for (Index a = 0; a < actions(); ++a) probs[a] = distribution_[a];
}

}  // namespace horde
