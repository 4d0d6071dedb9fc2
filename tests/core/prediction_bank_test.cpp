// Demon banks against the per-demon reference learners of core/learners/: the same stream of
// experience through both, every δ and every prediction compared at every step and every
// weight at the end (double build, tolerance 1e-9), for each learner kind, with and without
// a binding cap, with one and several trace columns, for both update schemes, with the
// demons split across 1 and 2 threads of a ThreadPool.
#include "core/banks/prediction_bank.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/check.h"
#include "core/learners/greedy_gq.h"
#include "core/policies/epsilon_greedy_policy.h"
#include "tests/core/bank_comparison.h"

namespace horde {
namespace {

using namespace bank_test;

constexpr double kTolerance = 1e-9;

class BankMatchesReference : public testing::TestWithParam<Case> {};

TEST_P(BankMatchesReference, EveryPredictionAndWeight) { compare(GetParam(), 500, 151, false, kTolerance); }

INSTANTIATE_TEST_SUITE_P(AllKinds, BankMatchesReference, testing::ValuesIn(all_cases()),
                         [](const testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(PredictionBank, ReplacingTracesAndRepeatedIndicesMatchReference) {
  for (BankUpdate update : {BankUpdate::lazy, BankUpdate::eager}) {
    compare({PredictionKind::gtd, {2, 3}, TraceParams{15, 1e-4, TraceKind::replacing}, update, 1, "replacing"}, 400, 97,
            true, kTolerance);
    compare({PredictionKind::td, {4}, TraceParams{100000, 0, TraceKind::accumulating}, update, 2, "repeated"}, 400, 97,
            true, kTolerance);
  }
}

TEST(PredictionBank, LongEpisodesRenormaliseTheTraceScale) {
  // No terminations for 3000 steps: every column's scale passes 2^-40 many times, and the
  // γλ = 0.95 column keeps rows far longer than the lazy ring of 64 steps.
  const Case c{PredictionKind::gtd, {2, 2, 1, 2}, TraceParams{100000, 1e-10, TraceKind::accumulating}, BankUpdate::lazy,
               1, "long"};
  compare(c, 3000, 100000, false, kTolerance);
}

TEST(PredictionBank, ScaleRenormalisesUpwardWhenRhoExceedsOne) {
  // One fixed state, ρ = 2, γλ = 0.9: the trace scale grows 1.8× per step and passes 2^40
  // (replacing keeps the values bounded); the banks must still match the reference.
  for (BankUpdate update : {BankUpdate::lazy, BankUpdate::eager}) {
    const TraceParams trace{100, 0, TraceKind::replacing};
    PredictionBankParams p{PredictionKind::gtd, kMemory, {2}, {0.05, 0.02}, {0.01, 0.0}, trace, update};
    PredictionBank bank(p);
    GTDLambda a({kMemory, 0.05, 0.01, trace}), b({kMemory, 0.02, 0.0, trace});
    SparseVector phi(3);
    phi.push(4);
    phi.push(9);
    phi.push(kMemory - 1);
    ColumnStep s{2.0, 1.0, 0.9, 1.0, 0.9, 1.0};
    Transition tr{2.0, 1.0, 0.9, 1.0, 0.5, 0, 0.9, 1.0};
    const Real reward[2] = {0.5, 0.5}, z[2] = {0, 0};
    int renormalised = 0;
    for (int t = 0; t < 200; ++t) {
      bank.update(phi, phi, &s, reward, z);
      renormalised += bank.trace().renormalised(0) > 1;
      ASSERT_NEAR(bank.last_delta()[0], a.update(phi, phi, tr), kTolerance) << t;
      ASSERT_NEAR(bank.last_delta()[1], b.update(phi, phi, tr), kTolerance) << t;
    }
    EXPECT_EQ(renormalised, 8);  // 1.8^200 = 2^169.6: a renormalisation at each 2^20 passed
    EXPECT_NEAR(bank.predict(phi, std::size_t{0}), a.predict(phi), kTolerance);
  }
}

TEST(PredictionBank, ThreadCountsGiveIdenticalBits) {
  // The same stream with the demons split over 1 and 2 threads (and different ranges).
  for (BankUpdate update : {BankUpdate::lazy, BankUpdate::eager}) {
    Case c{PredictionKind::gtd, {3, 4, 2, 1}, TraceParams{30, 1e-4, TraceKind::accumulating}, update, 1, ""};
    const PredictionBankParams p = bank_params(c);
    PredictionBank one(p), two(p);
    auto pool1 = pool_for(1), pool2 = pool_for(2);
    DriftingFeatures features(5, false);
    SparseVector phi(kActive + 1);
    std::vector<ColumnStep> cols(4);
    Rng rng(1);
    std::vector<Real> r(10), z(10, 0);
    for (int t = 0; t < 300; ++t) {
      phi.copy_from(features.current());
      features.advance();
      for (std::size_t k = 0; k < 4; ++k) cols[k] = column_step(k, t, rng, false);
      for (std::size_t d = 0; d < 10; ++d) r[d] = std::cos(0.3 * t * static_cast<double>(d + 1));
      step(one, *pool1, phi, features.current(), cols, r, z);
      step(two, *pool2, phi, features.current(), cols, r, z);
      for (std::size_t d = 0; d < 10; ++d) ASSERT_EQ(one.last_delta()[d], two.last_delta()[d]);
    }
    for (std::size_t i = 0; i < kMemory; ++i)
      for (std::size_t d = 0; d < 10; ++d) {
        ASSERT_EQ(one.weight(i, d), two.weight(i, d));
        ASSERT_EQ(one.correction_weight(i, d), two.correction_weight(i, d));
      }
  }
}

TEST(PredictionBank, RoleMixMatchesReferenceOnAnyThreadCount) {
  // W3 of bench/banks_bench.cpp in small: a Greedy-GQ(λ) control demon over 12 actions acts
  // ε-greedily, and 12 trace columns of 11 GTD(λ) demons predict about "always take action
  // k": ρ_k = [A = k]/π_b(A|S), so every step cuts 11 of the 12 column traces. As in the Horde
  // runtime, the control demon's update runs on the pool beside the bank's demon ranges. With
  // 1, 2 and 3 threads every δ of the bank and the control demon are the same bits, and the
  // bank's δ match per-demon reference GTD(λ).
  constexpr Index kActions = 12;
  constexpr std::size_t kPer = 11, D = kActions * kPer;
  const TraceParams trace{40, 1e-4, TraceKind::accumulating};
  struct Run {
    std::vector<Real> deltas, control;  // every step's bank δ (D per step) and control δ
    double largest = 0;                 // largest |bank δ − reference δ|
  };
  auto run = [&](std::size_t threads, bool with_reference) {
    PredictionBankParams p;
    p.kind = PredictionKind::gtd;
    p.memory = kMemory;
    p.column_sizes.assign(kActions, kPer);
    for (std::size_t d = 0; d < D; ++d) {
      p.alpha.push_back(0.02 + 0.0005 * static_cast<double>(d % kPer));
      p.alpha_w.push_back(0.002 * static_cast<double>(d % 3));
    }
    p.trace = trace;
    PredictionBank bank(p);
    std::vector<std::unique_ptr<Reference>> refs;
    if (with_reference)
      for (std::size_t d = 0; d < D; ++d) refs.push_back(make_reference(p.kind, p.alpha[d], p.alpha_w[d], trace));
    GreedyGQ control({static_cast<Index>(kMemory), kActions, 0.05, 0.005, trace});
    const EpsilonGreedyPolicy behaviour(kActions, 0.3);
    ThreadPool pool(threads);
    DriftingFeatures features(3, false);
    Rng rng(11);
    SparseVector phi(kActive + 1);
    std::vector<Real> q(kActions), probs(kActions), reward(D), z(D, 0);
    std::vector<ColumnStep> cols(kActions);
    Run out;
    for (int t = 0; t < 400; ++t) {
      const bool terminal = t % 100 == 99;
      phi.copy_from(features.current());
      features.advance();
      const SparseVector& next = features.current();
      control.action_values(phi, q);
      const Index a = behaviour.sample(q, probs, rng);
      for (Index k = 0; k < kActions; ++k) {
        cols[k] = ColumnStep{k == a ? 1 / probs[a] : Real(0), 1, 0.8, 0.8, terminal ? Real(0) : Real(0.8), 0.8};
      }
      for (std::size_t d = 0; d < D; ++d) reward[d] = static_cast<Real>(std::sin(0.1 * t + static_cast<double>(d)));
      const Transition tr{1, 1, 0.8, 0.8, static_cast<Real>(std::cos(0.2 * t)), 0, terminal ? Real(0) : Real(0.8), 0.8};
      Real control_delta = 0;
      bank.update_trace(phi, cols.data());
      const std::size_t parts = 2 * threads;  // bank ranges; task `parts` is the control demon
      pool.run(parts + 1, [&](std::size_t task) {
        if (task == parts) {
          control_delta = control.update(phi, a, probs[a], next, tr);
        } else {
          bank.update_demons(D * task / parts, D * (task + 1) / parts, phi, next, cols.data(), reward.data(), z.data());
        }
      });
      out.control.push_back(control_delta);
      out.deltas.insert(out.deltas.end(), bank.last_delta().begin(), bank.last_delta().end());
      for (std::size_t d = 0; d < refs.size(); ++d) {
        const ColumnStep& s = cols[bank.column_of(d)];
        const Real expected = refs[d]->update(phi, next, {s.rho, 1, 0.8, 0.8, reward[d], 0, s.gamma_next, 0.8});
        out.largest = std::max(out.largest, std::abs(double(bank.last_delta()[d] - expected)) / (1 + std::abs(expected)));
      }
      if (terminal) {
        bank.start_episode();
        control.start_episode();
        for (auto& r : refs) r->start_episode();
      }
    }
    return out;
  };
  const Run one = run(1, true);
  EXPECT_LT(one.largest, kTolerance);
  double moved = 0;
  for (Real d : one.deltas) moved += std::abs(d);
  EXPECT_GT(moved, 1.0);  // the comparison means something only if the demons learn
  for (std::size_t threads : {2, 3}) {
    const Run other = run(threads, false);
    ASSERT_EQ(other.deltas, one.deltas) << threads << " threads";
    ASSERT_EQ(other.control, one.control) << threads << " threads";
  }
}

TEST(PredictionBank, OneHandComputedStep) {
  // Two GTD demons, one column, φ = {1, 2}, φ' = {2, 3}, zero weights: δ_d = r_d, e = ρφ,
  // v += α δ e (the corrections vanish with w = 0 and eᵀw = 0), w += α_w δ e.
  for (BankUpdate update : {BankUpdate::lazy, BankUpdate::eager}) {
    PredictionBankParams p{PredictionKind::gtd, 10, {2}, {0.1, 0.2}, {0.05, 0.0}, TraceParams{}, update};
    PredictionBank bank(p);
    SparseVector phi(2), next(2);
    phi.push(1);
    phi.push(2);
    next.push(2);
    next.push(3);
    ColumnStep s{0.5, 1.0, 0.9, 0.8, 0.9, 0.8};
    const Real r[2] = {1.0, -2.0}, z[2] = {0, 0};
    bank.update(phi, next, &s, r, z);
    EXPECT_NEAR(bank.weight(1, 0), 0.1 * 1.0 * 0.5, 1e-12);
    EXPECT_NEAR(bank.weight(2, 1), 0.2 * -2.0 * 0.5, 1e-12);
    EXPECT_NEAR(bank.correction_weight(2, 0), 0.05 * 1.0 * 0.5, 1e-12);
    EXPECT_EQ(bank.weight(3, 0), 0.0);
    // v_0ᵀφ = 0.05 + 0.05.
    EXPECT_NEAR(bank.predict(phi, std::size_t{0}), 0.1, 1e-12);
  }
}

TEST(PredictionBank, RejectsBadParameters) {
  PredictionBankParams p{PredictionKind::gtd, kMemory, {2}, {0.1, -0.1}, {0, 0}, TraceParams{}};
  try {
    PredictionBank bank(p);
    FAIL();
  } catch (const InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "PredictionBank: alpha[1] = -0.1: expected a finite value > 0");
  }
  p.alpha = {0.1};
  try {
    PredictionBank bank(p);
    FAIL();
  } catch (const InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "PredictionBank: alpha has 1 entries: expected 2 (one per demon)");
  }
  p.alpha = {0.1, 0.1};
  p.column_sizes = {2, 0};
  try {
    PredictionBank bank(p);
    FAIL();
  } catch (const InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "PredictionBank: demons of column 1 = 0: expected an integer >= 1");
  }
}

TEST(PredictionBank, UntouchedRowsAreNotResident) {
  // 10^6 rows x 64 demons would be 256 MB per weight array if it were all allocated.
  PredictionBankParams p{PredictionKind::td, 1000000, {64}, std::vector<Real>(64, 0.1), {}, TraceParams{}};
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

TEST(PredictionBank, ThreadPartsStartOnCacheLinesAndCoverEveryDemon) {
  constexpr std::size_t kLine = 64 / sizeof(Real);
  PredictionBankParams p{PredictionKind::td, 10, {300}, std::vector<Real>(300, 0.1), {}, TraceParams{}};
  const PredictionBank bank(p);
  EXPECT_EQ(bank.part_begin(0, 2), 0u);
  EXPECT_EQ(bank.part_begin(1, 2), sizeof(Real) == 8 ? 152u : 144u);  // the line boundary nearest 150
  EXPECT_EQ(bank.part_begin(2, 2), 300u);
  for (std::size_t parts : {1, 2, 3, 7, 40, 400}) {
    std::size_t previous = 0;
    for (std::size_t part = 1; part <= parts; ++part) {
      const std::size_t begin = bank.part_begin(part, parts);
      EXPECT_GE(begin, previous) << parts << " parts";  // ordered (empty parts allowed)
      if (part < parts) {
        EXPECT_EQ(begin % kLine, 0u) << "part " << part << " of " << parts;
      }
      previous = begin;
    }
    EXPECT_EQ(previous, 300u) << parts << " parts";
  }
}

TEST(PredictionBank, RowsOfNearlyAPageArePaddedToOnePage) {
  // Rows of 4000 bytes (1000 float or 500 double demons) are padded to 4096, so that each
  // touched row is one page (unpadded, most would straddle two). Three rows are touched.
  constexpr std::size_t D = 4000 / sizeof(Real);
  PredictionBankParams p{PredictionKind::td, 1000000, {D}, std::vector<Real>(D, 0.1), {}, TraceParams{}};
  PredictionBank bank(p);
  SparseVector phi(2), next(1);
  phi.push(10);
  phi.push(500000);
  next.push(999999);
  std::vector<ColumnStep> cols(1);
  std::vector<Real> r(D, 1), z(D, 0);
  bank.update(phi, next, cols.data(), r.data(), z.data());
  bank.update(phi, next, cols.data(), r.data(), z.data());  // the second step writes rows 10 and 500000
  EXPECT_LE(bank.resident_bytes(), 3u * 4096u);
  EXPECT_GE(bank.resident_bytes(), 2u * 4096u);
}

}  // namespace
}  // namespace horde
