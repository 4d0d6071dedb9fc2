// Checkpoints of the solo learners and their lazy traces. Each class lists its members once in
// `fields`, so that save and load move the same values in the same order. Saved raw, pending
// (deferred) updates included: saving flushes nothing, so a run that checkpoints computes
// exactly what a run that never does computes, and a loaded learner continues bit-identically.
// Scratch buffers that every step overwrites before reading are left out.
#include "core/horde/state_archive.h"
#include "core/learners/gq_lambda.h"
#include "core/learners/greedy_gq.h"
#include "core/learners/lazy_trace.h"
#include "core/learners/off_pac.h"
#include "core/learners/traced_weights.h"

namespace horde {

// ---- LazyTrace ----

template <class Self, class Archive>
void LazyTrace::fields(Self& self, Archive& a) {
  a.section("lazy trace");
  a.io(self.index_);
  a.io(self.stored_);
  a.io(self.mark_);
  a.io(self.touched_);
  TraceHistogram::fields(self.histogram_, a);
  a.io(self.scale_);
  a.io(self.inverse_scale_);
  a.io(self.dead_below_);
  a.io(self.accumulated_);
  a.io(self.step_);
  a.io(self.steps_since_reset_);
  a.io(self.evictions_);
  a.io(self.nothing_pending_);
}

void LazyTrace::save(StateWriter& out) const {
  if (staged_count_ != 0) throw CheckpointError("LazyTrace::save between add() and settle()");
  out.io(static_cast<std::uint64_t>(slot_.size()));
  fields(*this, out);
}

void LazyTrace::load(StateReader& in) {
  in.expect(slot_.size(), "trace weights");
  clear_storage();  // the slots of what this trace holds now; fields() then replaces everything
  fields(*this, in);
  uniform_marks_ = false;  // not saved: the next flush_all compares every mark
  const std::size_t n = index_.size();
  if (stored_.size() != n || mark_.size() != n || touched_.size() != n || !histogram_.well_formed())
    in.fail("inconsistent lazy trace (" + std::to_string(n) + " entries)");
  for (std::size_t k = 0; k < n; ++k) {
    if (index_[k] >= slot_.size()) in.fail("trace index " + std::to_string(index_[k]) + " out of range");
    slot_[index_[k]] = static_cast<std::int32_t>(k);
  }
}

// ---- TracedWeights ----

template <class Self, class Archive>
void TracedWeights::fields(Self& self, Archive& a) {
  a.section("traced weights");
  a.sparse(self.theta_.values());
  a.sparse(self.w_.values());
  a.object(self.e_);
  a.io(self.e_dot_w_);
  a.io(self.stored_squares_);
  a.io(self.steps_);
}

void TracedWeights::save(StateWriter& out) const { fields(*this, out); }

void TracedWeights::load(StateReader& in) { fields(*this, in); }

// ---- the learners ----

template <class Self, class Archive>
void GQLambda::fields(Self& self, Archive& a) {
  a.section("gq");
  a.object(self.tw_);
}

void GQLambda::save(StateWriter& out) const { fields(*this, out); }

void GQLambda::load(StateReader& in) { fields(*this, in); }

template <class Self, class Archive>
void GreedyGQ::fields(Self& self, Archive& a) {
  a.section("greedy_gq");
  a.object(self.tw_);
  a.io(self.q_);
  a.io(self.rho_);
  a.io(self.greedy_);
}

void GreedyGQ::save(StateWriter& out) const { fields(*this, out); }

void GreedyGQ::load(StateReader& in) { fields(*this, in); }

template <class Self, class Archive>
void OffPAC::fields(Self& self, Archive& a) {
  a.section("off_pac");
  a.object(self.critic_);
  a.object(self.actor_);
  a.io(self.pi_);
  a.io(self.gradient_);
  a.io(self.rho_);
}

void OffPAC::save(StateWriter& out) const { fields(*this, out); }

void OffPAC::load(StateReader& in) {
  cached_.valid = false;
  fields(*this, in);
}

}  // namespace horde
