#include "apps/horde/interval_means.h"

#include <algorithm>
#include <cstdio>

#include "core/horde/horde.h"

namespace horde {

namespace {

constexpr const char* kMetricNames[] = {"prediction", "td_error", "ude", "rupee"};

double metric_value(const DemonReport& r, int metric) {
  switch (metric) {
    case 0: return r.prediction;
    case 1: return r.delta;
    case 2: return r.ude;
    default: return r.rupee;
  }
}

}  // namespace

void IntervalMeans::track(const Horde& horde, const std::vector<std::string>& wanted) {
  metrics_.clear();
  for (int m = 0; m < 4; ++m)
    if (std::find(wanted.begin(), wanted.end(), kMetricNames[m]) != wanted.end()) metrics_.push_back(m);
  sums_.assign(horde.model().demons().size() * metrics_.size(), 0.0);
  steps_ = 0;
}

void IntervalMeans::add(const Horde& horde) {
  const std::size_t m = metrics_.size();
  const auto reports = horde.reports();
  for (std::size_t d = 0; d < reports.size(); ++d)
    for (std::size_t k = 0; k < m; ++k) sums_[d * m + k] += metric_value(reports[d], metrics_[k]);
  ++steps_;
}

void IntervalMeans::write_rows(MetricsWriter& metrics, const Horde& horde) {
  if (steps_ == 0) return;
  const std::size_t m = metrics_.size();
  const auto& demons = horde.model().demons();
  char metric[32];
  for (std::size_t d = 0; d < demons.size(); ++d)
    for (std::size_t k = 0; k < m; ++k) {
      std::snprintf(metric, sizeof metric, "%s_mean", kMetricNames[metrics_[k]]);
      metrics.row(horde.steps(), demons[d].decl.name, metric, sums_[d * m + k] / static_cast<double>(steps_));
    }
  std::fill(sums_.begin(), sums_.end(), 0.0);
  steps_ = 0;
  metrics.check();
}

}  // namespace horde
