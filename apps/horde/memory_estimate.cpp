#include "apps/horde/memory_estimate.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <sstream>
#include <vector>

#include "core/horde/learner_kinds.h"

namespace horde {
namespace {

constexpr double kTraceEntryBytes = 64;            // a trace entry's share of the packed, staged and scratch arrays
constexpr double kTraceFixedBytes = 32 * 1024;     // the trace's histograms
constexpr double kMostTraceWeights = 1073741823;   // LazyTrace indexes below 2^30

std::string mebibytes(double bytes) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << bytes / (1024.0 * 1024.0) << " MiB";
  return out.str();
}

// Weights of a solo demon's largest traced vector (θ of state-action values, or Off-PAC's u).
double solo_weights(const HordeModel& model, const CompiledDemon& d) {
  const double rows = model.feature_maps()[d.features].map->memory();
  const double actions = static_cast<double>(model.actions());
  if (!learner_kind(d.decl.learner).actor) return rows * actions;
  const Index actor = d.actor_features == kNone ? d.features : d.actor_features;
  return std::max(rows, static_cast<double>(model.feature_maps()[actor].map->memory()) * actions);
}

}  // namespace

double lazy_trace_bytes(double weights, std::size_t cap) {
  const double room = std::min(weights, static_cast<double>(cap) + 8192);
  return weights * sizeof(std::int32_t) + room * kTraceEntryBytes + kTraceFixedBytes;
}

double traced_weight_bytes(double weights, std::size_t cap) {
  return weights * 2 * sizeof(Real) + lazy_trace_bytes(weights, cap);
}

double bank_bytes(const HordeModel& model, std::size_t b) {
  const CompiledBank& bank = model.banks()[b];
  const double rows = model.feature_maps()[bank.features].map->memory();
  const double arrays = bank.kind == PredictionKind::gtd ? 2 : 1;
  const double demons = static_cast<double>(bank.demons.size());
  const double columns = static_cast<double>(bank.columns.size());
  // The weights are rows x demons per array; each trace column is bounded by one lazy trace over the rows.
  return rows * demons * sizeof(Real) * arrays + columns * lazy_trace_bytes(rows, bank.trace.cap);
}

double solo_bytes(const HordeModel& model, Index id) {
  const CompiledDemon& d = model.demons()[id];
  const double rows = model.feature_maps()[d.features].map->memory();
  if (!learner_kind(d.decl.learner).actor) return traced_weight_bytes(solo_weights(model, d), d.decl.trace.cap);
  const Index actor = d.actor_features == kNone ? d.features : d.actor_features;
  const double actor_weights = static_cast<double>(model.feature_maps()[actor].map->memory()) *
                               static_cast<double>(model.actions());
  return traced_weight_bytes(rows, d.decl.trace.cap) + traced_weight_bytes(actor_weights, d.decl.actor_trace.cap);
}

double horde_bytes(const HordeModel& model) {
  double bytes = 0;
  for (std::size_t b = 0; b < model.banks().size(); ++b) bytes += bank_bytes(model, b);
  for (Index id : model.solo_demons()) bytes += solo_bytes(model, id);
  return bytes;
}

double machine_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0;
}

bool require_memory_fits(const HordeModel& model, int hordes, const Spec& config, Diagnostics& diagnostics) {
  // The feature map that holds the most bytes is where the fix goes.
  std::vector<double> per_map(model.feature_maps().size(), 0);
  for (std::size_t b = 0; b < model.banks().size(); ++b) per_map[model.banks()[b].features] += bank_bytes(model, b);
  for (Index id : model.solo_demons()) per_map[model.demons()[id].features] += solo_bytes(model, id);
  const std::size_t largest = static_cast<std::size_t>(std::max_element(per_map.begin(), per_map.end()) - per_map.begin());
  const std::string map_name = model.feature_maps().empty() ? "" : model.feature_maps()[largest].name;
  auto located_error = [&](const std::string& message) {
    KeyPath path = KeyPath().key("features").key(map_name);
    const Spec* map = config.at(path);
    const Spec* size = map && map->is_map() ? (map->find("memory") ? map->find("memory") : map->find("size")) : nullptr;
    if (size) path = path.key(map->find("memory") ? "memory" : "size");
    diagnostics.error(size ? size->location() : map ? map->location() : config.location(), path, message);
  };
  for (Index id : model.solo_demons()) {
    const CompiledDemon& d = model.demons()[id];
    const double weights = solo_weights(model, d);
    if (weights > kMostTraceWeights) {
      std::ostringstream message;
      message << "demon '" << d.decl.name << "' would hold " << std::setprecision(4) << weights
              << " weights in one vector; a " << learner_kind_name(d.decl.learner)
              << " learner's trace indexes at most 2^30 - 1 (make the feature map smaller)";
      located_error(message.str());
      return false;
    }
  }
  const double needed = horde_bytes(model) * hordes, available = machine_bytes();
  if (available > 0 && needed > available) {
    located_error("the demons' weights and traces need up to " + mebibytes(needed) +
                  (hordes > 1 ? " (" + std::to_string(hordes) + " learning agents)" : std::string()) +
                  ", more than this machine's " + mebibytes(available) + " of memory (make '" + map_name +
                  "' smaller or declare fewer demons)");
    return false;
  }
  return true;
}

}  // namespace horde
