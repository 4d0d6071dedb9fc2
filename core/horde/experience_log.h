// Recorded experience: a run writes every time step it saw (signals, reward, discount, step
// type) and the action its behaviour took with π_b(A|S); the replay environment reads the
// file back so that demons can be learned offline from saved tuples (paper §6). Replaying
// with the same demons gives bit-identical predictions: values are stored as raw doubles.
// The format is in docs/EXPERIENCE_FORMAT.md.
#pragma once

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/environments/environment.h"
#include "core/horde/horde.h"

namespace horde {

// A malformed or unreadable experience file: what() is "FILE: byte N: what was expected".
class ExperienceFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown by the replay environment when the recording has no more steps.
class EndOfExperience : public std::runtime_error {
 public:
  EndOfExperience() : std::runtime_error("end of recorded experience") {}
};

class ExperienceWriter {
 public:
  // Creates `path` (ExperienceFileError if it cannot) for an environment with these signals.
  ExperienceWriter(const std::string& path, const SignalTable& signals, std::size_t actions);
  // Reopens a file this writer made, cut back to its first `bytes` (which hold `records`
  // time steps): a resumed run continues the recording of its checkpoint.
  ExperienceWriter(const std::string& path, const SignalTable& signals, std::uint64_t bytes, std::uint64_t records);
  // Writes the Horde's current state: call after Horde::start() and after every Horde::step()
  // (driven from outside: after every begin() and step(ts)). After a step that ended an episode
  // it writes the terminal step, then (self-driven) the new first step.
  void record(const Horde& horde);
  void flush();                                          // pushes buffered bytes to the file
  std::uint64_t records() const noexcept { return records_; }  // time steps written
  std::uint64_t bytes();                                 // the file's size with everything written so far

 private:
  void write_step(StepType type, double reward, double discount, std::span<const double> observation,
                  const Index* action, double behaviour_prob);
  std::string path_;
  std::ofstream out_;
  std::size_t signals_;
  std::uint64_t records_ = 0;
};

// An Environment that replays a recording, and the ActionSource that supplies its actions.
class ReplayEnvironment final : public Environment, public ActionSource {
 public:
  explicit ReplayEnvironment(const std::string& path);  // reads the header (ExperienceFileError)
  std::pair<Index, double> next_action() override;     // the recorded A and π_b(A|S)
  const std::string& path() const noexcept { return path_; }
  bool checkpointable() const noexcept override { return true; }  // saves its file position

 private:
  struct Opened {  // the file, positioned after its header
    std::ifstream in;
    std::vector<std::string> signals;
    std::vector<std::optional<SignalRange>> ranges;  // declared ranges (version 2), else none
    std::size_t actions;
  };
  static Opened open(const std::string& path);
  ReplayEnvironment(const std::string& path, Opened opened);
  void begin_episode(Rng& rng) override;
  Outcome transition(Index action, Rng& rng) override;
  bool read_record(StepType& type, double& reward, double& discount);  // false at the end of the file
  [[noreturn]] void fail(const std::string& what);
  void save_state(StateWriter& out) const override;  // file position and the current record's action
  void load_state(StateReader& in) override;

  std::string path_;
  std::ifstream in_;
  bool has_action_ = false;     // the current record carries an action
  Index action_ = 0;            // recorded action of the current record
  double behaviour_prob_ = 1;   // recorded π_b of the current record
};

}  // namespace horde
