// The harness that runs one stream of experience through a demon bank and through one
// per-demon reference learner per demon, comparing every δ and prediction at every step and
// every weight at the end. Shared by the double build's test (tests/core) and the float
// build's (tests/core_f32), which differ only in the tolerance.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "core/banks/prediction_bank.h"
#include "core/horde/thread_pool.h"
#include "core/learners/emphatic_td.h"
#include "core/learners/gtd_lambda.h"
#include "core/learners/td_lambda.h"
#include "core/rng.h"

namespace horde::bank_test {

constexpr std::size_t kMemory = 300;
constexpr std::size_t kActive = 12;  // 11 moving features + a bias (+ one repeated index when asked)

// A feature vector that drifts like tile coding of a slowly moving state: each step a few
// of the active indices are replaced by fresh ones; index kMemory-1 is an always-on bias.
// With `repeat`, the first index appears twice (as a hashing collision makes it).
class DriftingFeatures {
 public:
  DriftingFeatures(std::uint64_t seed, bool repeat) : rng_(seed), repeat_(repeat), current_(kActive + 1) {
    for (std::size_t k = 0; k + 1 < kActive; ++k) slots_.push_back(static_cast<Index>(rng_.below(kMemory - 1)));
    fill();
  }
  const SparseVector& current() const { return current_; }
  void advance() {
    for (auto& s : slots_)
      if (rng_.bernoulli(0.25)) s = static_cast<Index>(rng_.below(kMemory - 1));
    fill();
  }

 private:
  void fill() {
    current_.clear();
    std::vector<bool> seen(kMemory, false);
    for (Index s : slots_) {
      if (seen[s]) continue;
      seen[s] = true;
      current_.push(s);
    }
    if (repeat_) current_.push(current_.index(0));
    current_.push(kMemory - 1);
  }
  Rng rng_;
  bool repeat_;
  std::vector<Index> slots_;
  SparseVector current_;
};

// Per-column scalars that vary with time: γλ from 0.3 to 0.95 (rows that live longer than
// the lazy ring), ρ including 0 (a cut trace) and above 1, interest 0 now and then, terminations.
inline ColumnStep column_step(std::size_t k, int t, Rng& rng, bool terminal) {
  ColumnStep s;
  s.gamma = k == 3 ? 0.99 : 0.5 + 0.1 * static_cast<double>(k);
  s.lambda = k == 3 ? 0.96 : 0.8 - 0.2 * static_cast<double>(k % 2);
  s.rho = k == 0 ? 1.0 : (rng.bernoulli(0.2) ? 0.0 : 0.6 + 0.4 * static_cast<double>(k));
  if (k == 3) s.rho = rng.bernoulli(0.01) ? 0.0 : 1.0;
  s.interest = (t % 5 == 0 && k == 2) ? 0.0 : 1.0;
  s.gamma_next = terminal ? 0.0 : s.gamma;
  s.lambda_next = s.lambda;
  return s;
}

struct Case {
  PredictionKind kind;
  std::vector<std::size_t> column_sizes;
  TraceParams trace;
  BankUpdate update;
  std::size_t threads;
  std::string name;
};

inline std::unique_ptr<ThreadPool> pool_for(std::size_t threads) { return std::make_unique<ThreadPool>(threads); }

// The reference learners behind one interface.
struct Reference {
  virtual ~Reference() = default;
  virtual Real update(const SparseVector& phi, const SparseVector& next, const Transition& t) = 0;
  virtual Real predict(const SparseVector& phi) const = 0;
  virtual Real weight(std::size_t i) const = 0;
  virtual Real correction_weight(std::size_t i) const = 0;
  virtual void start_episode() = 0;
};

template <class Learner>
struct ReferenceOf final : Reference {
  // Built in place: a learner holds pointers to itself (TracedWeights' listener), so it must not move.
  template <class Params>
  explicit ReferenceOf(const Params& p) : learner(p) {}
  Real update(const SparseVector& phi, const SparseVector& next, const Transition& t) override {
    return learner.update(phi, next, t);
  }
  Real predict(const SparseVector& phi) const override { return learner.predict(phi); }
  Real weight(std::size_t i) const override { return learner.weights()[i]; }
  Real correction_weight(std::size_t i) const override {
    if constexpr (std::is_same_v<Learner, GTDLambda>) return learner.correction_weights()[i];
    return 0;
  }
  void start_episode() override { learner.start_episode(); }
  Learner learner;
};

inline std::unique_ptr<Reference> make_reference(PredictionKind kind, Real alpha, Real alpha_w, const TraceParams& trace) {
  switch (kind) {
    case PredictionKind::td: return std::make_unique<ReferenceOf<TDLambda>>(TDLambdaParams{kMemory, alpha, trace});
    case PredictionKind::gtd:
      return std::make_unique<ReferenceOf<GTDLambda>>(GTDLambdaParams{kMemory, alpha, alpha_w, trace});
    case PredictionKind::emphatic:
      return std::make_unique<ReferenceOf<EmphaticTD>>(EmphaticTDParams{kMemory, alpha, trace});
  }
  return nullptr;
}

inline PredictionBankParams bank_params(const Case& c) {
  PredictionBankParams params;
  params.kind = c.kind;
  params.memory = kMemory;
  params.column_sizes = c.column_sizes;
  params.trace = c.trace;
  params.update = c.update;
  std::size_t D = 0;
  for (auto n : c.column_sizes) D += n;
  for (std::size_t d = 0; d < D; ++d) {
    params.alpha.push_back(0.01 + 0.002 * static_cast<double>(d));
    params.alpha_w.push_back(0.001 * static_cast<double>(d % 3));
  }
  return params;
}

// One step of a bank with its demons split into `threads`·2 uneven ranges on the pool.
inline void step(PredictionBank& bank, ThreadPool& pool, const SparseVector& phi, const SparseVector& next,
          const std::vector<ColumnStep>& cols, const std::vector<Real>& reward, const std::vector<Real>& z) {
  bank.update_trace(phi, cols.data());
  const std::size_t D = bank.demons(), parts = 2 * pool.threads() - 1;
  pool.run(parts, [&](std::size_t p) {
    bank.update_demons(D * p / parts, D * (p + 1) / parts, phi, next, cols.data(), reward.data(), z.data());
  });
}

// Runs `steps` steps of one stream through a bank and through one reference learner per
// demon (terminating every `episode` steps; `repeat`: φ holds one index twice). Fails the
// test at the first |bank − reference| above tolerance·(1 + |reference|); *worst (if
// given) gets the largest |bank − reference| / (1 + |reference|).
inline void compare(const Case& c, int steps, std::size_t episode, bool repeat, double tolerance,
                    double* worst = nullptr) {
  const PredictionBankParams params = bank_params(c);
  PredictionBank bank(params);
  const std::size_t D = bank.demons();
  std::vector<std::unique_ptr<Reference>> refs;
  for (std::size_t d = 0; d < D; ++d) refs.push_back(make_reference(c.kind, params.alpha[d], params.alpha_w[d], c.trace));
  auto pool = pool_for(c.threads);
  double largest = 0;
  auto differs = [&](double actual, double expected) {
    const double relative = std::abs(actual - expected) / (1 + std::abs(expected));
    largest = std::max(largest, relative);
    return !(relative <= tolerance);
  };

  DriftingFeatures features(17, repeat);
  Rng rng(99);
  SparseVector phi(kActive + 1);
  std::vector<ColumnStep> cols(bank.columns());
  std::vector<Real> reward(D), z(D), predictions(D);
  for (int t = 0; t < steps; ++t) {
    const bool terminal = static_cast<std::size_t>(t) % episode == episode - 1;
    phi.copy_from(features.current());
    features.advance();
    for (std::size_t k = 0; k < cols.size(); ++k) cols[k] = column_step(k, t, rng, terminal);
    for (std::size_t d = 0; d < D; ++d) {
      reward[d] = static_cast<Real>(std::sin(0.1 * t + static_cast<double>(d)));
      z[d] = terminal ? static_cast<Real>(d) : Real(0);
    }
    step(bank, *pool, phi, features.current(), cols, reward, z);
    for (std::size_t d = 0; d < D; ++d) {
      const ColumnStep& s = cols[bank.column_of(d)];
      Transition tr;
      tr.rho = s.rho;
      tr.interest = s.interest;
      tr.gamma = s.gamma;
      tr.lambda = s.lambda;
      tr.gamma_next = s.gamma_next;
      tr.lambda_next = s.lambda_next;
      tr.reward = reward[d];
      tr.z = z[d];
      const Real prediction = refs[d]->predict(phi);
      const Real delta = refs[d]->update(phi, features.current(), tr);
      ASSERT_FALSE(differs(bank.last_prediction()[d], prediction))
          << c.name << " demon " << d << " step " << t << ": " << bank.last_prediction()[d] << " vs " << prediction;
      ASSERT_FALSE(differs(bank.last_delta()[d], delta))
          << c.name << " demon " << d << " step " << t << ": δ " << bank.last_delta()[d] << " vs " << delta;
    }
    bank.predict(features.current(), predictions.data());
    for (std::size_t d = 0; d < D; ++d) {
      const Real expected = refs[d]->predict(features.current());
      ASSERT_FALSE(differs(predictions[d], expected))
          << c.name << " demon " << d << " step " << t << ": " << predictions[d] << " vs " << expected;
      ASSERT_FALSE(differs(bank.predict(features.current(), d), expected)) << c.name << " demon " << d;
    }
    if (terminal) {
      bank.start_episode();
      for (auto& r : refs) r->start_episode();
    }
  }
  double magnitude = 0;
  for (std::size_t i = 0; i < kMemory; ++i)
    for (std::size_t d = 0; d < D; ++d) {
      ASSERT_FALSE(differs(bank.weight(i, d), refs[d]->weight(i))) << c.name << " weight " << i << " demon " << d;
      ASSERT_FALSE(differs(bank.correction_weight(i, d), refs[d]->correction_weight(i))) << c.name << " w " << i;
      magnitude += std::abs(bank.weight(i, d));
    }
  // The comparison means something only if the weights moved and a binding cap evicted.
  EXPECT_GT(magnitude, 1.0) << c.name;
  if (c.trace.cap < 1000) {
    EXPECT_GT(bank.trace().evictions(), 0u) << c.name;
  }
  if (worst) *worst = largest;
}

// Every combination the banks must get right: each kind, with and without a binding cap,
// one and four trace columns, both update schemes, one and two threads.
inline std::vector<Case> all_cases() {
  const TraceParams uncapped{100000, 0, TraceKind::accumulating};
  const TraceParams capped{20, 1e-3, TraceKind::accumulating};
  std::vector<Case> cases;
  const std::pair<PredictionKind, const char*> kinds[] = {
      {PredictionKind::td, "Td"}, {PredictionKind::gtd, "Gtd"}, {PredictionKind::emphatic, "Emphatic"}};
  for (auto [kind, kind_name] : kinds)
    for (bool cap : {false, true})
      for (bool several : {false, true})
        for (BankUpdate update : {BankUpdate::lazy, BankUpdate::eager})
          for (std::size_t threads : {1, 2}) {
            Case c{kind, several ? std::vector<std::size_t>{3, 2, 1, 3} : std::vector<std::size_t>{5},
                   cap ? capped : uncapped, update, threads, ""};
            c.name = std::string(kind_name) + (cap ? "Capped" : "Uncapped") + (several ? "FourColumns" : "OneColumn") +
                     (update == BankUpdate::lazy ? "Lazy" : "Eager") + (threads == 1 ? "OneThread" : "TwoThreads");
            cases.push_back(c);
          }
  return cases;
}


}  // namespace horde::bank_test
