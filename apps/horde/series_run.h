// `horde run` on a soccer_roles config: plays the series (soccer/role_series.h for a learning
// team, the fixed strategy otherwise) and keeps a run folder like any other run, plus
// games.csv (one row per game), baseline.csv (run.compare_with, the same game seeds),
// sim.yaml (the resolved simulator parameters) and, for a learning team, metrics.csv with the
// demons of every agent (agent<slot>.<demon>) at each game's end. Checkpoints at game
// boundaries (run.checkpoint_every games) and --resume continue bit-identically.
#pragma once

#include "apps/horde/command_line.h"
#include "apps/horde/load_horde.h"
#include "apps/horde/recorded_config.h"
#include "apps/horde/run_record.h"
#include "soccer/soccer_roles.h"

namespace horde {

// A fresh series run (exit status as commands.h).
int run_role_series(const CommandLine& c, LoadedHorde& loaded, const RunSettings& run,
                    const soccer::SoccerRolesEnvironment& env);
// Continues the series of `record` from its checkpoint (`config`: its recorded config, and the
// extension when environment.games grows).
int resume_role_series(const CommandLine& c, RunRecord record, ResumedConfig& config,
                       const soccer::SoccerRolesEnvironment& env);

}  // namespace horde
