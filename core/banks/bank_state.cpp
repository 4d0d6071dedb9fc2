// Checkpoints of a bank: its shared trace and its weights. Each class lists its members once
// in `fields`, so that save and load move the same values in the same order.
#include "core/banks/prediction_bank.h"
#include "core/banks/shared_trace.h"
#include "core/horde/state_archive.h"

namespace horde {

template <class Self, class Archive>
void SharedTrace::fields(Self& self, Archive& a) {
  a.section("shared trace");
  for (auto& c : self.column_) {
    a.io(c.scale);
    a.io(c.inverse);
    a.io(c.dead_below);
    a.io(c.renormalised);
    a.io(c.restarted);
    a.io(c.live);
  }
  a.io(self.index_);
  a.io(self.stored_);
  a.io(self.reported_);
  a.io(self.report_);
  auto& ch = self.changes_;
  a.io(ch.index);
  a.io(ch.since);
  a.io(ch.before);
  a.io(ch.after);
  a.io(ch.phi);
  a.io(ch.covered);
  a.io(self.step_);
  a.io(self.evictions_);
}

void SharedTrace::save(StateWriter& out) const {
  out.io(static_cast<std::uint64_t>(slot_.size()));
  out.io(static_cast<std::uint64_t>(columns_));
  fields(*this, out);
}

void SharedTrace::load(StateReader& in) {
  in.expect(slot_.size(), "trace rows");
  in.expect(columns_, "trace columns");
  for (Index i : index_) slot_[i] = -1;
  fields(*this, in);
  if (stored_.size() != index_.size() * columns_ || reported_.size() != index_.size() || report_.size() != index_.size())
    in.fail("inconsistent shared trace (" + std::to_string(index_.size()) + " entries)");
  for (std::size_t j = 0; j < index_.size(); ++j) {
    if (index_[j] >= slot_.size()) in.fail("trace index " + std::to_string(index_[j]) + " out of range");
    slot_[index_[j]] = static_cast<std::int32_t>(j);
  }
}

template <class Self, class Archive>
void PredictionBank::fields(Self& self, Archive& a) {
  a.section("prediction bank");
  a.io(self.v_);
  a.io(self.w_);
  a.object(self.trace_);
  // In one fixed order (the checkpoint layout): per-demon scratch, per-column scratch, lazy state.
  for (auto* v : {&self.pred_, &self.pred_next_, &self.delta_, &self.ew_, &self.wphi_, &self.scaled_v_, &self.scaled_w_})
    a.io(*v);
  for (auto* v : {&self.decay_, &self.add_, &self.follow_on_, &self.rho_prev_}) a.io(*v);
  for (auto* v : {&self.pending_v_, &self.pending_w_, &self.corr_}) a.io(*v);
  a.io(self.squares_);
  a.io(self.live_slots_);
  a.io(self.used_slots_);
}

void PredictionBank::save(StateWriter& out) const {
  out.io(static_cast<std::uint64_t>(memory_));
  out.io(static_cast<std::uint64_t>(demons_));
  out.io(static_cast<std::uint64_t>(columns()));
  out.io(static_cast<std::uint8_t>(params_.kind));
  out.io(static_cast<std::uint8_t>(params_.update));
  fields(*this, out);
}

void PredictionBank::load(StateReader& in) {
  in.expect(memory_, "bank rows");
  in.expect(demons_, "bank demons");
  in.expect(columns(), "bank trace columns");
  std::uint8_t kind = 0, update = 0;
  in.io(kind);
  in.io(update);
  if (kind != static_cast<std::uint8_t>(params_.kind) || update != static_cast<std::uint8_t>(params_.update))
    in.fail("the checkpoint's bank has another learner kind or update scheme");
  fields(*this, in);
}

}  // namespace horde
