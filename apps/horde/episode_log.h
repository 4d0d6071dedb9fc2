// The per-episode record of a normal run (episodes.csv): one row per finished episode with
// its number (from 1), the step it ended at, its length, the return of each control demon
// (greedy_gq, off_pac: a column return_<demon>, the sum of that demon's cumulant r over the
// episode) and the wall time in seconds since the run began. The open episode's sums and
// every finished episode's returns go into checkpoints, so a resumed run continues the file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "apps/horde/csv_log.h"
#include "core/horde/horde.h"

namespace horde {

class EpisodeLog {
 public:
  explicit EpisodeLog(const HordeModel& model);  // one return column per control demon of `model`

  std::string header() const;  // the CSV header line, with its newline
  // After each step: adds every control demon's r(S_{t+1}); when the step ended an episode,
  // writes its row (`length` steps, `wall_time` s) into `file` and opens the next.
  void after_step(const Horde& horde, std::uint64_t length, double wall_time, CsvLog& file);

  std::size_t control_demons() const { return demons_.size(); }
  const std::string& demon_name(std::size_t k) const { return names_[k]; }  // k < control_demons()
  std::size_t episodes() const { return control_demons() ? returns_.size() / control_demons() : 0; }
  // The mean return of control demon k over the last `tail` finished episodes (all when fewer).
  double mean_return_last(std::size_t k, std::size_t tail) const;

  // Checkpoints: the open episode's sums, then every finished episode's returns.
  template <class Archive>
  void fields(Archive& a) {
    a.section("episodes");
    a.io(open_);
    a.io(returns_);
  }

 private:
  std::vector<Index> demons_;       // demon ids of the control demons
  std::vector<std::string> names_;  // their names
  std::vector<Index> rewards_;      // their cumulant r's signal slots
  std::vector<double> open_;        // per control demon, Σ r of the open episode
  std::vector<double> returns_;     // finished episodes × control demons, row by row
};

}  // namespace horde
