#include "core/horde/horde.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/horde/learner_kinds.h"
#include "core/horde/state_archive.h"
#include "core/policies/epsilon_greedy_policy.h"
#include "core/policies/fixed_policy.h"
#include "core/policies/gibbs_policy.h"
#include "core/policies/greedy_policy.h"
#include "core/policies/perturbed_gibbs_policy.h"
#include "core/policies/uniform_policy.h"

namespace horde {
namespace {

constexpr double kUdeRate = 0.01;          // β of every demon's UDE
// A bank is split into parts for the pool only when every part keeps at least this many
// demons: two threads updating halves of the same weight rows slow each other down (measured:
// W1 with 1000 demons took 0.90 ms per step on 2 threads against 0.37 ms on 1), and a split
// paid off only from about 8000 demons (docs/PERFORMANCE.md, "Threads"). Smaller banks run
// whole, in parallel with the other banks and the solo demons.
constexpr std::size_t kMinPartDemons = 4096;

std::unique_ptr<Policy> make_policy(const PolicyDecl& p, Index actions) {
  switch (p.kind) {
    case PolicyKind::uniform: return std::make_unique<UniformPolicy>(actions);
    case PolicyKind::fixed: {
      std::vector<Real> dist(p.distribution.begin(), p.distribution.end());
      return std::make_unique<FixedPolicy>(dist);
    }
    case PolicyKind::constant_action: {
      std::vector<Real> dist(actions, Real(0));
      dist[p.action] = 1;
      return std::make_unique<FixedPolicy>(dist);
    }
    case PolicyKind::greedy: return std::make_unique<GreedyPolicy>(actions);
    case PolicyKind::epsilon_greedy: return std::make_unique<EpsilonGreedyPolicy>(actions, static_cast<Real>(p.epsilon));
    case PolicyKind::gibbs: return std::make_unique<GibbsPolicy>(actions, static_cast<Real>(p.temperature));
    case PolicyKind::perturbed_gibbs:
      return std::make_unique<PerturbedGibbsPolicy>(actions, static_cast<Real>(p.probability),
                                                    static_cast<Real>(p.beta), static_cast<Real>(p.temperature));
    case PolicyKind::function: return nullptr;  // evaluated through decl.function
  }
  return nullptr;
}

bool finite(Real x) { return std::isfinite(static_cast<double>(x)); }

}  // namespace

struct Horde::Solo {
  const LearnerKindInfo* kind;          // its row of learner_kinds()
  std::unique_ptr<SoloLearner> learner;
  Real prediction = 0, delta = 0;       // of the last update
};

DivergenceError::DivergenceError(std::string demon, std::string origin, std::uint64_t step, std::string what)
    : std::runtime_error("demon '" + demon + "'" + (origin.empty() ? "" : " (declared at " + origin + ")") +
                         " diverged at step " + std::to_string(step) + ": " + what),
      demon_(std::move(demon)),
      origin_(std::move(origin)),
      step_(step) {}

Horde::Horde(const HordeModel& model, Environment& env, std::uint64_t seed, std::size_t threads)
    : Horde(model, seed, threads) {
  if (env.num_actions() != model.actions())
    throw std::invalid_argument("Horde: the model was compiled for " + std::to_string(model.actions()) +
                                " actions, the environment has " + std::to_string(env.num_actions()));
  env_ = &env;
}

Horde::Horde(const HordeModel& model, std::uint64_t seed, std::size_t threads)
    : model_(model), env_(nullptr), seed_(seed), pool_(threads), behaviour_rng_(Rng::stream(seed, "behaviour")) {
  const Index A = static_cast<Index>(model.actions());
  signals_.assign(model.signal_names().size(), 0);
  for (std::size_t s = 0; s < model.derived_signals().size(); ++s)
    if (model.derived_signals()[s].constant) signals_[model.first_derived_signal() + s] = *model.derived_signals()[s].constant;
  next_signals_ = signals_;
  arrived_ = signals_;
  for (const auto& f : model.feature_maps()) {
    features_.emplace_back(f.map->max_active());
    next_features_.emplace_back(f.map->max_active());
  }
  for (const auto& p : model.policies()) policy_objects_.push_back(make_policy(p.decl, A));
  probs_.assign(model.policies().size() * A, 0);
  next_probs_ = probs_;
  preferences_.assign(A, 0);

  for (Index b = 0; b < model.banks().size(); ++b) {
    const CompiledBank& cb = model.banks()[b];
    PredictionBankParams p;
    p.kind = cb.kind;
    p.memory = model.feature_maps()[cb.features].map->memory();
    p.column_sizes = cb.column_sizes;
    p.trace = cb.trace;
    for (Index id : cb.demons) {
      p.alpha.push_back(static_cast<Real>(model.demons()[id].decl.alpha));
      p.alpha_w.push_back(static_cast<Real>(model.demons()[id].decl.alpha_w));
    }
    banks_.push_back(std::make_unique<PredictionBank>(p));
    columns_.emplace_back(cb.columns.size());
    rewards_.emplace_back(cb.demons.size(), 0);
    zs_.emplace_back(cb.demons.size(), 0);
    const std::size_t chunks = std::clamp<std::size_t>(cb.demons.size() / kMinPartDemons, 1, threads);
    chunks_.push_back(chunks);
    for (std::size_t c = 0; c < chunks; ++c) tasks_.emplace_back(b, c);
  }
  for (Index id : model.solo_demons()) {
    const CompiledDemon& d = model.demons()[id];
    auto solo = std::make_unique<Solo>();
    solo->kind = &learner_kind(d.decl.learner);
    const Index memory = model.feature_maps()[d.features].map->memory();
    const Index actor_memory = solo->kind->actor ? model.feature_maps()[d.actor_features].map->memory() : 0;
    solo->learner = solo->kind->make(SoloParams{d.decl, memory, actor_memory, A});
    needs_next_policies_ |= solo->kind->needs_next_policies();
    solos_.push_back(std::move(solo));
  }
  for (std::size_t s = 0; s < solos_.size(); ++s) tasks_.emplace_back(kNone, s);
  set_initial_weights();
  reports_.assign(model.demons().size(), DemonReport{});
  udes_.assign(model.demons().size(), Ude(static_cast<Real>(kUdeRate)));
}

Horde::~Horde() = default;

// The size of a demon's weight vector: φ's memory, times the actions for action values.
static Index weight_memory(const HordeModel& model, const CompiledDemon& d) {
  const Index memory = model.feature_maps()[d.features].map->memory();
  return learner_kind(d.decl.learner).action_values ? memory * static_cast<Index>(model.actions()) : memory;
}

std::size_t Horde::rupee_bytes(const HordeModel& model) {
  std::size_t bytes = 0;
  for (const CompiledDemon& d : model.demons()) bytes += 2 * sizeof(Real) * weight_memory(model, d);
  return bytes;
}

void Horde::monitor_rupee(std::size_t memory_limit) {
  if (!rupees_.empty()) return;
  const std::size_t bytes = rupee_bytes(model_);
  if (bytes > memory_limit)
    throw std::invalid_argument("RUPEE for " + std::to_string(model_.demons().size()) + " demons needs " +
                                std::to_string(bytes) + " bytes (two vectors of the weight size per demon), more than " +
                                std::to_string(memory_limit) + ": leave rupee out of run.log.metrics");
  rupees_.reserve(model_.demons().size());
  for (const CompiledDemon& d : model_.demons()) {
    rupees_.emplace_back(RupeeParams{weight_memory(model_, d), static_cast<Real>(d.decl.alpha), {}, {}, 100000});
    rupee_phi_.emplace_back(model_.feature_maps()[d.features].map->max_active());
  }
}

void Horde::update_rupee(Index demon) {
  const CompiledDemon& d = model_.demons()[demon];
  const SparseVector& phi = features_[d.features];  // φ_t (learn() runs before the swap)
  const Real delta = reports_[demon].delta;
  Rupee& rupee = rupees_[demon];
  if (d.bank != kNone) {
    const SharedTrace& e = banks_[d.bank]->trace();
    const std::size_t k = banks_[d.bank]->column_of(d.slot), K = e.columns();
    const Real scale = e.scale(k);
    reports_[demon].rupee = rupee.update_entries(delta, phi, [&](auto&& f) {
      for (std::size_t j = 0; j < e.size(); ++j) f(e.indices()[j], scale * e.stored()[j * K + k]);
    });
    return;
  }
  const Solo& solo = *solos_[d.slot];
  if (!solo.kind->action_values) {
    reports_[demon].rupee = rupee.update(delta, phi, solo.learner->trace());
    return;
  }
  SparseVector& phi_sa = rupee_phi_[demon];  // φ(S_t, A_t) in the interleaved layout i·A + a
  const Index A = static_cast<Index>(model_.actions());
  phi_sa.clear();
  for (std::size_t k = 0; k < phi.size(); ++k) phi_sa.push(phi.index(k) * A + action_, phi.value(k));
  reports_[demon].rupee = rupee.update(delta, phi_sa, solo.learner->trace());
}

void Horde::set_initial_weights() {
  for (Index id = 0; id < model_.demons().size(); ++id) {
    const CompiledDemon& d = model_.demons()[id];
    const FeatureMap& map = *model_.feature_maps()[d.features].map;
    if (d.decl.initial_value != 0) {  // each of φ's active features carries its share
      const std::vector<double> init(static_cast<std::size_t>(weight_memory(model_, d)),
                                     d.decl.initial_value / static_cast<double>(map.max_active()));
      set_weights(id, init);
      continue;
    }
    const std::vector<double>& init = d.decl.initial_weights;
    if (init.empty()) continue;
    set_weights(id, init);
  }
}

void Horde::set_weights(Index id, const std::vector<double>& init) {
  const CompiledDemon& d = model_.demons()[id];
  if (d.bank != kNone) {
    for (std::size_t i = 0; i < init.size(); ++i) banks_[d.bank]->set_weight(i, d.slot, static_cast<Real>(init[i]));
    return;
  }
  const std::vector<Real> weights(init.begin(), init.end());
  solos_[d.slot]->learner->set_weights(weights);
}

void Horde::share_weights_of(Horde& owner) {
  if (&owner.model_ != &model_) throw std::invalid_argument("Horde::share_weights_of: the owner runs another model");
  if (&owner == this) return;
  if (started_) throw std::logic_error("Horde::share_weights_of after begin(): call it before the first step");
  for (std::size_t b = 0; b < banks_.size(); ++b) banks_[b]->share_weights_of(*owner.banks_[b]);
  for (std::size_t s = 0; s < solos_.size(); ++s) solos_[s]->learner->share_weights_of(*owner.solos_[s]->learner);
  shares_weights_ = true;
}

void Horde::begin_turn() {
  for (auto& b : banks_) b->begin_turn();
  for (auto& s : solos_) s->learner->begin_turn();
}

void Horde::end_turn() {
  for (auto& b : banks_) b->end_turn();
  for (auto& s : solos_) s->learner->end_turn();
}

std::span<const Real> Horde::policy(Index p) const noexcept {
  return {probs_.data() + static_cast<std::size_t>(p) * model_.actions(), model_.actions()};
}

void Horde::observe(const TimeStep& ts, std::vector<double>& signals) {
  std::copy(ts.observation.begin(), ts.observation.end(), signals.begin());
  signals[model_.reward_signal()] = ts.reward;
  signals[model_.discount_signal()] = ts.discount;
  const std::size_t first = model_.first_derived_signal();
  const auto& derived = model_.derived_signals();
  for (std::size_t s = 0; s < derived.size(); ++s)
    if (derived[s].function) signals[first + s] = derived[s].function->evaluate(signals);
}

void Horde::encode(const std::vector<double>& signals, std::vector<SparseVector>& features) {
  const auto& maps = model_.feature_maps();
  for (std::size_t f = 0; f < maps.size(); ++f) maps[f].map->encode(signals, features[f]);
}

void Horde::evaluate_policies(const std::vector<double>& signals, const std::vector<SparseVector>& features,
                              std::vector<Real>& probs) {
  const std::size_t A = model_.actions();
  const auto& policies = model_.policies();
  for (std::size_t p = 0; p < policies.size(); ++p) {
    const CompiledPolicy& cp = policies[p];
    if (cp.decl.function) {
      const std::span<Real> out(probs.data() + p * A, A);
      cp.decl.function->probabilities(signals, out);
      double sum = 0;
      bool negative = false;
      for (Real x : out) {
        sum += static_cast<double>(x);
        negative = negative || !(x >= 0);
      }
      if (negative || !(std::abs(sum - 1) < 1e-6))
        throw std::runtime_error("policy '" + cp.decl.name + "' (" + cp.decl.function->describe() +
                                 ") gave probabilities that are not a distribution (sum " + std::to_string(sum) + ")");
      continue;
    }
    std::fill(preferences_.begin(), preferences_.end(), Real(0));
    if (cp.demon != kNone) {
      const CompiledDemon& d = model_.demons()[cp.demon];
      const SparseVector& psi = features[d.actor_features != kNone ? d.actor_features : d.features];
      solos_[d.slot]->learner->action_values(features[d.features], psi, preferences_);
    }
    policy_objects_[p]->probabilities(preferences_, std::span<Real>(probs.data() + p * A, A));
  }
}

void Horde::choose_action() {
  if (action_source_) {
    auto [a, prob] = action_source_->next_action();
    action_ = a;
    behaviour_prob_ = static_cast<Real>(prob);
    return;
  }
  const std::size_t A = model_.actions();
  const Real* pb = probs_.data() + static_cast<std::size_t>(model_.behaviour()) * A;
  action_ = static_cast<Index>(behaviour_rng_.categorical(pb, A));
  behaviour_prob_ = pb[action_];
}

void Horde::begin_episode() {
  for (auto& b : banks_) b->start_episode();
  for (auto& s : solos_) s->learner->start_episode();
}

void Horde::start() {
  if (!env_) throw std::logic_error("Horde::start: this Horde is driven from outside; call begin(first)");
  const TimeStep& ts = env_->reset(seed_);
  steps_ = episodes_ = episode_steps_ = 0;
  begin(ts);
}

void Horde::open_episode(const TimeStep& first) {
  begin_episode();
  observe(first, signals_);
  encode(signals_, features_);
}

void Horde::check_observation(const TimeStep& ts) const {
  if (env_ == nullptr && ts.observation.size() != model_.environment_signals())
    throw std::invalid_argument("Horde: a time step of " + std::to_string(ts.observation.size()) +
                                " signals, the model was compiled for " + std::to_string(model_.environment_signals()));
}

void Horde::begin(const TimeStep& first) {
  check_observation(first);
  if (!first.first()) throw std::logic_error("Horde::begin: the time step does not start an episode");
  open_episode(first);
  evaluate_policies(signals_, features_, probs_);
  choose_action();
  episode_steps_ = 0;
  episode_ended_ = false;
  started_ = true;
}

void Horde::learn(const TimeStep& ts) {
  const bool terminal = ts.terminal();
  const std::size_t A = model_.actions();
  auto rho_for = [&](Index target) -> Real {
    return target == kNone ? Real(1) : probs_[static_cast<std::size_t>(target) * A + action_] / behaviour_prob_;
  };
  for (std::size_t b = 0; b < banks_.size(); ++b) {
    const CompiledBank& cb = model_.banks()[b];
    for (std::size_t k = 0; k < cb.columns.size(); ++k) {
      const CompiledColumn& col = cb.columns[k];
      ColumnStep& s = columns_[b][k];
      s.rho = rho_for(col.target);
      s.interest = static_cast<Real>(signals_[col.interest]);
      s.gamma = static_cast<Real>(signals_[col.gamma]);
      s.lambda = static_cast<Real>(signals_[col.lambda]);
      s.gamma_next = terminal ? Real(0) : static_cast<Real>(next_signals_[col.gamma]);
      s.lambda_next = static_cast<Real>(next_signals_[col.lambda]);
    }
    for (std::size_t slot = 0; slot < cb.demons.size(); ++slot) {
      const CompiledDemon& d = model_.demons()[cb.demons[slot]];
      rewards_[b][slot] = static_cast<Real>(next_signals_[d.reward]);
      zs_[b][slot] = static_cast<Real>(next_signals_[d.z]);
    }
  }
  // Phase 1: each bank's shared trace (banks in parallel).
  pool_.run(banks_.size(), [&](std::size_t b) {
    banks_[b]->update_trace(features_[model_.banks()[b].features], columns_[b].data());
  });
  // Phase 2: demon chunks of every bank, and the solo demons.
  pool_.run(tasks_.size(), [&](std::size_t t) {
    const auto [b, c] = tasks_[t];
    if (b != kNone) {
      const CompiledBank& cb = model_.banks()[b];
      const std::size_t n = chunks_[b];
      const std::size_t d0 = banks_[b]->part_begin(c, n), d1 = banks_[b]->part_begin(c + 1, n);
      banks_[b]->update_demons(d0, d1, features_[cb.features], next_features_[cb.features], columns_[b].data(),
                               rewards_[b].data(), zs_[b].data());
      return;
    }
    Solo& solo = *solos_[c];
    const CompiledDemon& d = model_.demons()[model_.solo_demons()[c]];
    Transition tr;
    tr.interest = static_cast<Real>(signals_[d.interest]);
    tr.gamma = static_cast<Real>(signals_[d.gamma]);
    tr.lambda = static_cast<Real>(signals_[d.lambda]);
    tr.reward = static_cast<Real>(next_signals_[d.reward]);
    tr.z = static_cast<Real>(next_signals_[d.z]);
    tr.gamma_next = terminal ? Real(0) : static_cast<Real>(next_signals_[d.gamma]);
    tr.lambda_next = static_cast<Real>(next_signals_[d.lambda]);
    const SparseVector& phi = features_[d.features];
    std::span<const Real> next_target;
    if (!solo.kind->own_target) {  // a target policy the question names
      tr.rho = rho_for(d.target);
      next_target = std::span<const Real>(next_probs_.data() + d.target * A, A);
    }
    const SparseVector& psi = features_[d.actor_features != kNone ? d.actor_features : d.features];
    solo.prediction = solo.learner->predict(phi, action_);
    solo.delta = solo.learner->update(SoloStep{phi, next_features_[d.features], psi, action_, behaviour_prob_, next_target, tr});
  });
  for (std::size_t b = 0; b < banks_.size(); ++b) {
    const auto& ids = model_.banks()[b].demons;
    const auto pred = banks_[b]->last_prediction();
    const auto delta = banks_[b]->last_delta();
    for (std::size_t slot = 0; slot < ids.size(); ++slot) {
      reports_[ids[slot]].prediction = pred[slot];
      reports_[ids[slot]].delta = delta[slot];
    }
  }
  for (std::size_t s = 0; s < solos_.size(); ++s) {
    reports_[model_.solo_demons()[s]].prediction = solos_[s]->prediction;
    reports_[model_.solo_demons()[s]].delta = solos_[s]->delta;
  }
  for (std::size_t d = 0; d < reports_.size(); ++d) reports_[d].ude = udes_[d].update(reports_[d].delta);
  if (!rupees_.empty()) pool_.run(rupees_.size(), [&](std::size_t d) { update_rupee(static_cast<Index>(d)); });
}

void Horde::check_finite() {
  for (std::size_t d = 0; d < reports_.size(); ++d) {
    const DemonReport& r = reports_[d];
    if (!finite(r.delta) || !finite(r.prediction)) {
      const CompiledDemon& cd = model_.demons()[d];
      throw DivergenceError(cd.decl.name, cd.decl.origin, steps_,
                            !finite(r.prediction) ? "its prediction is " + std::to_string(r.prediction)
                                                  : "its TD error is " + std::to_string(r.delta));
    }
  }
}

void Horde::transition(const TimeStep& ts) {
  observe(ts, next_signals_);
  encode(next_signals_, next_features_);
  if (needs_next_policies_) evaluate_policies(next_signals_, next_features_, next_probs_);
  learn(ts);
  ++steps_;
  ++episode_steps_;
  check_finite();
  std::swap(signals_, next_signals_);
  std::swap(features_, next_features_);
  episode_ended_ = ts.last();
  last_step_.type = ts.type;
  last_step_.reward = ts.reward;
  last_step_.discount = ts.discount;
  if (episode_ended_) {
    arrived_ = signals_;
    ++episodes_;
    episode_steps_ = 0;
  }
}

void Horde::step() {
  if (!started_) throw std::logic_error("Horde::step before start()");
  if (!env_) throw std::logic_error("Horde::step: this Horde is driven from outside; call step(time_step)");
  transition(env_->step(action_));
  if (episode_ended_) open_episode(env_->reset());
  evaluate_policies(signals_, features_, probs_);
  choose_action();
}

void Horde::step(const TimeStep& ts) {
  check_observation(ts);
  if (!in_episode()) throw std::logic_error("Horde::step(time_step) outside an episode: call begin(first) first");
  if (ts.first()) throw std::logic_error("Horde::step(time_step): a first time step opens an episode: call begin()");
  transition(ts);
  if (episode_ended_) return;
  evaluate_policies(signals_, features_, probs_);
  choose_action();
}

Index Horde::most_likely_action(const TimeStep& ts) { return most_likely_action(ts, model_.behaviour()); }

Index Horde::most_likely_action(const TimeStep& ts, Index policy) {
  if (policy >= model_.policies().size())
    throw std::invalid_argument("most_likely_action: policy " + std::to_string(policy) + " of " +
                                std::to_string(model_.policies().size()));
  check_observation(ts);
  observe(ts, next_signals_);  // the next-state scratch: S_t and its policies stay as they were
  encode(next_signals_, next_features_);
  evaluate_policies(next_signals_, next_features_, next_probs_);
  const std::size_t A = model_.actions();
  const Real* pb = next_probs_.data() + static_cast<std::size_t>(policy) * A;
  return static_cast<Index>(std::max_element(pb, pb + A) - pb);
}

Real Horde::predict(Index demon) const {
  const CompiledDemon& d = model_.demons()[demon];
  const SparseVector& phi = features_[d.features];
  if (d.bank != kNone) return banks_[d.bank]->predict(phi, d.slot);
  return solos_[d.slot]->learner->predict(phi, action_);
}

Real Horde::weight(Index demon, std::size_t i) const {
  const CompiledDemon& d = model_.demons()[demon];
  if (d.bank != kNone) return banks_[d.bank]->weight(i, d.slot);
  return solos_[d.slot]->learner->weights()[i];
}

std::size_t Horde::weight_size(Index demon) const { return weight_memory(model_, model_.demons()[demon]); }

std::span<const Real> Horde::solo_weights(Index demon) const {
  const CompiledDemon& d = model_.demons()[demon];
  if (d.bank != kNone) return {};
  return solos_[d.slot]->learner->weights();
}

void Horde::copy_weights(Index demon, std::span<Real> out) const {
  const CompiledDemon& d = model_.demons()[demon];
  if (out.size() != weight_size(demon))
    throw std::invalid_argument("Horde::copy_weights: " + std::to_string(out.size()) + " values for a weight vector of " +
                                std::to_string(weight_size(demon)));
  if (d.bank == kNone) {
    const std::span<const Real> w = solo_weights(demon);
    std::copy(w.begin(), w.end(), out.begin());
    return;
  }
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = banks_[d.bank]->weight(i, d.slot);
}

// ---- checkpoints ----

namespace {

void io_features(StateWriter& out, const SparseVector& v) {
  out.io(static_cast<std::uint64_t>(v.size()));
  out.bytes(v.indices(), v.size() * sizeof(Index));
  out.bytes(v.values(), v.size() * sizeof(Real));
}

void io_features(StateReader& in, SparseVector& v) {
  std::uint64_t n = 0;
  in.io(n);
  if (n > v.capacity()) in.fail("a feature vector of " + std::to_string(n) + " entries (capacity " + std::to_string(v.capacity()) + ")");
  std::vector<Index> index(n);
  std::vector<Real> value(n);
  in.bytes(index.data(), n * sizeof(Index));
  in.bytes(value.data(), n * sizeof(Real));
  v.clear();
  for (std::size_t k = 0; k < n; ++k) v.push(index[k], value[k]);
}

}  // namespace

template <class Self, class Archive>
void Horde::fields(Self& self, Archive& a) {
  a.section("horde");
  a.io(self.behaviour_rng_);
  a.io(self.signals_);
  a.io(self.next_signals_);
  a.io(self.arrived_);
  a.io(self.last_step_.type);
  a.io(self.last_step_.reward);
  a.io(self.last_step_.discount);
  for (auto* features : {&self.features_, &self.next_features_})
    for (auto& v : *features) io_features(a, v);
  a.io(self.probs_);
  a.io(self.next_probs_);
  for (auto& r : self.reports_) {
    a.io(r.prediction);
    a.io(r.delta);
    a.io(r.ude);
    a.io(r.rupee);
  }
  for (auto& u : self.udes_) a.object(u);
  for (auto& r : self.rupees_) a.object(r);
  for (auto& b : self.banks_) a.object(*b);
  for (auto& solo : self.solos_) {
    a.io(solo->prediction);
    a.io(solo->delta);
    a.object(*solo->learner);
  }
  a.io(self.action_);
  a.io(self.behaviour_prob_);
  a.io(self.steps_);
  a.io(self.episodes_);
  a.io(self.episode_steps_);
  a.io(self.episode_ended_);
  a.io(self.started_);
  if (self.env_) a.object(*self.env_);
}

void Horde::save(StateWriter& out) const {
  if (!started_) throw CheckpointError("Horde::save before start(): there is no state to save yet");
  for (std::uint64_t n : {signals_.size(), features_.size(), probs_.size(), banks_.size(), solos_.size(),
                          reports_.size(), rupees_.size()})
    out.io(n);
  fields(*this, out);
}

void Horde::load(StateReader& in) {
  in.expect(signals_.size(), "signals");
  in.expect(features_.size(), "feature maps");
  in.expect(probs_.size(), "policy probabilities");
  in.expect(banks_.size(), "banks");
  in.expect(solos_.size(), "solo demons");
  in.expect(reports_.size(), "demons");
  in.expect(rupees_.size(), "RUPEE monitors (run.log.metrics must list rupee as when the checkpoint was written)");
  fields(*this, in);
  if (signals_.size() != next_signals_.size() || arrived_.size() != signals_.size() ||
      probs_.size() != next_probs_.size())
    in.fail("inconsistent Horde state");
}

}  // namespace horde
