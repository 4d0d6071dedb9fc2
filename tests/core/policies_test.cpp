#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/check.h"
#include "core/policies/epsilon_greedy_policy.h"
#include "core/policies/fixed_policy.h"
#include "core/policies/gibbs_policy.h"
#include "core/policies/greedy_policy.h"
#include "core/policies/perturbed_gibbs_policy.h"
#include "core/policies/uniform_policy.h"
#include "core/rng.h"

namespace horde {
namespace {

using testing::HasSubstr;
using testing::ThrowsMessage;

std::vector<Real> probabilities(const Policy& policy, const std::vector<Real>& prefs) {
  std::vector<Real> out(prefs.size());
  policy.probabilities(prefs, out);
  return out;
}

void expect_probs(const std::vector<Real>& actual, const std::vector<double>& expected, double tol = 1e-15) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t a = 0; a < expected.size(); ++a) EXPECT_NEAR(actual[a], expected[a], tol) << "action " << a;
}

// Empirical frequencies of n draws.
std::vector<double> frequencies(const Policy& policy, const std::vector<Real>& prefs, int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Real> probs(prefs.size());
  std::vector<double> counts(prefs.size(), 0);
  for (int k = 0; k < n; ++k) counts[policy.sample(prefs, probs, rng)] += 1.0 / n;
  return counts;
}

TEST(GreedyPolicy, AllMassOnTheLowestMaximiser) {
  GreedyPolicy greedy(4);
  expect_probs(probabilities(greedy, {0.5, 2, -1, 2}), {0, 1, 0, 0});
  expect_probs(probabilities(greedy, {3, 3, 3, 3}), {1, 0, 0, 0});
  Rng rng(1);
  std::vector<Real> probs(4);
  EXPECT_EQ(greedy.sample(std::vector<Real>{0.5, 2, -1, 2}, probs, rng), 1u);
}

TEST(EpsilonGreedyPolicy, EpsilonSpreadPlusGreedyMassOnTheLowestMaximiser) {
  EpsilonGreedyPolicy policy(4, 0.2);
  expect_probs(probabilities(policy, {0.5, 2, -1, 2}), {0.05, 0.85, 0.05, 0.05});
  expect_probs(probabilities(policy, {1, 1, 1, 1}), {0.85, 0.05, 0.05, 0.05});
  const auto f = frequencies(policy, {0.5, 2, -1, 2}, 40000, 11);
  expect_probs(f, {0.05, 0.85, 0.05, 0.05}, 0.01);  // 4σ of a binomial share
}

TEST(GibbsPolicy, ExactSoftmaxWithTemperature) {
  GibbsPolicy policy(3, 0.5);
  const double z = std::exp(2.0) + std::exp(-1.0) + std::exp(0.0);  // preferences / .5
  expect_probs(probabilities(policy, {1, -0.5, 0}), {std::exp(2.0) / z, std::exp(-1.0) / z, 1 / z});
  // Stable: preferences that would overflow exp() directly.
  GibbsPolicy cold(2, 1);
  expect_probs(probabilities(cold, {800, 799}), {1 / (1 + std::exp(-1.0)), std::exp(-1.0) / (1 + std::exp(-1.0))});
  const auto f = frequencies(policy, {1, -0.5, 0}, 40000, 12);
  expect_probs(f, {std::exp(2.0) / z, std::exp(-1.0) / z, 1 / z}, 0.01);
}

// π_b = (1 − p)·G + p·mean_k G_k, each G_k computed here the long way (softmax of the
// preferences with entry k raised by β).
std::vector<double> mixture_by_hand(const std::vector<double>& prefs, double p, double beta, double temperature) {
  const std::size_t n = prefs.size();
  auto softmax = [&](std::vector<double> x) {
    double z = 0;
    for (double& v : x) z += (v = std::exp(v / temperature));
    for (double& v : x) v /= z;
    return x;
  };
  std::vector<double> out = softmax(prefs);
  for (double& v : out) v *= 1 - p;
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<double> raised = prefs;
    raised[k] += beta;
    const auto g = softmax(raised);
    for (std::size_t a = 0; a < n; ++a) out[a] += p / static_cast<double>(n) * g[a];
  }
  return out;
}

TEST(PerturbedGibbsPolicy, ExactMixtureOfPerturbedGibbsDistributions) {
  PerturbedGibbsPolicy paper(4);  // p = .01, β = .5, T = 1
  EXPECT_NEAR(paper.probability(), 0.01, 1e-15);
  EXPECT_NEAR(paper.beta(), 0.5, 1e-15);
  expect_probs(probabilities(paper, {0.3, -0.2, 1.0, 0.0}), mixture_by_hand({0.3, -0.2, 1.0, 0.0}, 0.01, 0.5, 1));
  PerturbedGibbsPolicy strong(3, 0.5, 2.0, 0.8);
  const auto pi = probabilities(strong, {0.1, 0.4, -0.3});
  expect_probs(pi, mixture_by_hand({0.1, 0.4, -0.3}, 0.5, 2.0, 0.8));
  EXPECT_NEAR(pi[0] + pi[1] + pi[2], 1.0, 1e-15);
  // p = 0 is the plain Gibbs policy.
  PerturbedGibbsPolicy none(3, 0, 2.0, 0.8);
  expect_probs(probabilities(none, {0.1, 0.4, -0.3}), probabilities(GibbsPolicy(3, 0.8), {0.1, 0.4, -0.3}));
}

// The generative reading — with probability p raise a uniformly chosen preference by β, then
// draw from Gibbs — has the frequencies that the policy reports (so ρ = π/π_b is right).
TEST(PerturbedGibbsPolicy, ProbabilitiesMatchThePerturbationProcess) {
  const std::vector<Real> prefs = {0.1, 0.4, -0.3};
  PerturbedGibbsPolicy policy(3, 0.5, 2.0, 1.0);
  GibbsPolicy gibbs(3, 1.0);
  Rng rng(21);
  std::vector<Real> raised(3), probs(3);
  std::vector<double> counts(3, 0);
  constexpr int kDraws = 40000;
  for (int d = 0; d < kDraws; ++d) {
    raised = prefs;
    if (rng.bernoulli(0.5)) raised[rng.below(3)] += 2.0;
    counts[gibbs.sample(raised, probs, rng)] += 1.0 / kDraws;
  }
  expect_probs(counts, mixture_by_hand({0.1, 0.4, -0.3}, 0.5, 2.0, 1.0), 0.01);
  // And sampling the policy directly gives the same frequencies.
  expect_probs(frequencies(policy, prefs, kDraws, 22), mixture_by_hand({0.1, 0.4, -0.3}, 0.5, 2.0, 1.0), 0.01);
}

TEST(UniformAndFixedPolicies, IgnoreThePreferences) {
  UniformPolicy uniform(4);
  expect_probs(probabilities(uniform, {9, 1, 2, 3}), {0.25, 0.25, 0.25, 0.25});
  FixedPolicy fixed(std::vector<Real>{3, 7});  // normalised: the random walk's 0.3 left
  expect_probs(probabilities(fixed, {100, -100}), {0.3, 0.7});
  expect_probs(frequencies(fixed, {0, 0}, 40000, 13), {0.3, 0.7}, 0.01);
}

TEST(Policies, ProbabilitiesSumToOneAndSampleUsesOneUniform) {
  std::vector<std::unique_ptr<Policy>> all;
  all.push_back(std::make_unique<GreedyPolicy>(5));
  all.push_back(std::make_unique<EpsilonGreedyPolicy>(5, 0.1));
  all.push_back(std::make_unique<GibbsPolicy>(5, 0.3));
  all.push_back(std::make_unique<PerturbedGibbsPolicy>(5));
  all.push_back(std::make_unique<UniformPolicy>(5));
  all.push_back(std::make_unique<FixedPolicy>(std::vector<Real>{1, 2, 3, 4, 5}));
  const std::vector<Real> prefs = {0.2, -1, 3, 3, 0.5};
  for (const auto& policy : all) {
    const auto pi = probabilities(*policy, prefs);
    double sum = 0;
    for (Real p : pi) sum += p;
    EXPECT_NEAR(sum, 1.0, 1e-14);
    Rng a(3), b(3);
    std::vector<Real> probs(5);
    policy->sample(prefs, probs, a);
    b.uniform();
    EXPECT_EQ(a.next_u64(), b.next_u64());
  }
}

TEST(Policies, RejectBadParametersAndSizes) {
  EXPECT_THAT([] { GreedyPolicy p(0); }, ThrowsMessage<InvalidParameter>(HasSubstr("Policy: actions = 0: expected an integer >= 1")));
  EXPECT_THAT([] { EpsilonGreedyPolicy p(3, 1.5); },
              ThrowsMessage<InvalidParameter>(HasSubstr("EpsilonGreedyPolicy: epsilon = 1.5: expected a value in [0, 1]")));
  EXPECT_THAT([] { GibbsPolicy p(3, 0); },
              ThrowsMessage<InvalidParameter>(HasSubstr("GibbsPolicy: temperature = 0: expected a finite value > 0")));
  EXPECT_THAT([] { PerturbedGibbsPolicy p(3, -0.1); },
              ThrowsMessage<InvalidParameter>(HasSubstr("PerturbedGibbsPolicy: probability = -0.1: expected a value in [0, 1]")));
  EXPECT_THAT([] { PerturbedGibbsPolicy p(3, 0.01, std::numeric_limits<Real>::infinity()); },
              ThrowsMessage<InvalidParameter>(HasSubstr("PerturbedGibbsPolicy: beta = inf: expected a finite value")));
  EXPECT_THAT([] { FixedPolicy p(std::vector<Real>{0.5, -0.5}); },
              ThrowsMessage<InvalidParameter>(HasSubstr("FixedPolicy: distribution[1] = -0.5: expected a finite value >= 0")));
  EXPECT_THAT([] { FixedPolicy p(std::vector<Real>{0, 0}); },
              ThrowsMessage<InvalidParameter>(HasSubstr("FixedPolicy: sum of distribution = 0: expected a finite value > 0")));
  EXPECT_THAT([] { FixedPolicy p(std::vector<Real>{}); },
              ThrowsMessage<InvalidParameter>(HasSubstr("FixedPolicy: actions = 0: expected an integer >= 1")));
  GibbsPolicy gibbs(3);
  std::vector<Real> probs(3);
  EXPECT_THAT([&] { gibbs.probabilities(std::vector<Real>{1, 2}, probs); },
              ThrowsMessage<InvalidParameter>(HasSubstr("Policy::probabilities: preferences size = 2: expected 3")));
}

}  // namespace
}  // namespace horde
