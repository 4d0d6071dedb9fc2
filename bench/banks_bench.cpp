// Demon banks against the per-demon reference learners, on the three workloads of the
// banks issue (results, commands and the machine's bandwidth: docs/PERFORMANCE.md, "Demon
// banks"). Features come from bench/feature_stream.h, precomputed, so tile coding is not
// timed (except in BM_W3_Horde, which times the whole runtime step).
//   W1: N off-policy GTD(λ) demons over one shared φ (10^6+1 hashed features, 289 active),
//       one trace column (one target policy: ρ ∈ {1.4, 0.6}), cap 2000, γ = λ = 0.8,
//       distinct cumulants r_d = x_{d mod 18}(S') + d/1000.
//   W2: the nexting shape: N on-policy TD(λ) demons over 6001 features (57 variables × 8
//       tilings + bias = 457 active), 8 timescales γ = 1 − 1/h, h = 2 … 100, λ = 0.7.
//   W3: a Horde of 1 Greedy-GQ(λ) role demon (12 actions) + 300 GTD(λ) predictions, 25
//       cumulants about each of the 12 roles' target policies ("always role k": ρ_k = [A = k]/π_b(A|S)).
// Counters: demon_updates (per second); resident_MB: what the process's resident set grew by
// from just before the learners were built to the end of the run (/proc/self/statm, after
// malloc_trim, so memory freed by earlier benchmarks is not counted); weights_MB (banks):
// weight pages actually backed by memory (mincore); bytes_per_step (banks): distinct weight
// bytes read plus written per step, a model counted over 256 untimed steps after the timed
// ones; bytes_per_second: bytes_per_step times steps per second, to set against
// bench/memory_bandwidth_bench.cpp; trace: stored trace entries at the end.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "bench/feature_stream.h"
#include "core/banks/prediction_bank.h"
#include "core/environments/environment.h"
#include "core/features/action_features.h"
#include "core/horde/horde.h"
#include "core/horde/thread_pool.h"
#include "core/learners/greedy_gq.h"
#include "core/learners/gtd_lambda.h"
#include "core/learners/td_lambda.h"
#include "core/policies/epsilon_greedy_policy.h"
#include "core/rng.h"

namespace horde {
namespace {

constexpr std::size_t kCountedSteps = 256;  // untimed steps over which bytes_per_step is measured

// Untimed steps before timing: one whole cycle of the feature stream, so that every weight row
// the stream uses is resident (first touches are page faults, not learning) and the trace is full.
std::size_t warm_up_steps(const bench::FeatureStream& fs) { return fs.size(); }
// A reference learner's weights are resident from construction (std::vector zero-fills them):
// its warm-up only fills the traces (they saturate within ~50 steps), which keeps the slow
// runs (W1 at N = 1000: 4 minutes per 4094 steps) practical.
constexpr std::size_t kReferenceWarmUp = 512;

// ---- shared helpers ----

// Resident set size of this process, in bytes (the second field of /proc/self/statm, in pages).
double process_resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  double size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

// How much the resident set grows from construction on: built before the learners (and after
// the feature streams), read at the end of the run. malloc_trim first returns the heap
// memory that earlier benchmarks freed, so that the new learners cannot hide in it.
class ResidentGrowth {
 public:
  ResidentGrowth() : before_((malloc_trim(0), process_resident_bytes())) {}
  double bytes() const { return process_resident_bytes() - before_; }

 private:
  double before_;
};

const bench::FeatureStream& w1_features() {  // 18 variables × 16 tilings + bias into 10^6 + 1
  static const bench::FeatureStream stream(bench::FeatureStreamSpec{});
  return stream;
}

const bench::FeatureStream& w2_features() {  // 57 variables × 8 tilings + bias into 6001
  static const bench::FeatureStream stream(bench::FeatureStreamSpec{57, 8, 12, 6001, 0.25, 2048, 2});
  return stream;
}

const bench::FeatureStream& w3_features() {  // W1's variables tiled twice: states for the GTD bank and state-action for Greedy-GQ
  static const bench::FeatureStream stream(bench::FeatureStreamSpec{18, 16, 10, state_memory_for(1000001, 12), 0.25, 2048, 1});
  return stream;
}

// Runs `task(part)` for part in [0, parts) on the pool (or inline for one thread).
template <class Task>
void run_parts(ThreadPool& pool, std::size_t parts, Task&& task) {
  if (parts == 1) {
    task(0);
  } else {
    pool.run(parts, task);
  }
}

// Distinct rows of a set of index lists, with a reusable marker array.
class RowCounter {
 public:
  explicit RowCounter(std::size_t memory) : mark_(memory, 0) {}
  void clear() {
    for (Index i : touched_) mark_[i] = 0;
    touched_.clear();
  }
  void add(Index i) {
    if (!mark_[i]) mark_[i] = 1, touched_.push_back(i);
  }
  void add(const SparseVector& phi) {
    for (std::size_t p = 0; p < phi.size(); ++p) add(phi.index(p));
  }
  std::size_t size() const { return touched_.size(); }

 private:
  std::vector<std::uint8_t> mark_;
  std::vector<Index> touched_;
};

// Distinct weight bytes a bank step reads plus writes: for each weight array, the rows it
// reads (predictions, syncs, the trace pass) once and the rows it writes once more.
double bank_step_bytes(const PredictionBank& bank, const SparseVector& phi, const SparseVector& next,
                       RowCounter& rows) {
  const bool lazy = bank.update_scheme() == BankUpdate::lazy;
  const bool gtd = bank.kind() == PredictionKind::gtd;
  const SharedTrace& e = bank.trace();
  auto rewritten = [&](RowCounter& r) {  // rows written besides φ/φ' corrections: trace rows or reported rows
    if (lazy) {
      for (std::size_t k = 0; k < e.changes().size(); ++k) r.add(e.changes().index[k]);
    } else {
      for (std::size_t j = 0; j < e.size(); ++j) r.add(e.indices()[j]);
    }
  };
  double row_visits = 0;
  // v: read at φ, φ' and the written rows; written at the trace/reported rows (and φ' for gtd).
  rows.clear();
  rewritten(rows);
  if (gtd) rows.add(next);
  const double v_written = static_cast<double>(rows.size());
  rows.add(phi);
  rows.add(next);
  row_visits += static_cast<double>(rows.size()) + v_written;
  if (gtd) {  // w: read and written at the trace/reported rows and φ
    rows.clear();
    rewritten(rows);
    rows.add(phi);
    row_visits += 2.0 * static_cast<double>(rows.size());
  }
  return row_visits * static_cast<double>(bank.demons()) * sizeof(Real);
}

// The counters of one run (bytes_per_step 0: not modelled; bank null: a reference run).
void report(benchmark::State& state, std::size_t demons, const ResidentGrowth& growth, double bytes_per_step,
            std::size_t trace, const PredictionBank* bank = nullptr) {
  state.counters["demon_updates"] =
      benchmark::Counter(static_cast<double>(demons), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["resident_MB"] = growth.bytes() / 1e6;
  if (bank) state.counters["weights_MB"] = static_cast<double>(bank->resident_bytes()) / 1e6;
  if (bytes_per_step > 0) {
    state.counters["bytes_per_step"] = bytes_per_step;
    state.counters["bytes_per_second"] = benchmark::Counter(bytes_per_step, benchmark::Counter::kIsIterationInvariantRate);
  }
  state.counters["trace"] = static_cast<double>(trace);
}

// ---- W1 and W2: one bank, or one reference learner per demon ----

struct Workload {
  PredictionKind kind;
  const bench::FeatureStream* features;
  std::vector<std::size_t> column_sizes;
  std::vector<ColumnStep> (*columns)(std::size_t t);   // per-column scalars at step t
  Real alpha, alpha_w;
  Real (*cumulant)(std::size_t d, const std::vector<double>& x);  // r_d at S'
};

std::vector<ColumnStep> w1_columns(std::size_t t) {
  ColumnStep s;
  s.gamma = s.gamma_next = 0.8f;
  s.lambda = s.lambda_next = 0.8f;
  s.rho = (mix64(t) & 1) ? 1.4f : 0.6f;  // target 0.7/0.3 against a 0.5/0.5 behaviour
  return {s};
}

std::vector<ColumnStep> w2_columns(std::size_t) {
  std::vector<ColumnStep> cols(8);
  for (std::size_t k = 0; k < 8; ++k) {
    const double horizon = 2.0 * std::pow(50.0, static_cast<double>(k) / 7.0);  // 2 … 100 steps
    cols[k].gamma = cols[k].gamma_next = static_cast<Real>(1.0 - 1.0 / horizon);
    cols[k].lambda = cols[k].lambda_next = 0.7f;
  }
  return cols;
}

Real w1_cumulant(std::size_t d, const std::vector<double>& x) {
  return static_cast<Real>(x[d % x.size()] + 0.001 * static_cast<double>(d));
}

Workload w1(std::size_t n) {
  return {PredictionKind::gtd, &w1_features(), {n}, w1_columns, 0.1f / 289, 0.001f / 289, w1_cumulant};
}

Workload w2(std::size_t n) {
  return {PredictionKind::td, &w2_features(), std::vector<std::size_t>(8, n / 8), w2_columns, 0.1f / 457, 0, w1_cumulant};
}

TraceParams paper_trace() { return TraceParams{2000, Real(1e-8), TraceKind::accumulating}; }

void run_bank(benchmark::State& state, const Workload& w, BankUpdate update) {
  const std::size_t threads = static_cast<std::size_t>(state.range(1));
  const bench::FeatureStream& fs = *w.features;
  PredictionBankParams p;
  p.kind = w.kind;
  p.memory = fs.memory();
  p.column_sizes = w.column_sizes;
  const std::size_t D = std::accumulate(p.column_sizes.begin(), p.column_sizes.end(), std::size_t{0});
  p.alpha.assign(D, w.alpha);
  p.alpha_w.assign(D, w.alpha_w);
  p.trace = paper_trace();
  p.update = update;
  const ResidentGrowth growth;
  PredictionBank bank(p);
  ThreadPool pool(threads);
  std::vector<Real> r(D), z(D, 0);
  std::size_t t = 0;
  auto one_step = [&] {
    const auto cols = w.columns(t);
    const auto& x = fs.state(t + 1);
    for (std::size_t d = 0; d < D; ++d) r[d] = w.cumulant(d, x);
    const SparseVector& phi = fs.phi(t);
    const SparseVector& next = fs.phi(t + 1);
    bank.update_trace(phi, cols.data());
    run_parts(pool, threads, [&](std::size_t part) {
      bank.update_demons(bank.part_begin(part, threads), bank.part_begin(part + 1, threads), phi, next, cols.data(), r.data(), z.data());
    });
    ++t;
  };
  for (std::size_t warm = 0; warm < warm_up_steps(fs); ++warm) one_step();
  for (auto _ : state) one_step();
  RowCounter rows(fs.memory());
  double bytes = 0;
  for (std::size_t k = 0; k < kCountedSteps; ++k) {
    one_step();
    bytes += bank_step_bytes(bank, fs.phi(t - 1), fs.phi(t), rows);
  }
  report(state, D, growth, bytes / kCountedSteps, bank.trace().size(), &bank);
}

// One reference learner per demon, each with its own weights and trace, looped over.
template <class Learner, class Params>
void run_reference(benchmark::State& state, const Workload& w, Params params) {
  const std::size_t threads = static_cast<std::size_t>(state.range(1));
  const bench::FeatureStream& fs = *w.features;
  const std::size_t D = std::accumulate(w.column_sizes.begin(), w.column_sizes.end(), std::size_t{0});
  const ResidentGrowth growth;
  std::vector<std::unique_ptr<Learner>> learners;
  for (std::size_t d = 0; d < D; ++d) learners.push_back(std::make_unique<Learner>(params));
  std::vector<std::size_t> column(D);
  for (std::size_t k = 0, d = 0; k < w.column_sizes.size(); ++k)
    for (std::size_t n = 0; n < w.column_sizes[k]; ++n) column[d++] = k;
  ThreadPool pool(threads);
  std::size_t t = 0;
  auto one_step = [&] {
    const auto cols = w.columns(t);
    const auto& x = fs.state(t + 1);
    const SparseVector& phi = fs.phi(t);
    const SparseVector& next = fs.phi(t + 1);
    run_parts(pool, threads, [&](std::size_t part) {
      for (std::size_t d = D * part / threads; d < D * (part + 1) / threads; ++d) {
        const ColumnStep& s = cols[column[d]];
        Transition tr{s.rho, s.interest, s.gamma, s.lambda, w.cumulant(d, x), 0, s.gamma_next, s.lambda_next};
        benchmark::DoNotOptimize(learners[d]->update(phi, next, tr));
      }
    });
    ++t;
  };
  for (std::size_t warm = 0; warm < kReferenceWarmUp; ++warm) one_step();
  for (auto _ : state) one_step();
  report(state, D, growth, 0, learners[0]->trace().size());
}

void BM_W1_Bank(benchmark::State& state) { run_bank(state, w1(static_cast<std::size_t>(state.range(0))), BankUpdate::lazy); }
void BM_W1_BankEager(benchmark::State& state) {
  run_bank(state, w1(static_cast<std::size_t>(state.range(0))), BankUpdate::eager);
}
void BM_W1_Reference(benchmark::State& state) {
  const Workload w = w1(static_cast<std::size_t>(state.range(0)));
  run_reference<GTDLambda>(state, w, GTDLambdaParams{w.features->memory(), w.alpha, w.alpha_w, paper_trace()});
}
void BM_W2_Bank(benchmark::State& state) { run_bank(state, w2(static_cast<std::size_t>(state.range(0))), BankUpdate::lazy); }
void BM_W2_BankEager(benchmark::State& state) {
  run_bank(state, w2(static_cast<std::size_t>(state.range(0))), BankUpdate::eager);
}
void BM_W2_Reference(benchmark::State& state) {
  const Workload w = w2(static_cast<std::size_t>(state.range(0)));
  run_reference<TDLambda>(state, w, TDLambdaParams{w.features->memory(), w.alpha, paper_trace()});
}

// ---- W3: Greedy-GQ + 300 role predictions ----

constexpr Index kRoles = 12;
constexpr std::size_t kPerRole = 25;

// The per-role columns at a step where role `a` was taken with probability `prob`.
std::vector<ColumnStep> role_columns(Index a, Real prob) {
  std::vector<ColumnStep> cols(kRoles);
  for (Index k = 0; k < kRoles; ++k) {
    cols[k].gamma = cols[k].gamma_next = 0.8f;
    cols[k].lambda = cols[k].lambda_next = 0.8f;
    cols[k].rho = k == a ? 1 / prob : 0;
  }
  return cols;
}

GreedyGQParams role_demon_params() {
  return GreedyGQParams{state_memory_for(1000001, kRoles), kRoles, 0.01f / 289, 0.00001f / 289, paper_trace()};
}

// One W3 step's behaviour: ε-greedy (ε = 0.05) on the role demon's action values at S_t.
struct RoleChoice {
  Index action;
  Real prob;
};

RoleChoice choose_role(const GreedyGQ& control, const SparseVector& psi, std::vector<Real>& q,
                       std::vector<Real>& probs, const EpsilonGreedyPolicy& behaviour, Rng& rng) {
  control.action_values(psi, q);
  const Index a = behaviour.sample(q, probs, rng);
  return {a, probs[a]};
}

Real role_reward(const std::vector<double>& x) { return static_cast<Real>(x[0] - 0.5); }

void BM_W3_Bank(benchmark::State& state) {
  const std::size_t threads = static_cast<std::size_t>(state.range(0));
  const bench::FeatureStream& fs = w1_features();
  const bench::FeatureStream& ps = w3_features();
  const ResidentGrowth growth;
  GreedyGQ control(role_demon_params());
  PredictionBankParams p;
  p.kind = PredictionKind::gtd;
  p.memory = fs.memory();
  p.column_sizes.assign(kRoles, kPerRole);
  const std::size_t D = kRoles * kPerRole;
  p.alpha.assign(D, 0.1f / 289);
  p.alpha_w.assign(D, 0.001f / 289);
  p.trace = paper_trace();
  PredictionBank bank(p);
  ThreadPool pool(threads);
  const EpsilonGreedyPolicy behaviour(kRoles, 0.05f);
  std::vector<Real> q(kRoles), probs(kRoles), r(D), z(D, 0);
  Rng rng(7);
  std::size_t t = 0;
  RoleChoice choice = choose_role(control, ps.phi(0), q, probs, behaviour, rng);
  auto one_step = [&] {
    const auto& x = fs.state(t + 1);
    for (std::size_t d = 0; d < D; ++d) r[d] = w1_cumulant(d % kPerRole, x);
    const auto cols = role_columns(choice.action, choice.prob);
    Transition tr{1, 1, 0.8f, 0.8f, role_reward(x), 0, 0.8f, 0.8f};
    // The control demon and the bank's phase 1 are independent: with two threads, one each.
    run_parts(pool, threads, [&](std::size_t part) {
      if (part == 0) control.update(ps.phi(t), choice.action, choice.prob, ps.phi(t + 1), tr);
      if (part + 1 == threads) bank.update_trace(fs.phi(t), cols.data());
    });
    run_parts(pool, threads, [&](std::size_t part) {
      bank.update_demons(bank.part_begin(part, threads), bank.part_begin(part + 1, threads), fs.phi(t), fs.phi(t + 1), cols.data(), r.data(),
                         z.data());
    });
    ++t;
    choice = choose_role(control, ps.phi(t), q, probs, behaviour, rng);
  };
  for (std::size_t warm = 0; warm < warm_up_steps(fs); ++warm) one_step();
  for (auto _ : state) one_step();
  RowCounter rows(fs.memory());
  double bytes = 0;
  for (std::size_t k = 0; k < kCountedSteps; ++k) {
    one_step();
    bytes += bank_step_bytes(bank, fs.phi(t - 1), fs.phi(t), rows);
  }
  report(state, D + 1, growth, bytes / kCountedSteps, bank.trace().size(), &bank);
}

void BM_W3_Reference(benchmark::State& state) {
  const std::size_t threads = static_cast<std::size_t>(state.range(0));
  const bench::FeatureStream& fs = w1_features();
  const bench::FeatureStream& ps = w3_features();
  const ResidentGrowth growth;
  GreedyGQ control(role_demon_params());
  const std::size_t D = kRoles * kPerRole;
  std::vector<std::unique_ptr<GTDLambda>> demons;
  for (std::size_t d = 0; d < D; ++d)
    demons.push_back(std::make_unique<GTDLambda>(GTDLambdaParams{fs.memory(), 0.1f / 289, 0.001f / 289, paper_trace()}));
  ThreadPool pool(threads);
  const EpsilonGreedyPolicy behaviour(kRoles, 0.05f);
  std::vector<Real> q(kRoles), probs(kRoles);
  Rng rng(7);
  std::size_t t = 0;
  RoleChoice choice = choose_role(control, ps.phi(0), q, probs, behaviour, rng);
  auto one_step = [&] {
    const auto& x = fs.state(t + 1);
    Transition tr{1, 1, 0.8f, 0.8f, role_reward(x), 0, 0.8f, 0.8f};
    control.update(ps.phi(t), choice.action, choice.prob, ps.phi(t + 1), tr);
    run_parts(pool, threads, [&](std::size_t part) {
      for (std::size_t d = D * part / threads; d < D * (part + 1) / threads; ++d) {
        Transition pt{d / kPerRole == choice.action ? 1 / choice.prob : Real(0), 1, 0.8f, 0.8f,
                      w1_cumulant(d % kPerRole, x), 0, 0.8f, 0.8f};
        benchmark::DoNotOptimize(demons[d]->update(fs.phi(t), fs.phi(t + 1), pt));
      }
    });
    ++t;
    choice = choose_role(control, ps.phi(t), q, probs, behaviour, rng);
  };
  for (std::size_t warm = 0; warm < kReferenceWarmUp; ++warm) one_step();
  for (auto _ : state) one_step();
  report(state, D + 1, growth, 0, control.trace().size());
}

// W3 through the runtime: HordeBlueprint -> HordeModel -> Horde::step on a synthetic
// environment whose 18 signals follow W1's random walk (tile coding is timed here).
class WalkEnvironment final : public Environment {
 public:
  WalkEnvironment() : Environment("walk", SignalTable(names()), kRoles, 0) {}

 private:
  static std::vector<std::string> names() {
    std::vector<std::string> n;
    for (int v = 0; v < 18; ++v) n.push_back("x" + std::to_string(v));
    return n;
  }
  void begin_episode(Rng& rng) override {
    for (int v = 0; v < 18; ++v) observation()[v] = rng.uniform();
  }
  Outcome transition(Index, Rng& rng) override {
    for (int v = 0; v < 18; ++v) {
      double x = observation()[v] + rng.normal(0, 0.025);
      if (x < 0) x = -x;
      if (x > 1) x = 2 - x;
      observation()[v] = x;
    }
    return {observation()[0] - 0.5, 1.0, false};
  }
};

std::shared_ptr<const FeatureMap> walk_tiles(Index memory) {
  TileCoderConfig c;
  c.input_count = 18;
  c.memory = memory;
  for (Index v = 0; v < 18; ++v) c.groups.push_back(TileGroup{{TileVariable{v, 0.0, 1.0, 10, false}}, 16});
  return std::make_shared<TileFeatureMap>(c);
}

HordeBlueprint role_blueprint() {
  HordeBlueprint b;
  b.signals = {{"zero", 0.0, nullptr}, {"one", 1.0, nullptr}, {"decay", 0.8, nullptr}};
  for (int c = 0; c < 7; ++c) b.signals.push_back({"c" + std::to_string(c), 0.1 * (c + 1), nullptr});
  b.features = {{"phi", walk_tiles(1000001)}, {"psi", walk_tiles(state_memory_for(1000001, kRoles))}};
  PolicyDecl explore;
  explore.name = "explore";
  explore.kind = PolicyKind::epsilon_greedy;
  explore.demon = "role";
  explore.epsilon = 0.05;
  b.policies.push_back(explore);
  for (Index k = 0; k < kRoles; ++k) {
    PolicyDecl always;
    always.name = "role" + std::to_string(k);
    always.kind = PolicyKind::constant_action;
    always.action = k;
    b.policies.push_back(always);
  }
  b.behaviour = "explore";
  DemonDecl role;
  role.name = "role";
  role.learner = LearnerKind::greedy_gq;
  role.alpha = 0.01 / 289;
  role.alpha_w = 0.00001 / 289;
  role.trace = paper_trace();
  role.features = "psi";
  role.reward = "reward";
  role.z = "zero";
  role.gamma = role.lambda = "decay";
  role.interest = "one";
  b.demons.push_back(role);
  for (Index k = 0; k < kRoles; ++k)
    for (std::size_t c = 0; c < kPerRole; ++c) {
      DemonDecl d = role;
      d.name = "predict" + std::to_string(c) + "_role" + std::to_string(k);
      d.learner = LearnerKind::gtd;
      d.alpha = 0.1 / 289;
      d.alpha_w = 0.001 / 289;
      d.features = "phi";
      d.target = "role" + std::to_string(k);
      d.reward = c < 18 ? "x" + std::to_string(c) : "c" + std::to_string(c - 18);
      b.demons.push_back(d);
    }
  return b;
}

void BM_W3_Horde(benchmark::State& state) {
  const std::size_t threads = static_cast<std::size_t>(state.range(0));
  const ResidentGrowth growth;
  WalkEnvironment env;
  const HordeModel model(role_blueprint(), env.signals(), env.num_actions());
  Horde horde(model, env, 42, threads);
  horde.start();
  for (std::size_t warm = 0; warm < warm_up_steps(w1_features()); ++warm) horde.step();
  for (auto _ : state) horde.step();
  report(state, model.demons().size(), growth, 0, horde.bank(0).trace().size(), &horde.bank(0));
  state.counters["banks"] = static_cast<double>(model.banks().size());
}

// Args: {demons, threads}.
BENCHMARK(BM_W1_Bank)->ArgsProduct({{100, 1000, 8000}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_W1_BankEager)->ArgsProduct({{100, 1000, 8000}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_W1_Reference)->ArgsProduct({{100, 1000}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_W2_Bank)->ArgsProduct({{2000, 8000}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_W2_BankEager)->ArgsProduct({{2000, 8000}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_W2_Reference)->ArgsProduct({{2000, 8000}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();
// Args: {threads}.
BENCHMARK(BM_W3_Bank)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_W3_Reference)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_W3_Horde)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace horde

BENCHMARK_MAIN();
