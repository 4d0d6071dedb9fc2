// The Horde runtime: a compiled model stepped on an environment. Demons learned through the
// runtime's banks must match reference learners fed the same stream by hand; results must not
// depend on the thread count; bad blueprints must be rejected with every problem listed;
// Hordes that share weights (parameter sharing) see each other's updates exactly.
#include "tests/core/blueprint_helpers.h"
#include "core/horde/horde.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/environments/mountain_car.h"
#include "core/environments/random_walk.h"
#include "core/learners/gq_lambda.h"
#include "core/learners/gtd_lambda.h"
#include "core/learners/td_lambda.h"
#include "tests/core/reference_gtd.h"

namespace horde {
namespace {

using testing::policy;

SignalDecl constant(std::string name, double value) { return SignalDecl{std::move(name), value, nullptr}; }

DemonDecl prediction(std::string name, LearnerKind kind, std::string target, std::string lambda, double alpha) {
  DemonDecl d;
  d.name = std::move(name);
  d.learner = kind;
  d.alpha = alpha;
  d.alpha_w = kind == LearnerKind::gtd ? 0.01 : 0;
  d.trace = TraceParams{1000, 0, TraceKind::accumulating};
  d.features = "tabular";
  d.target = std::move(target);
  d.reward = "reward";
  d.z = "zero";
  d.gamma = "one";
  d.lambda = std::move(lambda);
  d.interest = "one";
  return d;
}

// A 5-state random walk with behaviour 0.5/0.5 and a target that goes left with 0.3.
HordeBlueprint random_walk_blueprint() {
  HordeBlueprint b;
  b.signals = {constant("zero", 0), constant("one", 1), constant("half", 0.5), constant("lambda9", 0.9)};
  b.features = {{"tabular", std::make_shared<OneHotFeatureMap>(0, 7)}};
  PolicyDecl behave = policy("behave", PolicyKind::fixed, {0.5, 0.5});
  PolicyDecl target = policy("target", PolicyKind::fixed, {0.3, 0.7});
  b.policies = {behave, target};
  b.behaviour = "behave";
  b.demons = {prediction("gtd_half", LearnerKind::gtd, "target", "half", 0.05),
              prediction("gtd_nine", LearnerKind::gtd, "target", "lambda9", 0.03),
              prediction("gtd_nine_b", LearnerKind::gtd, "target", "lambda9", 0.02),
              prediction("td_half", LearnerKind::td, "behave", "half", 0.05)};
  return b;
}

TEST(Horde, CompilesDemonsIntoBanksAndColumns) {
  RandomWalk env;
  HordeModel model(random_walk_blueprint(), env.signals(), env.num_actions());
  ASSERT_EQ(model.banks().size(), 2u);  // gtd and td over the same features
  const CompiledBank& gtd = model.banks()[0];
  EXPECT_EQ(gtd.columns.size(), 2u);    // λ = 0.5 and λ = 0.9
  EXPECT_EQ(gtd.column_sizes, (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(model.signal_names()[1], "reward");
  EXPECT_EQ(model.find_demon("td_half"), 3u);
}

// Also RUPEE: through the runtime (banks' shared trace columns, a solo GQ demon's φ(S,A)) it
// equals the reference monitor fed the reference learners' δ, φ and traces.
TEST(Horde, BankedDemonsMatchReferenceLearnersOnTheSameStream) {
  HordeBlueprint b = random_walk_blueprint();
  DemonDecl q = prediction("gq_half", LearnerKind::gq, "target", "half", 0.05);
  q.alpha_w = 0.01;
  b.demons.push_back(q);
  RandomWalk env;
  HordeModel model(b, env.signals(), env.num_actions());
  Horde horde(model, env, 42);
  horde.monitor_rupee();
  horde.start();
  const TraceParams trace{1000, 0, TraceKind::accumulating};
  GTDLambda half({7, 0.05, 0.01, trace}), nine({7, 0.03, 0.01, trace}), nine_b({7, 0.02, 0.01, trace});
  TDLambda td({7, 0.05, trace});
  GQLambda gq({7, 2, 0.05, 0.01, trace});
  Rupee half_rupee({7, 0.05, {}, {}, 100000}), td_rupee({7, 0.05, {}, {}, 100000}), gq_rupee({14, 0.05, {}, {}, 100000});
  SparseVector phi(1), next(1), phi_sa(1);
  const Real target_prob[2] = {0.3, 0.7};
  Real early_rupee = 0;
  for (int t = 0; t < 3000; ++t) {
    phi.clear();
    phi.push(static_cast<Index>(horde.signals()[0]));
    const Index a = horde.action();
    horde.step();
    const TimeStep& ts = horde.last_step();
    next.clear();
    next.push(static_cast<Index>(horde.arrived_signals()[0]));
    Transition tr;
    tr.rho = target_prob[a] / 0.5;
    tr.reward = ts.reward;
    tr.gamma_next = ts.terminal() ? 0 : 1;
    tr.lambda = tr.lambda_next = 0.5;
    const Real half_delta = half.update(phi, next, tr);
    EXPECT_NEAR(horde.report(0).delta, half_delta, 1e-12);
    const Real gq_delta = gq.update(phi, a, target_prob, next, tr);
    EXPECT_NEAR(horde.report(4).delta, gq_delta, 1e-12);
    Transition on = tr;
    on.rho = 1;
    const Real td_delta = td.update(phi, next, on);
    EXPECT_NEAR(horde.report(3).delta, td_delta, 1e-12);
    tr.lambda = tr.lambda_next = 0.9;
    EXPECT_NEAR(horde.report(1).delta, nine.update(phi, next, tr), 1e-12);
    EXPECT_NEAR(horde.report(2).delta, nine_b.update(phi, next, tr), 1e-12);
    phi_sa.clear();
    phi_sa.push(phi.index(0) * 2 + a);
    ASSERT_NEAR(horde.report(0).rupee, half_rupee.update(half_delta, phi, half.trace()), 1e-9) << "step " << t;
    ASSERT_NEAR(horde.report(3).rupee, td_rupee.update(td_delta, phi, td.trace()), 1e-9) << "step " << t;
    ASSERT_NEAR(horde.report(4).rupee, gq_rupee.update(gq_delta, phi_sa, gq.trace()), 1e-9) << "step " << t;
    if (t == 100) early_rupee = horde.report(0).rupee;
    if (ts.last()) {
      for (auto* l : {&half, &nine, &nine_b}) l->start_episode();
      td.start_episode();
      gq.start_episode();
    }
  }
  EXPECT_GT(horde.episodes(), 100u);
  EXPECT_LT(horde.report(0).rupee, early_rupee / 2);  // RUPEE falls as GTD(λ) learns
  // The target goes right with 0.7: v_π of the middle state of the 5-state walk is well above
  // the behaviour's 0.5; the on-policy TD demon estimates the behaviour's 0.5.
  SparseVector middle(1);
  middle.push(3);
  EXPECT_GT(half.predict(middle), 0.6);
  EXPECT_NEAR(td.predict(middle), 0.5, 0.1);
}

TEST(Horde, RupeeRefusesWhatWouldNotFitInMemory) {
  RandomWalk env;
  HordeModel model(random_walk_blueprint(), env.signals(), env.num_actions());
  Horde horde(model, env, 1);
  EXPECT_EQ(Horde::rupee_bytes(model), 4 * 2 * sizeof(Real) * 7);  // 4 demons, h and d̄ of 7 weights each
  try {
    horde.monitor_rupee(Horde::rupee_bytes(model) - 1);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "RUPEE for 4 demons needs " + std::to_string(Horde::rupee_bytes(model)) +
                                         " bytes (two vectors of the weight size per demon), more than " +
                                         std::to_string(Horde::rupee_bytes(model) - 1) +
                                         ": leave rupee out of run.log.metrics");
  }
  EXPECT_FALSE(horde.monitors_rupee());
  horde.monitor_rupee(Horde::rupee_bytes(model));
  EXPECT_TRUE(horde.monitors_rupee());
}

TEST(Horde, ResultsAreBitIdenticalForAnyThreadCount) {
  HordeBlueprint b = random_walk_blueprint();
  for (int k = 0; k < 8200; ++k)  // enough demons for the GTD bank to be split in two
    b.demons.push_back(prediction("extra" + std::to_string(k), LearnerKind::gtd, "target",
                                  k % 2 ? "half" : "lambda9", 0.001 * (1 + k % 7)));
  RandomWalk env1, env2;
  HordeModel model(b, env1.signals(), env1.num_actions());
  Horde one(model, env1, 7, 1), two(model, env2, 7, 2);
  ASSERT_EQ(one.bank_parts(0), 1u);
  ASSERT_EQ(two.bank_parts(0), 2u);  // 8203 GTD demons: two parts of at least 4096
  ASSERT_EQ(two.bank_parts(1), 1u);  // one TD demon: whole
  one.monitor_rupee();  // RUPEE runs on the pool too
  two.monitor_rupee();
  one.start();
  two.start();
  for (int t = 0; t < 300; ++t) {
    one.step();
    two.step();
  }
  for (Index d = 0; d < model.demons().size(); ++d) {
    ASSERT_EQ(one.report(d).prediction, two.report(d).prediction) << model.demons()[d].decl.name;
    ASSERT_EQ(one.report(d).delta, two.report(d).delta);
    ASSERT_EQ(one.report(d).rupee, two.report(d).rupee);
  }
}

TEST(Horde, ReportsEveryBadReference) {
  HordeBlueprint b = random_walk_blueprint();
  b.demons[0].features = "tabulr";
  b.demons[1].target = "nobody";
  b.demons[2].lambda = "";
  b.demons[3].target = "target";  // td is on-policy
  b.demons.push_back(b.demons[1]);  // duplicate name
  b.policies[1].distribution = {0.3, 0.6};
  RandomWalk env;
  try {
    HordeModel model(b, env.signals(), env.num_actions());
    FAIL() << "compiled a bad blueprint";
  } catch (const ModelErrors& e) {
    std::vector<std::string> lines;
    for (const auto& err : e.errors()) lines.push_back(err.item + " (" + err.field + "): " + err.message);
    EXPECT_EQ(lines, (std::vector<std::string>{
                         "demon 'gtd_nine' (name): declared more than once",
                         "demon 'gtd_half' (answer.features): unknown feature map 'tabulr' (known: 'tabular')",
                         "demon 'gtd_nine' (question.target): unknown policy 'nobody' (known: 'behave', 'target')",
                         "demon 'gtd_nine_b' (answer.lambda): missing signal",
                         "demon 'gtd_nine' (question.target): unknown policy 'nobody' (known: 'behave', 'target')",
                         "policy 'target' (distribution): expected non-negative probabilities summing to 1",
                         "demon 'td_half' (question.target): a td demon is on-policy: its target must be the "
                         "behaviour 'behave' (use gtd for another target)",
                     }));
  }
}

TEST(Horde, TdTargetMustBeTheBehaviour) {
  HordeBlueprint b = random_walk_blueprint();
  b.demons = {prediction("td", LearnerKind::td, "target", "half", 0.1)};
  RandomWalk env;
  try {
    HordeModel model(b, env.signals(), env.num_actions());
    FAIL();
  } catch (const ModelErrors& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(e.errors()[0].message,
              "a td demon is on-policy: its target must be the behaviour 'behave' (use gtd for another target)");
  }
}

TEST(Horde, DivergenceNamesTheDemonAndWhereItWasDeclared) {
  HordeBlueprint b = random_walk_blueprint();
  b.demons = {prediction("wild", LearnerKind::td, "behave", "one", 1e30)};
  b.demons[0].origin = "configs/wild.yaml:7";
  b.demons[0].reward = "huge";
  b.signals.push_back(constant("huge", 1e30));
  RandomWalk env;
  HordeModel model(b, env.signals(), env.num_actions());
  Horde horde(model, env, 1);
  horde.start();
  try {
    for (int t = 0; t < 100; ++t) horde.step();
    FAIL() << "no divergence reported";
  } catch (const DivergenceError& e) {
    EXPECT_EQ(e.demon(), "wild");
    EXPECT_NE(std::string(e.what()).find("demon 'wild' (declared at configs/wild.yaml:7) diverged at step"),
              std::string::npos)
        << e.what();
  }
}

// Driven from outside (one Horde per soccer agent): handed the time steps of an environment
// it does not own, a Horde learns exactly what the self-driven one learns from the same
// environment, bit for bit, episode boundaries included (begin() clears the traces as the
// self-driven reset does).
TEST(Horde, ExternalSteppingEqualsTheSelfDrivenStep) {
  RandomWalk own_env, fed_env;
  HordeModel model(random_walk_blueprint(), own_env.signals(), own_env.num_actions());
  Horde self_driven(model, own_env, 7, 1), driven(model, 7, 1);
  self_driven.start();
  driven.begin(fed_env.reset(7));
  std::uint64_t episodes = 0;
  for (int t = 0; t < 500; ++t) {
    ASSERT_EQ(driven.action(), self_driven.action()) << "step " << t;
    const TimeStep& ts = fed_env.step(driven.action());
    driven.step(ts);
    self_driven.step();
    for (Index d = 0; d < model.demons().size(); ++d) {
      ASSERT_EQ(driven.report(d).prediction, self_driven.report(d).prediction) << "step " << t;
      ASSERT_EQ(driven.report(d).delta, self_driven.report(d).delta) << "step " << t;
    }
    ASSERT_EQ(driven.in_episode(), !ts.last());
    if (ts.last()) {
      ++episodes;
      driven.begin(fed_env.reset());
    }
  }
  EXPECT_GT(episodes, 10u);  // the walk ends every few steps: many boundaries were crossed
  EXPECT_EQ(driven.episodes(), self_driven.episodes());
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(driven.weight(0, i), self_driven.weight(0, i));
}

TEST(Horde, ExternalSteppingRefusesStepsOutsideAnEpisode) {
  RandomWalk env;
  HordeModel model(random_walk_blueprint(), env.signals(), env.num_actions());
  Horde driven(model, 3, 1);
  EXPECT_THROW(driven.step(env.reset(1)), std::logic_error);  // no begin() yet
  EXPECT_THROW(driven.start(), std::logic_error);             // no environment of its own
  const std::vector<double> two_signals = {1, 2};
  TimeStep wrong;
  wrong.observation = two_signals;
  EXPECT_THROW(driven.begin(wrong), std::invalid_argument);  // the model has one signal
  driven.begin(env.reset(1));
  TimeStep first = env.reset();
  EXPECT_THROW(driven.step(first), std::logic_error);  // a first step must go to begin()
}

// initial_value: every prediction starts at the value (each weight = value / active features),
// for banked and solo demons alike; with initial_weights as well it is refused.
TEST(Horde, InitialValueStartsEveryPredictionThere) {
  RandomWalk env;
  HordeBlueprint b = random_walk_blueprint();
  b.demons[0].initial_value = -2.5;  // a banked GTD demon
  DemonDecl q = prediction("q", LearnerKind::gq, "target", "half", 0.05);
  q.initial_value = 4;  // a solo action-value demon
  b.demons.push_back(q);
  HordeModel model(b, env.signals(), env.num_actions());
  Horde horde(model, env, 1);
  horde.start();
  EXPECT_EQ(horde.predict(0), Real(-2.5));
  EXPECT_EQ(horde.predict(model.find_demon("q")), Real(4));
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(horde.weight(0, i), Real(-2.5));  // one-hot: one active feature
  EXPECT_EQ(horde.predict(1), Real(0));  // the others are untouched
  b.demons[0].initial_weights.assign(7, 1.0);
  try {
    HordeModel both(b, env.signals(), env.num_actions());
    FAIL() << "initial_weights and initial_value together were accepted";
  } catch (const ModelErrors& e) {
    EXPECT_NE(std::string(e.what()).find("give initial_weights or initial_value, not both"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace horde

namespace horde {
namespace {

// A time step of the random walk at `state` (the first of an episode when first).
TimeStep walk_step(const std::vector<double>& observation, StepType type, double reward = 0) {
  TimeStep ts;
  ts.observation = observation;
  ts.type = type;
  ts.reward = reward;
  ts.discount = type == StepType::last ? 0 : 1;
  return ts;
}

// One turn of a Horde that shares weights: begin_turn, the step, end_turn.
void turn(Horde& h, const TimeStep& ts) {
  h.begin_turn();
  if (ts.first()) {
    h.begin(ts);
  } else {
    h.step(ts);
  }
  h.end_turn();
}

// Parameter sharing, by hand: two agents in state 3, each rewarded 1 for staying there. TD(λ)
// with one-hot features and α = 0.05: agent A's δ = 1 moves v_3 from 0 to 0.05; agent B, whose
// turn follows in the same decision point, predicts v_3 = 0.05 (A's update), its δ is
// 1 + 0.05 − 0.05 = 1, and v_3 becomes 0.1 for both. Independent agents each see only their
// own update: B predicts 0, and each ends with v_3 = 0.05.
TEST(Horde, SharedWeightsShowEachAgentTheUpdatesOfTheOthers) {
  RandomWalk env;
  HordeModel model(random_walk_blueprint(), env.signals(), env.num_actions());
  const Index td = model.find_demon("td_half");
  const std::vector<double> in_three = {3};
  const TimeStep first = walk_step(in_three, StepType::first), stay = walk_step(in_three, StepType::mid, 1);
  for (bool sharing : {true, false}) {
    Horde a(model, 1, 1), b(model, 2, 1);
    if (sharing) b.share_weights_of(a);
    EXPECT_EQ(b.shares_weights(), sharing);
    turn(a, first);
    turn(b, first);
    turn(a, stay);
    turn(b, stay);
    EXPECT_EQ(a.report(td).prediction, Real(0));
    EXPECT_NEAR(a.report(td).delta, 1, 1e-6);
    EXPECT_NEAR(b.report(td).prediction, sharing ? 0.05 : 0, 1e-7) << "sharing " << sharing;
    EXPECT_NEAR(b.report(td).delta, 1, 1e-6);
    EXPECT_NEAR(a.weight(td, 3), sharing ? 0.1 : 0.05, 1e-7) << "sharing " << sharing;
    EXPECT_NEAR(b.weight(td, 3), sharing ? 0.1 : 0.05, 1e-7) << "sharing " << sharing;
  }
  Horde a(model, 1, 1), owner(model, 3, 1);
  HordeModel other(random_walk_blueprint(), env.signals(), env.num_actions());
  Horde stranger(other, 4, 1);
  EXPECT_THROW(stranger.share_weights_of(a), std::invalid_argument);  // another model
  a.begin(first);
  EXPECT_THROW(a.share_weights_of(owner), std::logic_error);  // after the first step
}

// Parameter sharing is exact over many steps: two agents walking their own random walks take
// turns on one set of weights, and every GTD(λ) demon's weights follow a plain reference
// (dense shared v and w, each agent its own eager trace: tests/core/reference_gtd.h) to
// rounding, through episode ends, while the banks keep their updates lazily in between.
TEST(Horde, SharedWeightsFollowASequentialReference) {
  RandomWalk env_a, env_b;
  HordeModel model(random_walk_blueprint(), env_a.signals(), env_a.num_actions());
  Horde a(model, 1, 1), b(model, 2, 1);
  b.share_weights_of(a);
  struct Agent {
    Horde& horde;
    RandomWalk& env;
    std::uint64_t seed;
  };
  std::vector<Agent> agents = {{a, env_a, 11}, {b, env_b, 12}};
  const std::vector<std::string> names = {"gtd_half", "gtd_nine", "gtd_nine_b"};
  const double lambdas[] = {0.5, 0.9, 0.9}, alphas[] = {0.05, 0.03, 0.02};
  std::vector<test::Dense> v(3, test::Dense(7, 0)), w(3, test::Dense(7, 0));  // the shared weights
  std::vector<std::vector<test::ReferenceGTD>> reference(2);                   // per agent, per demon
  for (auto& per_agent : reference)
    for (std::size_t d = 0; d < 3; ++d) {
      GTDLambdaParams p;
      p.memory = 7;
      p.alpha_v = static_cast<Real>(alphas[d]);
      p.alpha_w = Real(0.01);
      p.trace = TraceParams{1000, 0, TraceKind::accumulating};
      per_agent.emplace_back(p);
    }
  std::vector<double> state(2, 0);
  for (std::size_t k = 0; k < 2; ++k) {
    const TimeStep& ts = agents[k].env.reset(agents[k].seed);
    state[k] = ts.observation[0];
    turn(agents[k].horde, ts);
  }
  const Real target[] = {0.3, 0.7};
  std::uint64_t episodes = 0;
  for (int round = 0; round < 400; ++round)
    for (std::size_t k = 0; k < 2; ++k) {
      Agent& ag = agents[k];
      const Index action = ag.horde.action();
      const TimeStep& ts = ag.env.step(action);
      SparseVector phi(1), phi_next(1);
      phi.push(static_cast<Index>(state[k]), 1);
      phi_next.push(static_cast<Index>(ts.observation[0]), 1);
      Transition t;
      t.rho = target[action] / Real(0.5);
      t.interest = 1;
      t.gamma = 1;
      t.reward = static_cast<Real>(ts.reward);
      t.gamma_next = ts.last() ? 0 : 1;
      for (std::size_t d = 0; d < 3; ++d) {
        t.lambda = t.lambda_next = static_cast<Real>(lambdas[d]);
        test::ReferenceGTD& r = reference[k][d];
        std::swap(r.v, v[d]);  // the agent's turn on the shared weights
        std::swap(r.w, w[d]);
        r.update(phi, phi_next, t);
        std::swap(r.v, v[d]);
        std::swap(r.w, w[d]);
      }
      turn(ag.horde, ts);
      state[k] = ts.observation[0];
      if (ts.last()) {
        ++episodes;
        const TimeStep& again = ag.env.reset();
        state[k] = again.observation[0];
        for (auto& r : reference[k]) r.e.clear();
        turn(ag.horde, again);
      }
      for (std::size_t d = 0; d < 3; ++d) {
        const Index id = model.find_demon(names[d]);
        for (std::size_t i = 0; i < 7; ++i) {
          ASSERT_NEAR(a.weight(id, i), v[d][i], 1e-4 * (1 + std::abs(v[d][i]))) << names[d] << " round " << round;
          ASSERT_EQ(a.weight(id, i), b.weight(id, i));
        }
      }
    }
  EXPECT_GT(episodes, 20u);
  EXPECT_GT(std::abs(v[0][3]), 0.01);  // the weights moved: the comparison is not of zeros
}

}  // namespace
}  // namespace horde
