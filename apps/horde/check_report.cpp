// The report of `horde check` (and of horde.Model.check() in Python).
#include "apps/horde/check_report.h"

#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

#include "apps/horde/memory_estimate.h"
#include "soccer/soccer_roles.h"

namespace horde {
namespace {

std::string megabytes(double bytes) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << bytes / (1024.0 * 1024.0) << " MiB";
  return out.str();
}

// The series a soccer_roles config plays.
void print_series(const soccer::SoccerRolesEnvironment& env, std::ostream& out) {
  const soccer::RoleSeriesConfig& c = env.config();
  out << "series: " << c.games << " games, " << c.team_size << "v" << c.team_size << ", " << c.team
            << " against ";
  for (std::size_t k = 0; k < c.opponents.size(); ++k) out << (k ? ", " : "") << c.opponents[k];
  if (c.opponents.size() > 1) out << " (round robin by game)";
  out << "; " << env.state_variables() << " state variables";
  if (c.learning())
    out << "; " << c.team_size - 1 << " learning agents, each its own Horde of the demons below"
              << (c.parameter_sharing ? ", all updating one set of weights (parameter sharing)" : "");
  out << "\n";
}

}  // namespace

void write_check_report(const std::string& name, const LoadedHorde& loaded, std::ostream& out) {
  const Environment& env = *loaded.compiled.environment;
  out << name << ": ok\n";
  out << "environment: " << env.name() << " (" << env.signals().size() << " signals, " << env.num_actions()
            << " actions)\n";
  const auto* soccer = dynamic_cast<const soccer::SoccerRolesEnvironment*>(&env);
  if (soccer) print_series(*soccer, out);
  if (!loaded.compiled.model) {
    out << "demons: none (the environment plays on its own)\n";
    return;
  }
  const HordeModel& m = *loaded.compiled.model;
  out << "signals: " << m.signal_names().size() << " (" << loaded.compiled.derived_signals
            << " derived from function slots, each computed once per step)\n";
  out << "feature maps: " << m.feature_maps().size() << "\n";
  for (const auto& f : m.feature_maps())
    out << "  " << f.name << ": " << f.map->max_active() << " active of " << f.map->memory() << "\n";
  std::map<std::string, int> kinds;
  for (const auto& d : m.demons()) ++kinds[learner_kind_name(d.decl.learner)];
  out << "demons: " << m.demons().size() << " (";
  bool first = true;
  for (const auto& [k, n] : kinds) {
    out << (first ? "" : ", ") << n << " " << k;
    first = false;
  }
  out << ")\n";
  double bytes = 0;
  out << "banks: " << m.banks().size() << "\n";
  for (std::size_t b = 0; b < m.banks().size(); ++b) {
    const CompiledBank& bank = m.banks()[b];
    const double reserved = bank_bytes(m, b);
    bytes += reserved;
    out << "  bank " << b << ": " << bank.demons.size() << " "
              << (bank.kind == PredictionKind::gtd ? "gtd" : bank.kind == PredictionKind::td ? "td" : "emphatic_td")
              << " demons over '" << m.feature_maps()[bank.features].name << "', " << bank.columns.size()
              << " trace column(s), weights and traces " << megabytes(reserved)
              << " reserved (resident only where touched)\n";
  }
  for (Index id : m.solo_demons()) {
    const CompiledDemon& d = m.demons()[id];
    const double b = solo_bytes(m, id);
    bytes += b;
    out << "  solo " << learner_kind_name(d.decl.learner) << " demon '" << d.decl.name << "': " << megabytes(b)
              << "\n";
  }
  out << "policies: " << m.policies().size() << ", behaviour '" << m.policies()[m.behaviour()].decl.name
            << "'\n";
  out << "weight memory: " << megabytes(bytes) << " reserved at most (weights and traces)";
  if (soccer) {
    const int agents = soccer->config().team_size - 1;
    if (soccer->config().parameter_sharing)
      out << ", one set shared by the " << agents << " learning agents (parameter sharing)";
    else
      out << " per learning agent, " << megabytes(bytes * agents) << " for the " << agents << " agents";
  }
  out << "\n";
}

}  // namespace horde
