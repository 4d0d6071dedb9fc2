// Checkpoints: the archive format rejects truncated, foreign and corrupted files with a clear
// message; every stateful piece (banks eager and lazy, solo GQ, Greedy-GQ and Off-PAC
// demons, monitors, environments, the behaviour's stream) round-trips so that a Horde run
// 2N steps straight equals one run N steps, saved, loaded into a fresh Horde (and a fresh
// environment, with another thread count) and run N more: every report and weight bit for bit.
#include "core/horde/state_archive.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <unistd.h>

#include "core/banks/prediction_bank.h"
#include "core/environments/baird_counterexample.h"
#include "core/environments/continuous_grid_world.h"
#include "core/environments/mountain_car.h"
#include "core/environments/random_walk.h"
#include "core/horde/horde.h"
#include "tests/core/blueprint_helpers.h"

namespace horde {
namespace {

namespace fs = std::filesystem;
using testing::policy;

// A fresh temporary folder per test.
class Checkpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("horde_checkpoint_" + std::to_string(getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path at(const std::string& name) const { return dir_ / name; }
  fs::path dir_;
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "(no CheckpointError)";
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
}

// ---- the archive ----

TEST_F(Checkpoint, ArchiveRoundTripsEveryKindOfValue) {
  Rng rng = Rng::stream(5, "x");
  rng.normal();  // leaves a spare normal in the state
  std::vector<Real> sparse(5000, 0);
  sparse[3] = 1.5;
  sparse[4999] = -2;
  ZeroedArray<float> zeroed(100000);
  zeroed[70000] = 3;
  {
    StateWriter out(at("a.bin"), 42);
    out.section("test");
    out.io(std::uint32_t{7});
    out.io(-0.0);
    out.io(true);
    out.io(std::string("hello"));
    out.io(std::vector<std::uint16_t>{1, 2, 3});
    out.io(rng);
    out.sparse(sparse);
    out.io(zeroed);
    out.commit();
  }
  EXPECT_FALSE(fs::exists(at("a.bin.tmp")));
  StateReader in(at("a.bin"), 42);
  in.section("test");
  std::uint32_t u = 0;
  double d = 1;
  bool b = false;
  std::string s;
  std::vector<std::uint16_t> v;
  Rng r;
  std::vector<Real> sparse_back(5000, 9);
  ZeroedArray<float> zeroed_back(100000);
  zeroed_back[5] = 1;  // overwritten: a loaded array holds exactly the saved values
  in.io(u);
  in.io(d);
  in.io(b);
  in.io(s);
  in.io(v);
  in.io(r);
  in.sparse(sparse_back);
  in.io(zeroed_back);
  in.finish();
  EXPECT_EQ(u, 7u);
  EXPECT_TRUE(std::signbit(d));
  EXPECT_TRUE(b);
  EXPECT_EQ(s, "hello");
  EXPECT_EQ(v, (std::vector<std::uint16_t>{1, 2, 3}));
  for (int k = 0; k < 5; ++k) EXPECT_EQ(r.normal(), rng.normal());
  EXPECT_EQ(sparse_back, sparse);
  EXPECT_EQ(zeroed_back[70000], 3.0f);
  EXPECT_EQ(zeroed_back[5], 0.0f);
  // Only non-zero blocks are stored: the 5000-value vector costs two blocks, the 400 kB array one page.
  EXPECT_LT(fs::file_size(at("a.bin")), 2 * 1024 * sizeof(Real) + 4096 + 400);
}

TEST_F(Checkpoint, BadFilesAreRejectedWithTheReason) {
  {
    StateWriter out(at("good.bin"), 0x2a);
    out.io(std::vector<double>(100, 1.0));
    out.commit();
  }
  const std::string good = bytes_of(at("good.bin"));
  ASSERT_EQ(good.size(), 32u + 8 + 800 + 8);

  write_bytes(at("foreign.bin"), "step,demon,metric,value\n");
  EXPECT_EQ(error_of([&] { StateReader(at("foreign.bin"), 0x2a); }),
            at("foreign.bin").string() + ": not a Horde checkpoint (no HORDECKP magic at byte 0)");

  write_bytes(at("short.bin"), good.substr(0, 500));
  EXPECT_EQ(error_of([&] { StateReader(at("short.bin"), 0x2a); }),
            at("short.bin").string() + ": truncated at byte 500 (the header says 848 bytes)");

  write_bytes(at("header.bin"), good.substr(0, 20));
  EXPECT_EQ(error_of([&] { StateReader(at("header.bin"), 0x2a); }),
            at("header.bin").string() + ": truncated at byte 20 (inside the 32-byte header)");

  std::string flipped = good;
  flipped[400] ^= 1;
  write_bytes(at("flipped.bin"), flipped);
  EXPECT_EQ(error_of([&] { StateReader(at("flipped.bin"), 0x2a); }),
            at("flipped.bin").string() + ": checksum mismatch: the checkpoint is corrupted");

  EXPECT_EQ(error_of([&] { StateReader(at("good.bin"), 0x2b); }),
            at("good.bin").string() + ": written by config hash 2a, this config is 2b");

  EXPECT_EQ(error_of([&] { StateReader(at("missing.bin"), 0x2a); }),
            at("missing.bin").string() + ": cannot open the checkpoint");

  // A reader that expects other sections or more values says where and what.
  StateReader in(at("good.bin"), 0x2a);
  EXPECT_EQ(error_of([&] { in.expect(50, "demons"); }),
            at("good.bin").string() +
                ": byte 32: the checkpoint has 100 demons, this run has 50 (the checkpoint does not match this config)");
  StateReader again(at("good.bin"), 0x2a);
  std::vector<double> values;
  again.io(values);
  double more = 0;
  EXPECT_EQ(error_of([&] { again.io(more); }),
            at("good.bin").string() +
                ": byte 840: reading 8 bytes past the end of the payload (the checkpoint does not match this build)");
}

TEST_F(Checkpoint, AnUnfinishedWriteLeavesThePreviousCheckpoint) {
  {
    StateWriter out(at("state.bin"), 1);
    out.io(std::uint64_t{1});
    out.commit();
  }
  const std::string first = bytes_of(at("state.bin"));
  {
    StateWriter out(at("state.bin"), 1);
    out.io(std::uint64_t{2});
    EXPECT_TRUE(fs::exists(at("state.bin.tmp")));
  }  // destroyed without commit(): a crash mid-write
  EXPECT_FALSE(fs::exists(at("state.bin.tmp")));
  EXPECT_EQ(bytes_of(at("state.bin")), first);
}

// ---- banks on their own (eager and lazy, every kind, capped traces) ----

void run_bank(PredictionBank& bank, Rng& rng, int steps, std::size_t memory, std::vector<Real>* predictions) {
  const std::size_t K = bank.columns(), D = bank.demons();
  SparseVector phi(4), next(4);
  std::vector<ColumnStep> cols(K);
  std::vector<Real> reward(D), z(D, 0), out(D);
  auto draw = [&](SparseVector& v) {
    v.clear();
    const Index first = static_cast<Index>(rng.below(memory - 3));
    for (Index k = 0; k < 3; ++k) v.push(first + k);
  };
  draw(phi);
  for (int t = 0; t < steps; ++t) {
    draw(next);
    for (auto& c : cols) {
      c.rho = static_cast<Real>(rng.uniform(0, 2));
      c.gamma = Real(0.9);
      c.lambda = Real(0.8);
      c.gamma_next = t % 37 == 36 ? Real(0) : Real(0.9);
      c.lambda_next = Real(0.8);
    }
    for (auto& r : reward) r = static_cast<Real>(rng.uniform());
    bank.update(phi, next, cols.data(), reward.data(), z.data());
    if (t % 37 == 36) bank.start_episode();
    bank.predict(next, out.data());
    if (predictions) predictions->insert(predictions->end(), out.begin(), out.end());
    std::swap(phi, next);
  }
}

TEST_F(Checkpoint, BanksContinueBitIdentically) {
  for (PredictionKind kind : {PredictionKind::td, PredictionKind::gtd, PredictionKind::emphatic}) {
    for (BankUpdate update : {BankUpdate::lazy, BankUpdate::eager}) {
      PredictionBankParams p;
      p.kind = kind;
      p.memory = 300;
      p.column_sizes = {2, 3};
      p.alpha = {0.1, 0.05, 0.02, 0.03, 0.04};
      p.alpha_w = {0.01, 0.01, 0.02, 0.0, 0.01};
      p.trace = TraceParams{12, Real(1e-3), TraceKind::accumulating};  // the cap and threshold bite
      p.update = update;
      PredictionBank straight(p), saved(p), loaded(p);
      Rng a = Rng::stream(1, "bank"), b = a;
      run_bank(straight, a, 150, p.memory, nullptr);
      run_bank(saved, b, 150, p.memory, nullptr);
      {
        StateWriter out(at("bank.bin"), 7);
        saved.save(out);
        out.commit();
      }
      StateReader in(at("bank.bin"), 7);
      loaded.load(in);
      in.finish();
      std::vector<Real> expected, got;
      Rng c = a;
      run_bank(straight, a, 150, p.memory, &expected);
      run_bank(loaded, c, 150, p.memory, &got);
      ASSERT_EQ(expected.size(), got.size());
      for (std::size_t k = 0; k < expected.size(); ++k)
        ASSERT_EQ(expected[k], got[k]) << "kind " << static_cast<int>(kind) << ", update " << static_cast<int>(update)
                                       << ", value " << k;
      for (std::size_t i = 0; i < p.memory; ++i)
        for (std::size_t d = 0; d < 5; ++d) {
          ASSERT_EQ(straight.weight(i, d), loaded.weight(i, d));
          ASSERT_EQ(straight.correction_weight(i, d), loaded.correction_weight(i, d));
        }
      EXPECT_EQ(straight.trace().evictions(), loaded.trace().evictions());
      EXPECT_GT(loaded.trace().evictions(), 0u);
    }
  }
}

// ---- whole Hordes ----

SignalDecl constant(std::string name, double value) { return SignalDecl{std::move(name), value, nullptr}; }

DemonDecl demon(std::string name, LearnerKind kind, std::string features, std::string target, std::string lambda,
                double alpha, TraceParams trace) {
  DemonDecl d;
  d.name = std::move(name);
  d.learner = kind;
  d.alpha = alpha;
  d.alpha_w = kind == LearnerKind::td || kind == LearnerKind::emphatic_td ? 0 : alpha / 10;
  d.alpha_u = alpha / 10;
  d.trace = trace;
  d.actor_trace = trace;
  d.features = std::move(features);
  d.target = std::move(target);
  d.reward = "reward";
  d.z = "zero";
  d.gamma = "gamma";
  d.lambda = std::move(lambda);
  d.interest = "one";
  return d;
}

PolicyDecl on_demon(std::string name, PolicyKind kind, std::string demon_name) {
  PolicyDecl p = policy(std::move(name), kind);
  p.demon = std::move(demon_name);
  p.epsilon = 0.2;
  p.probability = 0.3;
  return p;
}

std::shared_ptr<const FeatureMap> tiles(double lo0, double hi0, double lo1, double hi1) {
  TileCoderConfig config;
  config.input_count = 2;
  config.memory = 2049;
  config.groups = {{.variables = {{.input = 0, .min = lo0, .max = hi0, .resolution = 8},
                                  {.input = 1, .min = lo1, .max = hi1, .resolution = 8}},
                    .tilings = 4}};
  return std::make_shared<TileFeatureMap>(config);
}

constexpr TraceParams kCapped{6, Real(1e-4), TraceKind::accumulating};
constexpr TraceParams kReplacing{40, Real(0), TraceKind::replacing};

// Random walk: GTD and TD banks (two trace columns, a capped one) and a GQ solo demon.
HordeBlueprint random_walk() {
  HordeBlueprint b;
  b.signals = {constant("zero", 0), constant("one", 1), constant("gamma", 0.95), constant("half", 0.5),
               constant("nine", 0.9)};
  b.features = {{"tabular", std::make_shared<OneHotFeatureMap>(0, 9)}};
  b.policies = {policy("behave", PolicyKind::fixed, {0.5, 0.5}), policy("target", PolicyKind::fixed, {0.3, 0.7})};
  b.behaviour = "behave";
  b.demons = {demon("gtd", LearnerKind::gtd, "tabular", "target", "half", 0.05, kCapped),
              demon("gtd_nine", LearnerKind::gtd, "tabular", "target", "nine", 0.03, kCapped),
              demon("td", LearnerKind::td, "tabular", "behave", "nine", 0.05, kReplacing),
              demon("gq", LearnerKind::gq, "tabular", "target", "nine", 0.05, kCapped)};
  return b;
}

// Mountain Car: a Greedy-GQ control demon behind an ε-greedy behaviour (random actions),
// GQ on its greedy policy, GTD, TD and emphatic banks over tile features.
HordeBlueprint mountain_car() {
  HordeBlueprint b;
  b.signals = {constant("zero", 0), constant("one", 1), constant("gamma", 0.99), constant("lambda", 0.8)};
  b.features = {{"tiles", tiles(-1.2, 0.5, -0.07, 0.07)}};
  b.policies = {on_demon("explore", PolicyKind::epsilon_greedy, "control"), on_demon("greedy", PolicyKind::greedy, "control")};
  b.behaviour = "explore";
  const TraceParams cap{30, Real(1e-3), TraceKind::accumulating};
  b.demons = {demon("control", LearnerKind::greedy_gq, "tiles", "", "lambda", 0.05, cap),
              demon("q_greedy", LearnerKind::gq, "tiles", "greedy", "lambda", 0.05, cap),
              demon("v_greedy", LearnerKind::gtd, "tiles", "greedy", "lambda", 0.05, cap),
              demon("v_explore", LearnerKind::td, "tiles", "explore", "lambda", 0.05, cap),
              demon("emphatic", LearnerKind::emphatic_td, "tiles", "greedy", "lambda", 0.01, cap)};
  return b;
}

// The continuous grid world: an Off-PAC demon acting through its perturbed Gibbs policy.
HordeBlueprint grid_world() {
  HordeBlueprint b;
  b.signals = {constant("zero", 0), constant("one", 1), constant("gamma", 0.99), constant("lambda", 0.4)};
  b.features = {{"tiles", tiles(0, 1, 0, 1)}};
  b.policies = {on_demon("actor", PolicyKind::perturbed_gibbs, "pac"), on_demon("plain", PolicyKind::gibbs, "pac")};
  b.behaviour = "actor";
  b.demons = {demon("pac", LearnerKind::off_pac, "tiles", "", "lambda", 0.1, TraceParams{50, Real(1e-4), TraceKind::accumulating}),
              demon("v_plain", LearnerKind::gtd, "tiles", "plain", "lambda", 0.05, kCapped)};
  return b;
}

// Baird's counterexample: GTD and GQ off-policy from the book's behaviour (a continuing task).
HordeBlueprint baird() {
  HordeBlueprint b;
  b.signals = {constant("zero", 0), constant("one", 1), constant("gamma", 0.99), constant("lambda", 0.5)};
  b.features = {{"states", std::make_shared<OneHotFeatureMap>(0, 7)}};
  b.policies = {policy("behave", PolicyKind::fixed, {6.0 / 7, 1.0 / 7}), policy("solid", PolicyKind::fixed, {0, 1})};
  b.behaviour = "behave";
  b.demons = {demon("gtd", LearnerKind::gtd, "states", "solid", "lambda", 0.01, kCapped),
              demon("gq", LearnerKind::gq, "states", "solid", "lambda", 0.01, kCapped)};
  return b;
}

// Everything a step exposes, compared bit for bit.
void expect_same(const Horde& a, const Horde& b, int step) {
  ASSERT_EQ(a.steps(), b.steps()) << step;
  ASSERT_EQ(a.episodes(), b.episodes()) << step;
  ASSERT_EQ(a.episode_steps(), b.episode_steps()) << step;
  ASSERT_EQ(a.action(), b.action()) << step;
  ASSERT_EQ(a.behaviour_probability(), b.behaviour_probability()) << step;
  ASSERT_TRUE(std::equal(a.signals().begin(), a.signals().end(), b.signals().begin())) << step;
  for (Index d = 0; d < a.model().demons().size(); ++d) {
    const std::string& name = a.model().demons()[d].decl.name;
    ASSERT_EQ(a.report(d).prediction, b.report(d).prediction) << name << " at step " << step;
    ASSERT_EQ(a.report(d).delta, b.report(d).delta) << name << " at step " << step;
    ASSERT_EQ(a.report(d).ude, b.report(d).ude) << name << " at step " << step;
    ASSERT_EQ(a.predict(d), b.predict(d)) << name << " at step " << step;
  }
  for (Index p = 0; p < a.model().policies().size(); ++p)
    ASSERT_TRUE(std::equal(a.policy(p).begin(), a.policy(p).end(), b.policy(p).begin())) << step;
}

// Runs `straight` 2n steps; a second Horde n steps, saved; a fresh Horde (other threads,
// fresh environment) loaded and run n steps: every step and every weight must agree.
void expect_resumes_identically(const fs::path& file, HordeBlueprint blueprint,
                                const std::function<std::unique_ptr<Environment>()>& make, int n,
                                std::size_t threads_before, std::size_t threads_after) {
  auto env_straight = make(), env_saved = make(), env_loaded = make();
  HordeModel model(std::move(blueprint), env_straight->signals(), env_straight->num_actions());
  Horde straight(model, *env_straight, 11, 1), saved(model, *env_saved, 11, threads_before);
  straight.start();
  saved.start();
  for (int t = 0; t < n; ++t) {
    straight.step();
    saved.step();
  }
  {
    StateWriter out(file, 3);
    saved.save(out);
    out.commit();
  }
  const std::uint64_t episodes_before = saved.episodes();
  Horde loaded(model, *env_loaded, 11, threads_after);
  StateReader in(file, 3);
  loaded.load(in);
  in.finish();
  expect_same(straight, loaded, n);
  for (int t = 1; t <= n; ++t) {
    straight.step();
    loaded.step();
    expect_same(straight, loaded, n + t);
  }
  EXPECT_GT(episodes_before, 0u);                   // the saved run had begun new episodes,
  EXPECT_GT(straight.episodes(), episodes_before);  // and the resumed one did too
  for (Index d = 0; d < model.demons().size(); ++d) {
    const CompiledDemon& cd = model.demons()[d];
    const bool action_values = cd.decl.learner == LearnerKind::gq || cd.decl.learner == LearnerKind::greedy_gq;
    const std::size_t weights = model.feature_maps()[cd.features].map->memory() * (action_values ? model.actions() : 1);
    for (std::size_t i = 0; i < weights; ++i)
      ASSERT_EQ(straight.weight(d, i), loaded.weight(d, i)) << cd.decl.name << " weight " << i;
  }
}

TEST_F(Checkpoint, RandomWalkHordeResumesBitIdentically) {
  expect_resumes_identically(at("walk.bin"), random_walk(), [] { return std::make_unique<RandomWalk>(); }, 300, 1, 2);
}

TEST_F(Checkpoint, MountainCarControlHordeResumesBitIdentically) {
  expect_resumes_identically(at("car.bin"), mountain_car(),
                             [] { return std::make_unique<MountainCar>(MountainCarOptions{90}); }, 400, 2, 1);
}

TEST_F(Checkpoint, OffPacHordeResumesBitIdentically) {
  ContinuousGridWorldOptions o;
  o.step_limit = 70;
  expect_resumes_identically(at("grid.bin"), grid_world(), [o] { return std::make_unique<ContinuousGridWorld>(o); },
                             400, 1, 1);
}

TEST_F(Checkpoint, BairdHordeResumesBitIdentically) {
  // Baird's task never ends an episode: the loop's episodes check does not apply here.
  BairdCounterexample a, b, c;
  HordeModel model(baird(), a.signals(), a.num_actions());
  Horde straight(model, a, 5, 1), saved(model, b, 5, 2);
  straight.start();
  saved.start();
  for (int t = 0; t < 200; ++t) {
    straight.step();
    saved.step();
  }
  {
    StateWriter out(at("baird.bin"), 3);
    saved.save(out);
    out.commit();
  }
  Horde loaded(model, c, 5, 2);
  StateReader in(at("baird.bin"), 3);
  loaded.load(in);
  for (int t = 0; t < 200; ++t) {
    straight.step();
    loaded.step();
    expect_same(straight, loaded, 200 + t);
  }
}

TEST_F(Checkpoint, SavingDoesNotChangeTheRun) {
  // A run that checkpoints computes exactly what a run that never does computes.
  MountainCar a, b;
  HordeModel model(mountain_car(), a.signals(), a.num_actions());
  Horde quiet(model, a, 2, 1), saving(model, b, 2, 1);
  quiet.start();
  saving.start();
  for (int t = 0; t < 200; ++t) {
    if (t % 25 == 0) {  // (each commit syncs the file to disk)
      StateWriter out(at("every.bin"), 1);
      saving.save(out);
      out.commit();
    }
    quiet.step();
    saving.step();
  }
  expect_same(quiet, saving, 200);
}

TEST_F(Checkpoint, AnotherModelIsRejected) {
  RandomWalk a, b;
  HordeModel model(random_walk(), a.signals(), a.num_actions());
  HordeBlueprint smaller = random_walk();
  smaller.demons.pop_back();
  HordeModel other(smaller, b.signals(), b.num_actions());
  Horde saved(model, a, 1), loaded(other, b, 1);
  saved.start();
  saved.step();
  {
    StateWriter out(at("walk.bin"), 1);
    saved.save(out);
    out.commit();
  }
  StateReader in(at("walk.bin"), 1);
  EXPECT_EQ(error_of([&] { loaded.load(in); }),
            at("walk.bin").string() +
                ": byte 64: the checkpoint has 1 solo demons, this run has 0 (the checkpoint does not match this config)");
}

// An environment that does not implement checkpoints.
class Opaque final : public Environment {
 public:
  Opaque() : Environment("opaque", SignalTable({"x"}), 2, 0) {}

 private:
  void begin_episode(Rng&) override { observation()[0] = 0; }
  Outcome transition(Index, Rng&) override { return {0, 1, false}; }
};

TEST_F(Checkpoint, AnEnvironmentWithoutCheckpointsSaysSo) {
  Opaque env;
  HordeBlueprint b;
  b.signals = {constant("zero", 0), constant("one", 1)};
  b.policies = {policy("behave", PolicyKind::uniform)};
  b.behaviour = "behave";
  HordeModel model(b, env.signals(), env.num_actions());
  Horde horde(model, env, 1);
  horde.start();
  EXPECT_FALSE(env.checkpointable());
  StateWriter out(at("opaque.bin"), 1);
  EXPECT_EQ(error_of([&] { horde.save(out); }),
            "environment 'opaque' cannot be checkpointed (it does not save its state)");
}

}  // namespace
}  // namespace horde
