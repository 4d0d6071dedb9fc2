#include "apps/horde/episode_log.h"

#include <algorithm>
#include <cstdio>

#include "core/horde/learner_kinds.h"

namespace horde {

EpisodeLog::EpisodeLog(const HordeModel& model) {
  const auto& demons = model.demons();
  for (std::size_t d = 0; d < demons.size(); ++d) {
    if (!learner_kind(demons[d].decl.learner).own_target) continue;  // controllers: their returns
    demons_.push_back(static_cast<Index>(d));
    names_.push_back(demons[d].decl.name);
    rewards_.push_back(demons[d].reward);
  }
  open_.assign(demons_.size(), 0.0);
}

std::string EpisodeLog::header() const {
  std::string text = "episode,end_step,length";
  for (const auto& name : names_) text += ",return_" + name;
  return text + ",wall_time\n";
}

void EpisodeLog::after_step(const Horde& horde, std::uint64_t length, double wall_time, CsvLog& file) {
  const auto signals = horde.arrived_signals();
  for (std::size_t k = 0; k < rewards_.size(); ++k) open_[k] += signals[rewards_[k]];
  if (!horde.episode_ended()) return;
  std::string row = std::to_string(horde.episodes()) + "," + std::to_string(horde.steps()) + "," + std::to_string(length);
  char buf[40];
  for (double r : open_) {
    std::snprintf(buf, sizeof buf, ",%.9g", r);
    row += buf;
  }
  std::snprintf(buf, sizeof buf, ",%.3f", wall_time);
  file.line(row + buf);
  returns_.insert(returns_.end(), open_.begin(), open_.end());
  std::fill(open_.begin(), open_.end(), 0.0);
}

double EpisodeLog::mean_return_last(std::size_t k, std::size_t tail) const {
  const std::size_t n = episodes(), first = n > tail ? n - tail : 0;
  if (n == first) return 0;
  double sum = 0;
  for (std::size_t e = first; e < n; ++e) sum += returns_[e * demons_.size() + k];
  return sum / static_cast<double>(n - first);
}

}  // namespace horde
