// Per-step cost of the per-demon learners at the paper's sizes: 10^6+1 weights (for action
// values: a state memory of 83334 × 12 actions = 1000008 weights), 289 or 609 active binary
// features, trace cap 2000, γ = λ = 0.8. Features follow a random walk: each step about one
// in five active indices is replaced by a fresh random index, so consecutive traces overlap
// as tile-coded features of a slowly moving state do. Results: docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "core/features/action_features.h"
#include "core/learners/emphatic_td.h"
#include "core/learners/gq_lambda.h"
#include "core/learners/greedy_gq.h"
#include "core/learners/gtd_lambda.h"
#include "core/learners/off_pac.h"
#include "core/learners/td_lambda.h"
#include "core/policies/epsilon_greedy_policy.h"
#include "core/policies/gibbs_policy.h"
#include "core/policies/perturbed_gibbs_policy.h"
#include "core/rng.h"
#include "core/sparse_trace.h"

namespace horde {
namespace {

constexpr Index kMemory = 1000001;
constexpr Index kActions = 12;
constexpr Index kStateMemory = state_memory_for(kMemory, kActions);  // 83334
constexpr std::size_t kSequence = 2048;  // feature vectors generated before timing, then cycled

// kSequence random-walk feature vectors of `active` distinct binary indices below `memory`.
std::vector<SparseVector> random_walk_features(std::size_t active, Index memory, std::uint64_t seed) {
  Rng rng = Rng::stream(seed, "learners_bench.features");
  std::vector<std::uint8_t> in_use(memory, 0);
  std::vector<Index> current;
  auto fresh = [&] {
    Index i;
    do i = static_cast<Index>(rng.below(memory)); while (in_use[i]);
    in_use[i] = 1;
    return i;
  };
  for (std::size_t k = 0; k < active; ++k) current.push_back(fresh());
  std::vector<SparseVector> sequence;
  for (std::size_t t = 0; t < kSequence; ++t) {
    for (auto& i : current) {
      if (rng.bernoulli(0.2)) {
        in_use[i] = 0;
        i = fresh();
      }
    }
    SparseVector phi(active);
    for (Index i : current) phi.push(i, 1);
    sequence.push_back(std::move(phi));
  }
  return sequence;
}

Transition paper_transition(Rng& rng) {
  Transition t;
  t.gamma = t.gamma_next = 0.8f;
  t.lambda = t.lambda_next = 0.8f;
  t.reward = static_cast<Real>(rng.normal(0, 0.1));
  return t;
}

TraceParams paper_trace() {
  TraceParams p;
  p.cap = 2000;
  return p;
}

void report_trace(benchmark::State& state, const LazyTrace& e) {
  state.counters["trace"] = static_cast<double>(e.size());
  state.counters["evicted/step"] =
      benchmark::Counter(static_cast<double>(e.evictions()), benchmark::Counter::kAvgIterations);
}

void BM_TDLambda(benchmark::State& state) {
  const auto active = static_cast<std::size_t>(state.range(0));
  const auto phis = random_walk_features(active, kMemory, 1);
  TDLambdaParams p;
  p.memory = kMemory;
  p.alpha = 0.01f / static_cast<Real>(active);
  p.trace = paper_trace();
  TDLambda learner(p);
  Rng rng(7);
  std::size_t t = 0;
  for (auto _ : state) {
    const Transition tr = paper_transition(rng);
    benchmark::DoNotOptimize(learner.update(phis[t % kSequence], phis[(t + 1) % kSequence], tr));
    ++t;
  }
  report_trace(state, learner.trace());
}

// GTD(λ) on `memory` weights: the paper's 10^6+1, or few enough that θ, w and the trace's
// slot table stay in L2 (BM_GTDLambdaInCache), which separates the cost of the instructions
// from that of the cache misses.
void gtd_lambda(benchmark::State& state, Index memory) {
  const auto active = static_cast<std::size_t>(state.range(0));
  const auto phis = random_walk_features(active, memory, 1);
  GTDLambdaParams p;
  p.memory = memory;
  p.alpha_v = 0.01f / static_cast<Real>(active);
  p.alpha_w = 0.0001f * p.alpha_v;
  p.trace = paper_trace();
  GTDLambda learner(p);
  Rng rng(7);
  std::size_t t = 0;
  for (auto _ : state) {
    const Transition tr = paper_transition(rng);
    benchmark::DoNotOptimize(learner.update(phis[t % kSequence], phis[(t + 1) % kSequence], tr));
    ++t;
  }
  report_trace(state, learner.trace());
}

void BM_GTDLambda(benchmark::State& state) { gtd_lambda(state, kMemory); }
void BM_GTDLambdaInCache(benchmark::State& state) { gtd_lambda(state, 20001); }  // 3 × 80 KB

void BM_EmphaticTD(benchmark::State& state) {
  const auto active = static_cast<std::size_t>(state.range(0));
  const auto phis = random_walk_features(active, kMemory, 1);
  EmphaticTDParams p;
  p.memory = kMemory;
  p.alpha = 0.01f / static_cast<Real>(active);
  p.trace = paper_trace();
  EmphaticTD learner(p);
  Rng rng(7);
  std::size_t t = 0;
  for (auto _ : state) {
    Transition tr = paper_transition(rng);
    tr.rho = (t % 4 == 0) ? 0.5f : 1.2f;  // off-policy: the follow-on trace varies
    benchmark::DoNotOptimize(learner.update(phis[t % kSequence], phis[(t + 1) % kSequence], tr));
    ++t;
  }
  report_trace(state, learner.trace());
}

void BM_GQLambda(benchmark::State& state) {
  const auto active = static_cast<std::size_t>(state.range(0));
  const auto phis = random_walk_features(active, kStateMemory, 1);
  GQLambdaParams p;
  p.state_memory = kStateMemory;
  p.actions = kActions;
  p.alpha_theta = 0.01f / static_cast<Real>(active);
  p.alpha_w = 0.001f * p.alpha_theta;
  p.trace = paper_trace();
  GQLambda learner(p);
  std::vector<Real> target(kActions, 0.5f / (kActions - 1));
  target[3] = 0.5f;  // a fixed stochastic target
  Rng rng(7);
  std::size_t t = 0;
  for (auto _ : state) {
    Transition tr = paper_transition(rng);
    const auto action = static_cast<Index>(rng.below(kActions));
    tr.rho = target[action] * kActions;  // uniform behaviour
    benchmark::DoNotOptimize(learner.update(phis[t % kSequence], action, target, phis[(t + 1) % kSequence], tr));
    ++t;
  }
  report_trace(state, learner.trace());
}

// One agent step: ε-greedy decision on θ (action values at S_t) and the Greedy-GQ update
// (which computes A* at S_t and A*' at S_{t+1} itself).
void BM_GreedyGQ(benchmark::State& state) {
  const auto active = static_cast<std::size_t>(state.range(0));
  const auto phis = random_walk_features(active, kStateMemory, 1);
  GreedyGQParams p;
  p.state_memory = kStateMemory;
  p.actions = kActions;
  p.alpha_theta = 0.01f / static_cast<Real>(active);
  p.alpha_w = 0.001f * p.alpha_theta;
  p.trace = paper_trace();
  GreedyGQ learner(p);
  const EpsilonGreedyPolicy behaviour(kActions, 0.05f);
  std::vector<Real> q(kActions), probs(kActions);
  Rng rng(7);
  std::size_t t = 0;
  for (auto _ : state) {
    const SparseVector& phi = phis[t % kSequence];
    learner.action_values(phi, q);
    const Index action = behaviour.sample(q, probs, rng);
    const Transition tr = paper_transition(rng);
    benchmark::DoNotOptimize(learner.update(phi, action, probs[action], phis[(t + 1) % kSequence], tr));
    ++t;
  }
  report_trace(state, learner.trace());
}

// One agent step: perturbed-Gibbs decision on the actor's preferences, then the Off-PAC
// update (critic GTD(λ) over 10^6+1 weights, actor over 83334 × 12).
void BM_OffPAC(benchmark::State& state) {
  const auto active = static_cast<std::size_t>(state.range(0));
  const auto phis = random_walk_features(active, kMemory, 1);
  const auto psis = random_walk_features(active, kStateMemory, 2);
  OffPACParams p;
  p.critic_memory = kMemory;
  p.actor_state_memory = kStateMemory;
  p.actions = kActions;
  p.alpha_v = 0.01f / static_cast<Real>(active);
  p.alpha_w = 0.0001f * p.alpha_v;
  p.alpha_u = 0.001f / static_cast<Real>(active);
  p.critic_trace = paper_trace();
  p.actor_trace = paper_trace();
  OffPAC learner(p);
  const PerturbedGibbsPolicy behaviour(kActions);
  std::vector<Real> prefs(kActions), probs(kActions);
  Rng rng(7);
  std::size_t t = 0;
  for (auto _ : state) {
    const SparseVector& psi = psis[t % kSequence];
    learner.preferences(psi, prefs);
    const Index action = behaviour.sample(prefs, probs, rng);
    const Transition tr = paper_transition(rng);
    benchmark::DoNotOptimize(
        learner.update(phis[t % kSequence], phis[(t + 1) % kSequence], psi, action, probs[action], tr));
    ++t;
  }
  report_trace(state, learner.actor_trace());
  state.counters["critic_trace"] = static_cast<double>(learner.critic_trace().size());
}


// ---- Baselines: the same steps written the straightforward way (core/sparse_trace.h,
// every product over the whole trace each step, 12 separate state-action dot products),
// as a same-machine reference for the learners above. Not used anywhere else.

void BM_StraightforwardGTD(benchmark::State& state) {
  const auto active = static_cast<std::size_t>(state.range(0));
  const auto phis = random_walk_features(active, kMemory, 1);
  std::vector<Real> v(kMemory, 0), w(kMemory, 0);
  SparseTrace e(kMemory, 2000);
  const Real alpha_v = 0.01f / static_cast<Real>(active), alpha_w = 0.0001f * alpha_v;
  Rng rng(7);
  std::size_t t = 0;
  for (auto _ : state) {
    const Transition tr = paper_transition(rng);
    const SparseVector& phi = phis[t % kSequence];
    const SparseVector& next = phis[(t + 1) % kSequence];
    const Real delta = tr.reward + tr.gamma_next * next.dot(v.data()) - phi.dot(v.data());
    const Real w_phi = phi.dot(w.data());
    e.scale_and_add(tr.rho * tr.gamma * tr.lambda, phi, tr.rho * tr.interest);
    const Real ew = e.dot(w.data());
    e.add_scaled_to(alpha_v * delta, v.data());
    next.add_scaled_to(-alpha_v * tr.gamma_next * (1 - tr.lambda_next) * ew, v.data());
    e.add_scaled_to(alpha_w * delta, w.data());
    phi.add_scaled_to(-alpha_w * w_phi, w.data());
    benchmark::DoNotOptimize(delta);
    ++t;
  }
}

// Greedy-GQ with one state-action feature vector per action, as RLLib builds them.
void BM_StraightforwardGreedyGQ(benchmark::State& state) {
  const auto active = static_cast<std::size_t>(state.range(0));
  const auto phis = random_walk_features(active, kStateMemory, 1);
  const Index memory = kStateMemory * kActions;
  std::vector<Real> theta(memory, 0), w(memory, 0), q(kActions), probs(kActions);
  SparseTrace e(memory, 2000);
  std::vector<SparseVector> sa(kActions, SparseVector(active)), sa_next(kActions, SparseVector(active));
  const Real alpha = 0.01f / static_cast<Real>(active), alpha_w = 0.001f * alpha;
  const EpsilonGreedyPolicy behaviour(kActions, 0.05f);
  auto encode = [&](const SparseVector& phi, std::vector<SparseVector>& out) {
    for (Index a = 0; a < kActions; ++a) {
      out[a].clear();
      for (std::size_t k = 0; k < phi.size(); ++k) out[a].push(phi.index(k) * kActions + a, phi.value(k));
    }
  };
  auto greedy = [&](const std::vector<SparseVector>& x) {
    Index best = 0;
    Real best_q = x[0].dot(theta.data());
    for (Index a = 1; a < kActions; ++a) {
      const Real qa = x[a].dot(theta.data());
      if (qa > best_q) best = a, best_q = qa;
    }
    return best;
  };
  Rng rng(7);
  std::size_t t = 0;
  for (auto _ : state) {
    encode(phis[t % kSequence], sa);
    for (Index a = 0; a < kActions; ++a) q[a] = sa[a].dot(theta.data());
    const Index action = behaviour.sample(q, probs, rng);
    const Transition tr = paper_transition(rng);
    const Index best = greedy(sa);
    encode(phis[(t + 1) % kSequence], sa_next);
    const Index best_next = greedy(sa_next);
    const Real rho = action == best ? 1 / probs[action] : 0;
    const Real delta = tr.reward + tr.gamma_next * sa_next[best_next].dot(theta.data()) - sa[action].dot(theta.data());
    const Real w_phi = sa[action].dot(w.data());
    e.scale_and_add(tr.gamma * tr.lambda * rho, sa[action], tr.interest);
    const Real ew = e.dot(w.data());
    e.add_scaled_to(alpha * delta, theta.data());
    sa_next[best_next].add_scaled_to(-alpha * tr.gamma_next * (1 - tr.lambda_next) * ew, theta.data());
    e.add_scaled_to(alpha_w * delta, w.data());
    sa[action].add_scaled_to(-alpha_w * w_phi, w.data());
    benchmark::DoNotOptimize(delta);
    ++t;
  }
}

// Off-PAC with the actor gradient built as a sparse vector of A·|ψ| entries and added to a
// SparseTrace (whose cap then runs one nth_element over ~5000 entries per step).
void BM_StraightforwardOffPAC(benchmark::State& state) {
  const auto active = static_cast<std::size_t>(state.range(0));
  const auto phis = random_walk_features(active, kMemory, 1);
  const auto psis = random_walk_features(active, kStateMemory, 2);
  std::vector<Real> v(kMemory, 0), w(kMemory, 0), u(kStateMemory * kActions, 0), pref(kActions), pi(kActions),
      probs(kActions);
  SparseTrace ev(kMemory, 2000), eu(kStateMemory * kActions, 2000);
  SparseVector grad(active * kActions);
  const Real alpha_v = 0.01f / static_cast<Real>(active), alpha_w = 0.0001f * alpha_v;
  const Real alpha_u = 0.001f / static_cast<Real>(active);
  const PerturbedGibbsPolicy behaviour(kActions);
  const GibbsPolicy target(kActions);
  Rng rng(7);
  std::size_t t = 0;
  for (auto _ : state) {
    const SparseVector& psi = psis[t % kSequence];
    for (Index b = 0; b < kActions; ++b) {
      pref[b] = 0;
      for (std::size_t k = 0; k < psi.size(); ++k) pref[b] += u[psi.index(k) * kActions + b] * psi.value(k);
    }
    const Index action = behaviour.sample(pref, probs, rng);
    target.probabilities(pref, pi);
    const Transition tr = paper_transition(rng);
    const Real rho = pi[action] / probs[action];
    const SparseVector& phi = phis[t % kSequence];
    const SparseVector& next = phis[(t + 1) % kSequence];
    const Real delta = tr.reward + tr.gamma_next * next.dot(v.data()) - phi.dot(v.data());
    const Real w_phi = phi.dot(w.data());
    ev.scale_and_add(rho * tr.gamma * tr.lambda, phi, rho * tr.interest);
    const Real ew = ev.dot(w.data());
    ev.add_scaled_to(alpha_v * delta, v.data());
    next.add_scaled_to(-alpha_v * tr.gamma_next * (1 - tr.lambda_next) * ew, v.data());
    ev.add_scaled_to(alpha_w * delta, w.data());
    phi.add_scaled_to(-alpha_w * w_phi, w.data());
    grad.clear();
    for (std::size_t k = 0; k < psi.size(); ++k)
      for (Index b = 0; b < kActions; ++b)
        grad.push(psi.index(k) * kActions + b, psi.value(k) * ((b == action ? 1.0f : 0.0f) - pi[b]));
    eu.scale_and_add(rho * tr.gamma * tr.lambda, grad, rho);
    eu.add_scaled_to(alpha_u * delta, u.data());
    benchmark::DoNotOptimize(delta);
    ++t;
  }
}

// A floor for any eager design of GTD(λ): only the pass that an eager trace makes over its
// entries every step (eᵀw, then w += a·e and θ += b·e at each stored index), nothing else. The
// traces are those of the benchmark's stream (SparseTrace, cap 2000, γλ = 0.64), recorded
// before timing; the pass reads each step's recorded entries as a real trace's arrays would be.
void BM_EagerTracePassAlone(benchmark::State& state) {
  const auto active = static_cast<std::size_t>(state.range(0));
  const auto phis = random_walk_features(active, kMemory, 1);
  SparseTrace e(kMemory, 2000);
  std::vector<std::vector<Index>> indices(kSequence);
  std::vector<std::vector<Real>> values(kSequence);
  for (std::size_t warm = 0; warm < 2; ++warm)  // the second cycle starts from a full trace
    for (std::size_t t = 0; t < kSequence; ++t) {
      e.scale_and_add(0.64f, phis[t], 1);
      indices[t].assign(e.indices(), e.indices() + e.size());
      values[t].assign(e.values(), e.values() + e.size());
    }
  std::vector<Real> theta(kMemory, 0), w(kMemory, 0);
  const Real a = 1e-9f, b = 1e-5f;
  std::size_t t = 0;
  for (auto _ : state) {
    const Index* idx = indices[t % kSequence].data();
    const Real* val = values[t % kSequence].data();
    const std::size_t n = indices[t % kSequence].size();
    Real ew0 = 0, ew1 = 0;  // two sums, so that the adds do not wait on one another
    std::size_t k = 0;
    for (; k + 1 < n; k += 2) {
      ew0 += val[k] * w[idx[k]];
      ew1 += val[k + 1] * w[idx[k + 1]];
      w[idx[k]] += a * val[k];
      w[idx[k + 1]] += a * val[k + 1];
      theta[idx[k]] += b * val[k];
      theta[idx[k + 1]] += b * val[k + 1];
    }
    for (; k < n; ++k) {
      ew0 += val[k] * w[idx[k]];
      w[idx[k]] += a * val[k];
      theta[idx[k]] += b * val[k];
    }
    benchmark::DoNotOptimize(ew0 + ew1);
    ++t;
  }
  state.counters["trace"] = static_cast<double>(indices[kSequence - 1].size());
}

BENCHMARK(BM_TDLambda)->Arg(289)->Arg(609);
BENCHMARK(BM_GTDLambda)->Arg(289)->Arg(609);
BENCHMARK(BM_GTDLambdaInCache)->Arg(289)->Arg(609);
BENCHMARK(BM_EmphaticTD)->Arg(289)->Arg(609);
BENCHMARK(BM_GQLambda)->Arg(289)->Arg(609);
BENCHMARK(BM_GreedyGQ)->Arg(289)->Arg(609);
BENCHMARK(BM_OffPAC)->Arg(289)->Arg(609);
BENCHMARK(BM_StraightforwardGTD)->Arg(289)->Arg(609);
BENCHMARK(BM_StraightforwardGreedyGQ)->Arg(289)->Arg(609);
BENCHMARK(BM_StraightforwardOffPAC)->Arg(289)->Arg(609);
BENCHMARK(BM_EagerTracePassAlone)->Arg(289)->Arg(609);

}  // namespace
}  // namespace horde

BENCHMARK_MAIN();
