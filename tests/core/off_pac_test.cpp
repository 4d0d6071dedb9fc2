#include "core/learners/off_pac.h"

#include <cmath>

#include "core/check.h"
#include "core/rng.h"
#include "learner_test_data.h"

namespace horde {
namespace {

using test::episode_features;
using test::episode_transitions;
using test::expect_near_all;
using test::features;
using testing::HasSubstr;
using testing::ThrowsMessage;

OffPACParams params(ActorTraceDecay decay = ActorTraceDecay::gamma_lambda) {
  OffPACParams p;
  p.critic_memory = 4;
  p.actor_state_memory = 2;
  p.actions = 3;
  p.alpha_v = 0.1;
  p.alpha_w = 0.05;
  p.alpha_u = 0.2;
  p.critic_trace.threshold = 0;
  p.actor_trace.threshold = 0;
  p.actor_decay = decay;
  return p;
}

const std::vector<Real> kU0 = {0.2, -0.1, 0.4, 0.3, 0, -0.3};  // rows (feature) of 3 actions

std::vector<SparseVector> actor_features() {
  return {features({{0, 1}}), features({{0, 0.5}, {1, 1}}), features({{1, 2}})};
}

// Runs the 3-step episode: critic features φ0..φ3, actor features ψ0..ψ2, actions 2, 0, 1
// taken with π_b = .5, .25, .4.
void run_episode(OffPAC& ac) {
  const auto phi = episode_features();
  const auto psi = actor_features();
  const auto t = episode_transitions();
  const Index actions[] = {2, 0, 1};
  const Real behaviour[] = {0.5, 0.25, 0.4};
  for (int k = 0; k < 3; ++k) ac.update(phi[k], phi[k + 1], psi[k], actions[k], behaviour[k], t[k]);
}

TEST(OffPAC, GibbsPolicyIsTheStableSoftmaxOfThePreferences) {
  OffPAC ac(params());
  ac.set_actor_weights(kU0);
  std::vector<Real> prefs(3), pi(3);
  ac.preferences(features({{0, 0.5}, {1, 1}}), prefs);
  expect_near_all(prefs, {0.4, -0.05, -0.1});  // .5·(.2, -.1, .4) + (.3, 0, -.3)
  ac.policy(features({{0, 0.5}, {1, 1}}), pi);
  const double z = std::exp(0.4) + std::exp(-0.05) + std::exp(-0.1);
  expect_near_all(pi, {std::exp(0.4) / z, std::exp(-0.05) / z, std::exp(-0.1) / z}, 1e-15);
  // Huge preferences do not overflow.
  std::vector<Real> big(6, 0);
  big[0] = 1000;
  big[1] = 999;
  ac.set_actor_weights(big);
  ac.policy(features({{0, 1}}), pi);
  const double z2 = 1 + std::exp(-1.0) + std::exp(-1000.0);
  expect_near_all(pi, {1 / z2, std::exp(-1.0) / z2, 0}, 1e-15);
}

// Paper Algorithm 2 by hand, actor decay γ(S_t)λ(S_t). Step 0: ψ0 = e_0, prefs (.2, -.1, .4),
// π = softmax, A = 2, ρ = π(2)/.5; the critic is GTD(λ) with this ρ; the actor gradient is
// ψ(s, A) − Σ_b π(b)ψ(s, b) = (−π0, −π1, 1 − π2, 0, 0, 0).
TEST(OffPAC, ThreeHandComputedStepsOfCriticAndActor) {
  OffPAC ac(params());
  ac.set_actor_weights(kU0);
  const auto phi = episode_features();
  const auto psi = actor_features();
  const auto t = episode_transitions();
  EXPECT_NEAR(ac.update(phi[0], phi[1], psi[0], 2, 0.5, t[0]), 0.8, 1e-12);
  EXPECT_NEAR(ac.last_rho(), 0.8246533711591567, 1e-12);
  expect_near_all(test::dense_trace(ac.critic_trace(), 4), {0.6597226969273254, 0.3298613484636627, 0, 0});
  expect_near_all(ac.critic_weights(), {0.052777815754186025, 0.026388907877093012, 0, 0});
  expect_near_all(ac.correction_weights(), {0.026388907877093012, 0.013194453938546506, 0, 0});
  expect_near_all(test::dense_trace(ac.actor_trace(), 6),
                  {-0.27839022714691725, -0.20623655273015848, 0.48462677987707575, 0, 0, 0});
  expect_near_all(ac.actor_weights(),
                  {0.15545756365649327, -0.13299784843682536, 0.4775402847803321, 0.3, 0, -0.3});
  EXPECT_NEAR(ac.update(phi[1], phi[2], psi[1], 0, 0.25, t[1]), -0.026388907877093068, 1e-12);
  EXPECT_NEAR(ac.last_rho(), 1.749760751374922, 1e-12);
  expect_near_all(ac.critic_weights(),
                  {0.05113285601387979, 0.020949000479441298, -0.010980820430650028, -0.0017459653756528343});
  expect_near_all(test::dense_trace(ac.actor_trace(), 6),
                  {0.22912974157081092, -0.44030484668082365, 0.21117510511001272, 0.9843450796118891,
                   -0.4908758978582637, -0.4934691817536254});
  EXPECT_NEAR(ac.update(phi[2], phi[3], psi[2], 1, 0.4, t[2]), 3.012726785806303, 1e-12);
  EXPECT_NEAR(ac.last_rho(), 0.7478779150527123, 1e-12);
  expect_near_all(ac.critic_weights(),
                  {0.10731318847464116, 0.2067382320742115, 0.4170749016577429, 0.11091162598396104});
  expect_near_all(ac.correction_weights(),
                  {0.05365659423732058, 0.10270939334017842, 0.20838783176891085, 0.05662563932587459});
  expect_near_all(ac.actor_weights(), {0.19554939459879978, -0.21003990921508686, 0.5144905146162871,
                                       -0.011441466458682992, 0.5457568340208815, -0.5343153675621986});
  EXPECT_NEAR(ac.predict(phi[2]), 0.4170749016577429 + 0.11091162598396104, 1e-12);
}

TEST(OffPAC, ActorTraceDecayOptions) {
  // The paper's γ(S_t)λ(S_{t+1}).
  OffPAC next(params(ActorTraceDecay::gamma_lambda_next));
  next.set_actor_weights(kU0);
  run_episode(next);
  expect_near_all(next.actor_weights(), {0.20322035234609792, -0.2043571239458088, 0.5011367715997108,
                                         -0.011441466458682992, 0.5457568340208815, -0.5343153675621986});
  // RLLib's λ alone.
  OffPAC rllib(params(ActorTraceDecay::lambda_only));
  rllib.set_actor_weights(kU0);
  run_episode(rllib);
  expect_near_all(rllib.actor_weights(), {0.19944364832612554, -0.23464560547263474, 0.5352019571465092,
                                          0.0329161118356221, 0.5236364754972015, -0.5565525873328238});
  // A constant actor λ = .3 with the default γλ.
  OffPACParams p = params();
  p.actor_lambda = 0.3;
  OffPAC constant(p);
  constant.set_actor_weights(kU0);
  run_episode(constant);
  expect_near_all(constant.actor_weights(), {0.19255901098882233, -0.1682702312806525, 0.4757112202918302,
                                             -0.08241359172957113, 0.5811494076587694, -0.49873581592919825});
}

// update() reuses the preferences of a preferences() call just before it only when they are of
// the same ψ and u has not changed: an agent asking first (sometimes for another state, once
// with the same vector refilled, once around new weights) learns bit for bit what one that
// never asks learns, also when it updates twice from one state.
TEST(OffPAC, UpdateAfterPreferencesLearnsWhatUpdateAloneLearns) {
  OffPACParams p = params();
  p.critic_memory = 40;
  p.actor_state_memory = 20;
  p.alpha_u = 0.05;
  p.actor_trace.cap = 25;  // below 3 actions × 10 features: the cap at work too
  OffPAC asking(p), silent(p);
  Rng rng(5);
  auto random_features = [&](Index memory) {
    SparseVector v(10);
    for (Index k = 0; k < 10; ++k) v.push(static_cast<Index>(rng.below(memory)), static_cast<Real>(rng.uniform(0.5, 1.5)));
    return v;
  };
  std::vector<Real> prefs(3), probs(3);
  SparseVector psi = random_features(20);
  for (int t = 0; t < 300; ++t) {
    const SparseVector phi = random_features(40), phi_next = random_features(40);
    const SparseVector other = random_features(20);
    if (t % 7 == 3) {
      asking.preferences(other, prefs);  // another state: no reuse
    } else if (t % 7 == 5) {
      asking.preferences(psi, prefs);
      psi = random_features(20);  // the same vector refilled before the update: no reuse
    } else {
      asking.policy(psi, probs);
    }
    if (t == 151) {  // (151 % 7 == 4: the call was for psi)
      std::vector<Real> u(60);
      for (Real& x : u) x = static_cast<Real>(rng.uniform(-0.5, 0.5));
      asking.set_actor_weights(u);  // after the call: the cached preferences are stale
      silent.set_actor_weights(u);
    }
    Transition tr;
    tr.gamma = tr.gamma_next = 0.9;
    tr.lambda = tr.lambda_next = 0.7;
    tr.reward = static_cast<Real>(rng.normal(0, 1));
    const Index action = static_cast<Index>(rng.below(3));
    const Real da = asking.update(phi, phi_next, psi, action, 0.4, tr);
    const Real ds = silent.update(phi, phi_next, psi, action, 0.4, tr);
    ASSERT_EQ(da, ds) << "step " << t;
    ASSERT_EQ(asking.last_rho(), silent.last_rho()) << "step " << t;
    if (t % 11 == 0) {  // a second update from the same state: u has changed since the call
      ASSERT_EQ(asking.update(phi, phi_next, psi, action, 0.4, tr), silent.update(phi, phi_next, psi, action, 0.4, tr));
      ASSERT_EQ(asking.last_rho(), silent.last_rho()) << "step " << t;
    }
    psi = random_features(20);
  }
  const auto ua = asking.actor_weights(), us = silent.actor_weights();
  ASSERT_EQ(ua.size(), us.size());
  for (std::size_t i = 0; i < ua.size(); ++i) EXPECT_EQ(ua[i], us[i]) << i;
}

TEST(OffPAC, RejectsBadParametersAndInputs) {
  auto with = [](auto change) {
    OffPACParams p = params();
    change(p);
    return [p] { OffPAC ac(p); };
  };
  EXPECT_THAT(with([](OffPACParams& p) { p.alpha_u = 0; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("OffPAC: alpha_u = 0: expected a finite value > 0")));
  EXPECT_THAT(with([](OffPACParams& p) { p.actions = 0; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("OffPAC: actions = 0: expected an integer >= 1")));
  EXPECT_THAT(with([](OffPACParams& p) { p.critic_memory = 0; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("OffPAC: critic_memory = 0: expected an integer >= 1")));
  EXPECT_THAT(with([](OffPACParams& p) { p.actor_lambda = 1.5; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("OffPAC: actor_lambda = 1.5: expected a value in [0, 1]")));
  EXPECT_THAT(with([](OffPACParams& p) { p.actor_trace.cap = 0; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("OffPAC actor trace: cap = 0")));
  OffPAC ac(params());
  const auto phi = episode_features();
  const SparseVector psi = features({{0, 1}});
  EXPECT_THAT([&] { ac.update(phi[0], phi[1], psi, 0, 1.5, Transition{}); },
              ThrowsMessage<InvalidParameter>(HasSubstr("OffPAC::update: behaviour_prob = 1.5: expected a probability in (0, 1]")));
  EXPECT_THAT([&] { ac.update(phi[0], phi[1], features({{2, 1}}), 0, 0.5, Transition{}); },
              ThrowsMessage<std::out_of_range>(HasSubstr("OffPAC::update: psi has index 2 >= memory 2")));
}

}  // namespace
}  // namespace horde
