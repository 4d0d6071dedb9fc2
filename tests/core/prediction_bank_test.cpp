// Demon banks against the per-demon reference learners: the same stream of experience
// through both, every prediction compared at every step (double build, tolerance 1e-9).
#include "core/banks/prediction_bank.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/check.h"
#include "core/learners/emphatic_td.h"
#include "core/learners/gtd_lambda.h"
#include "core/learners/td_lambda.h"
#include "core/rng.h"

namespace horde {
namespace {

constexpr std::size_t kMemory = 300;
constexpr std::size_t kActive = 12;  // 11 moving features + a bias

// A feature vector that drifts like tile coding of a slowly moving state: each step a few
// of the active indices are replaced by fresh ones; index kMemory-1 is an always-on bias.
class DriftingFeatures {
 public:
  explicit DriftingFeatures(std::uint64_t seed) : rng_(seed), current_(kActive) {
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
    for (Index s : slots_)
      if (!seen[s]) {
        seen[s] = true;
        current_.push(s);
      }
    current_.push(kMemory - 1);
  }
  Rng rng_;
  std::vector<Index> slots_;
  SparseVector current_;
};

// Per-column scalars that vary with time: several γ, ρ including 0 (a cut trace), terminations.
ColumnStep column_step(std::size_t k, int t, Rng& rng, bool terminal) {
  ColumnStep s;
  s.gamma = 0.5 + 0.1 * static_cast<double>(k);
  s.lambda = 0.8 - 0.2 * static_cast<double>(k % 2);
  s.rho = k == 0 ? 1.0 : (rng.bernoulli(0.3) ? 0.0 : 1.0 + 0.5 * static_cast<double>(k));
  s.interest = (t % 5 == 0 && k == 2) ? 0.0 : 1.0;
  s.gamma_next = terminal ? 0.0 : s.gamma;
  s.lambda_next = s.lambda;
  return s;
}

struct Setup {
  PredictionKind kind;
  std::vector<std::size_t> column_sizes;
  TraceParams trace;
};

// Runs `steps` steps through a bank and through one reference learner per demon.
template <class Reference, class MakeReference>
void compare(const Setup& setup, MakeReference make_reference, int steps) {
  PredictionBankParams params;
  params.kind = setup.kind;
  params.memory = kMemory;
  params.column_sizes = setup.column_sizes;
  params.trace = setup.trace;
  std::size_t D = 0;
  for (auto n : setup.column_sizes) D += n;
  for (std::size_t d = 0; d < D; ++d) {
    params.alpha.push_back(0.01 + 0.002 * static_cast<double>(d));
    params.alpha_w.push_back(0.001 * static_cast<double>(d % 3));
  }
  PredictionBank bank(params);
  std::vector<std::unique_ptr<Reference>> refs;
  for (std::size_t d = 0; d < D; ++d) refs.push_back(make_reference(params.alpha[d], params.alpha_w[d], setup.trace));

  DriftingFeatures features(17);
  Rng rng(99);
  SparseVector phi(kActive);
  std::vector<ColumnStep> cols(bank.columns());
  std::vector<Real> reward(D), z(D), predictions(D);
  for (int t = 0; t < steps; ++t) {
    const bool terminal = t % 37 == 36;
    phi.copy_from(features.current());
    features.advance();
    for (std::size_t k = 0; k < cols.size(); ++k) cols[k] = column_step(k, t, rng, terminal);
    for (std::size_t d = 0; d < D; ++d) {
      reward[d] = std::sin(0.1 * t + static_cast<double>(d));
      z[d] = terminal ? static_cast<double>(d) : 0.0;
    }
    bank.update(phi, features.current(), cols.data(), reward.data(), z.data());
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
      const Real delta = refs[d]->update(phi, features.current(), tr);
      ASSERT_NEAR(bank.last_delta()[d], delta, 1e-9) << "demon " << d << " step " << t;
    }
    bank.predict(features.current(), predictions.data());
    for (std::size_t d = 0; d < D; ++d)
      ASSERT_NEAR(predictions[d], refs[d]->predict(features.current()), 1e-9) << "demon " << d << " step " << t;
    if (terminal) {
      bank.start_episode();
      for (auto& r : refs) r->start_episode();
    }
  }
  // The comparison means something only if the weights moved and a binding cap evicted.
  if (setup.trace.cap < 1000) EXPECT_GT(bank.trace().evictions(), 0u);
  double magnitude = 0;
  for (std::size_t i = 0; i < kMemory; ++i) magnitude += std::abs(bank.weight(i, 0));
  EXPECT_GT(magnitude, 0.1);
}

auto make_gtd = [](Real alpha, Real alpha_w, const TraceParams& trace) {
  return std::make_unique<GTDLambda>(GTDLambdaParams{kMemory, alpha, alpha_w, trace});
};
auto make_td = [](Real alpha, Real, const TraceParams& trace) {
  return std::make_unique<TDLambda>(TDLambdaParams{kMemory, alpha, trace});
};
auto make_etd = [](Real alpha, Real, const TraceParams& trace) {
  return std::make_unique<EmphaticTD>(EmphaticTDParams{kMemory, alpha, trace});
};

TraceParams uncapped() { return TraceParams{100000, 0, TraceKind::accumulating}; }

TEST(PredictionBank, GtdMatchesReferenceWithSeveralTraceColumns) {
  compare<GTDLambda>({PredictionKind::gtd, {3, 2, 4}, uncapped()}, make_gtd, 400);
}

TEST(PredictionBank, GtdMatchesReferenceWithCapAndThreshold) {
  // One column: the capped trace must keep exactly the reference's entries.
  compare<GTDLambda>({PredictionKind::gtd, {5}, TraceParams{20, 1e-3, TraceKind::accumulating}}, make_gtd, 400);
}

TEST(PredictionBank, GtdMatchesReferenceWithReplacingTrace) {
  compare<GTDLambda>({PredictionKind::gtd, {2, 3}, TraceParams{100000, 0, TraceKind::replacing}}, make_gtd, 300);
}

TEST(PredictionBank, TdMatchesReference) {
  compare<TDLambda>({PredictionKind::td, {4, 4}, uncapped()}, make_td, 400);
  compare<TDLambda>({PredictionKind::td, {6}, TraceParams{25, 1e-4, TraceKind::accumulating}}, make_td, 400);
}

TEST(PredictionBank, EmphaticMatchesReference) {
  compare<EmphaticTD>({PredictionKind::emphatic, {2, 2, 2}, uncapped()}, make_etd, 400);
  compare<EmphaticTD>({PredictionKind::emphatic, {3}, TraceParams{20, 1e-4, TraceKind::accumulating}}, make_etd, 400);
}

TEST(PredictionBank, SplitDemonRangesGiveIdenticalBits) {
  // Phase 2 over [0, D) at once or in two halves (as two threads would) gives the same bits.
  PredictionBankParams p{PredictionKind::gtd, kMemory, {3, 4}, std::vector<Real>(7, 0.02),
                         std::vector<Real>(7, 0.002), uncapped()};
  PredictionBank whole(p), split(p);
  DriftingFeatures features(5);
  SparseVector phi(kActive);
  std::vector<ColumnStep> cols(2);
  Rng rng(1);
  std::vector<Real> r(7), z(7, 0);
  for (int t = 0; t < 200; ++t) {
    phi.copy_from(features.current());
    features.advance();
    for (std::size_t k = 0; k < 2; ++k) cols[k] = column_step(k, t, rng, false);
    for (std::size_t d = 0; d < 7; ++d) r[d] = std::cos(0.3 * t * static_cast<double>(d + 1));
    whole.update(phi, features.current(), cols.data(), r.data(), z.data());
    split.update_trace(phi, cols.data());
    split.update_demons(4, 7, phi, features.current(), cols.data(), r.data(), z.data());
    split.update_demons(0, 4, phi, features.current(), cols.data(), r.data(), z.data());
  }
  for (std::size_t i = 0; i < kMemory; ++i)
    for (std::size_t d = 0; d < 7; ++d) ASSERT_EQ(whole.weight(i, d), split.weight(i, d));
}

TEST(PredictionBank, RejectsBadParameters) {
  PredictionBankParams p{PredictionKind::gtd, kMemory, {2}, {0.1, -0.1}, {0, 0}, uncapped()};
  try {
    PredictionBank bank(p);
    FAIL();
  } catch (const InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "PredictionBank: alpha[1] = -0.1: expected a finite value > 0");
  }
  p.alpha = {0.1};
  EXPECT_THROW(PredictionBank{p}, InvalidParameter);  // one alpha for two demons
  p.alpha = {0.1, 0.1};
  p.column_sizes = {2, 0};
  EXPECT_THROW(PredictionBank{p}, InvalidParameter);  // an empty column
}

TEST(PredictionBank, UntouchedRowsAreNotResident) {
  // 10^6 rows x 64 demons would be 256 MB per weight array if it were all allocated.
  PredictionBankParams p{PredictionKind::td, 1000000, {64}, std::vector<Real>(64, 0.1), {}, uncapped()};
  PredictionBank bank(p);
  SparseVector phi(3), next(3);
  phi.push(10);
  phi.push(500000);
  next.push(999999);
  std::vector<ColumnStep> cols(1);
  std::vector<Real> r(64, 1), z(64, 0);
  bank.update(phi, next, cols.data(), r.data(), z.data());
  EXPECT_LT(bank.resident_bytes(), std::size_t{1} << 20);
  EXPECT_NEAR(bank.weight(10, 5), 0.1, 1e-12);  // δ = 1 + 0 - 0, e_10 = 1
}

}  // namespace
}  // namespace horde
