// A running Horde (MuJoCo's mjData beside the model): the per-run state of every demon and
// the step that drives them all from one stream of experience. One step, as DESIGN.md:
//   observe S_{t+1} -> derived signals -> each distinct φ once -> learn every demon
//   (banks in parallel, then the solo control demons) -> monitors -> policies at S_{t+1}
//   -> the behaviour picks A_{t+1}.
// No allocation after construction. Results are bit-identical for any thread count.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/environments/environment.h"
#include "core/horde/model.h"
#include "core/horde/thread_pool.h"
#include "core/monitors/rupee.h"
#include "core/monitors/ude.h"
#include "core/policies/policy.h"
#include "core/rng.h"

namespace horde {

// Where the actions come from: the behaviour policy (online), or a recorded stream.
class ActionSource {
 public:
  virtual ~ActionSource() = default;
  // The action taken at the current state and its behaviour probability π_b(A|S).
  virtual std::pair<Index, double> next_action() = 0;
};

// What one demon reported in the last step.
struct DemonReport {
  Real prediction = 0;  // v(S_t) (or Q(S_t, A_t)) before the update
  Real delta = 0;       // δ_t
  Real ude = 0;         // UDE after this step
  Real rupee = 0;       // RUPEE after this step (0 unless monitor_rupee() was called)
};

class Horde {
 public:
  // model must outlive the Horde; env is stepped by it. seed names every random stream.
  Horde(const HordeModel& model, Environment& env, std::uint64_t seed, std::size_t threads = 1);
  // A Horde driven from outside (several agents of one game, a Python simulator): no
  // environment of its own; the caller hands it every time step through begin() and step(ts).
  // The time steps' observations follow the signal table the model was compiled against.
  Horde(const HordeModel& model, std::uint64_t seed, std::size_t threads = 1);
  ~Horde();

  void set_action_source(ActionSource* source) noexcept { action_source_ = source; }  // null: the behaviour
  // From now on, RUPEE (core/monitors/rupee.h) is computed for every demon each step, from its
  // δ, φ_t and trace after the update. Costs two vectors of the demon's weight size per demon
  // and O(|e|) per demon per step; std::invalid_argument if they would exceed memory_limit bytes.
  void monitor_rupee(std::size_t memory_limit = kRupeeMemoryLimit);
  static constexpr std::size_t kRupeeMemoryLimit = std::size_t{4} << 30;  // bytes of RUPEE vectors
  static std::size_t rupee_bytes(const HordeModel& model);  // what monitor_rupee() would allocate
  bool monitors_rupee() const noexcept { return !rupees_.empty(); }
  void start();  // resets the environment (seeded), computes S_0 and chooses A_0
  void step();   // one transition S_t, A_t -> S_{t+1} and every demon's update

  // Driven from outside. begin(first) opens an episode at a first time step (traces cleared,
  // S_0 computed, A_0 chosen); step(ts) learns from the transition S_t, A_t -> ts and, unless
  // ts ends the episode, chooses A_{t+1}. After a last step the Horde waits for the next
  // begin(). The self-driven step() is exactly step(env.step(action())) plus begin(env.reset()).
  void begin(const TimeStep& first);
  void step(const TimeStep& ts);
  // Frozen: the action the behaviour policy finds most likely at the time step's state (the
  // greedy action of an ε-greedy controller; ties to the lowest action), with no learning, no
  // random draw and S_t, A_t untouched. For evaluating a learned policy on held-out games.
  Index most_likely_action(const TimeStep& ts);
  // The same for any policy of the model (its index in model().policies()), e.g. the greedy
  // target of a controller that learned from another behaviour.
  Index most_likely_action(const TimeStep& ts, Index policy);
  bool in_episode() const noexcept { return started_ && !episode_ended_; }  // step(ts) may be called

  // Parameter sharing (several agents, one set of weights; soccer/role_series.h): every demon
  // of this Horde learns into owner's weights for the same demon (θ, w, an actor's u, the
  // banks' rows), while this Horde keeps its own traces, monitors, signals and random stream.
  // owner: a Horde of the same model that outlives this one (std::invalid_argument if not of
  // the same model). Call right after construction, before begin(). The Hordes that share then
  // take turns, one at a time: begin_turn() before a turn (the sums a learner keeps over its
  // weights, such as eᵀw, recomputed from what the others changed), then begin() or step(ts),
  // then end_turn() (every update still pending applied, so the next one reads exact weights).
  void share_weights_of(Horde& owner);
  bool shares_weights() const noexcept { return shares_weights_; }  // share_weights_of was called
  void begin_turn();
  void end_turn();
  bool driven_externally() const noexcept { return env_ == nullptr; }      // built without an environment

  std::uint64_t steps() const noexcept { return steps_; }        // transitions so far
  std::uint64_t episodes() const noexcept { return episodes_; }  // episodes finished
  std::uint64_t episode_steps() const noexcept { return episode_steps_; }
  // The last transition's outcome: its reward, discount and step type (valid after a reset too).
  const TimeStep& last_step() const noexcept { return last_step_; }
  // Signals of the state the last transition arrived in (the terminal state when it ended an
  // episode; signals() is then already the next episode's first state).
  std::span<const double> arrived_signals() const noexcept { return episode_ended_ ? arrived_ : signals_; }
  bool episode_ended() const noexcept { return episode_ended_; }        // the last step ended an episode
  std::span<const double> signals() const noexcept { return signals_; }  // every signal slot at S_t
  Index action() const noexcept { return action_; }                     // A_t, about to be taken
  Real behaviour_probability() const noexcept { return behaviour_prob_; }  // π_b(A_t|S_t)
  std::span<const Real> policy(Index p) const noexcept;                 // π_p(·|S_t)
  const DemonReport& report(Index demon) const noexcept { return reports_[demon]; }
  std::span<const DemonReport> reports() const noexcept { return reports_; }
  Real predict(Index demon) const;  // the demon's current prediction at S_t (value; Q(S_t,A_t) for action values)
  // The demon's weight i: v_i, θ_i of action values (interleaved, i = feature·A + action), or
  // off_pac's critic v_i. For inspection and tests (a solo demon's read costs O(trace)).
  Real weight(Index demon, std::size_t i) const;
  std::size_t weight_size(Index demon) const;  // length of the demon's weight vector (the i of weight())
  // A solo demon's weights in place (gq, greedy_gq: θ interleaved as in weight(); off_pac: the
  // critic's v), deferred updates applied by this call; empty for a bank demon. The span stays
  // valid for the Horde's life; its values lag the truth after later steps until called again.
  std::span<const Real> solo_weights(Index demon) const;
  // Every weight of a demon into out (weight_size() values): a bank's true weights, which its
  // lazy layout does not store in one place (O(weight size)).
  void copy_weights(Index demon, std::span<Real> out) const;
  const HordeModel& model() const noexcept { return model_; }
  std::size_t threads() const noexcept { return pool_.threads(); }
  std::size_t bank_parts(std::size_t bank) const { return chunks_.at(bank); }  // demon ranges run in parallel
  const PredictionBank& bank(Index b) const { return *banks_[b]; }
  // Checkpoints (core/horde/state_archive.h): every demon's weights and traces, the monitors,
  // the signals, features and policies at S_t, the action, the counters, the behaviour's
  // random stream and the environment (CheckpointError if it cannot be saved). Call between
  // steps, after start(). load() restores them into a Horde built from the same model on an
  // environment built with the same options (any thread count); the next step() then
  // continues exactly as the saved Horde's would. Lua functions are assumed pure.
  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  struct Solo;  // one solo learner (learner_kinds.h: SoloLearner) and its scratch

  void observe(const TimeStep& ts, std::vector<double>& signals);     // env obs + runtime + derived signals
  void encode(const std::vector<double>& signals, std::vector<SparseVector>& features);
  void evaluate_policies(const std::vector<double>& signals, const std::vector<SparseVector>& features,
                         std::vector<Real>& probs);
  void learn(const TimeStep& ts);
  void transition(const TimeStep& ts);      // S_{t+1} from ts, every demon's update, the counters
  void open_episode(const TimeStep& first); // traces cleared, S_0 from first
  void check_observation(const TimeStep& ts) const;  // external steps: the model's signal count
  void choose_action();
  void begin_episode();
  void check_finite();
  template <class Self, class Archive>
  static void fields(Self& self, Archive& archive);  // the members save() and load() move
  void set_initial_weights();  // the demons' declared initial_weights or initial_value (the model checked them)
  void set_weights(Index demon, const std::vector<double>& weights);  // one demon's whole weight vector
  void update_rupee(Index demon);  // RUPEE of one demon after learn() (before traces are cleared)

  const HordeModel& model_;
  Environment* env_;  // null when driven from outside
  std::uint64_t seed_;
  ThreadPool pool_;
  ActionSource* action_source_ = nullptr;
  Rng behaviour_rng_;

  std::vector<double> signals_, next_signals_;         // every slot at S_t and S_{t+1}
  std::vector<double> arrived_;                        // S_{t+1} of a transition that ended an episode
  TimeStep last_step_;                                 // outcome of the last transition (no observation)
  std::vector<SparseVector> features_, next_features_; // per feature map
  std::vector<std::unique_ptr<Policy>> policy_objects_;
  std::vector<Real> probs_, next_probs_;               // policies × actions at S_t, S_{t+1}
  std::vector<Real> preferences_;                      // scratch, A values
  std::vector<std::unique_ptr<PredictionBank>> banks_;
  std::vector<std::vector<ColumnStep>> columns_;       // per bank, per column
  std::vector<std::vector<Real>> rewards_, zs_;        // per bank, per demon slot
  std::vector<std::unique_ptr<Solo>> solos_;
  std::vector<std::pair<Index, std::size_t>> tasks_;   // (bank, chunk) work items of phase 2, then solos
  std::vector<std::size_t> chunks_;                    // per bank: number of demon chunks
  std::vector<DemonReport> reports_;
  std::vector<Ude> udes_;
  std::vector<Rupee> rupees_;                          // per demon, when monitored (else empty)
  std::vector<SparseVector> rupee_phi_;                // per demon: φ in weight space (action values: φ(S,A))

  Index action_ = 0;
  Real behaviour_prob_ = 1;
  std::uint64_t steps_ = 0, episodes_ = 0, episode_steps_ = 0;
  bool episode_ended_ = false;
  bool started_ = false;
  bool needs_next_policies_ = false;  // a GQ demon needs π(·|S_{t+1}) before the update
  bool shares_weights_ = false;       // the weights are another Horde's (share_weights_of)
};

// Thrown when a demon's prediction or δ becomes NaN or infinite.
class DivergenceError : public std::runtime_error {
 public:
  DivergenceError(std::string demon, std::string origin, std::uint64_t step, std::string what);
  const std::string& demon() const noexcept { return demon_; }
  const std::string& origin() const noexcept { return origin_; }
  std::uint64_t step() const noexcept { return step_; }

 private:
  std::string demon_, origin_;
  std::uint64_t step_;
};

}  // namespace horde
