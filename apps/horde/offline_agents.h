// `horde evaluate RUN_DIR --agents-from DIR1,DIR2,...`: a soccer series' learning agents take
// their Hordes from offline runs (one per agent, in slot order: each the replay environment
// relearning that agent's experience_agent<slot>.hxp) instead of the series' own checkpoint,
// so that the offline policy can be played frozen on the same held-out games as the online one
// (scripts/offline_relearn.sh does the whole check).
//
// An offline folder is accepted when it is a finished replay run (status done, environment
// type replay, a checkpoint of its last step, and, when it replayed the series' own file of the
// agent, as many steps as the agent's decisions) of the series' model: its config.yaml without
// the environment and run sections (and the Lua copies it names) equals the series'. Only the
// Horde's part of its checkpoint is read (the replay's file position after it is not).
#pragma once

#include <string>
#include <vector>

#include "apps/horde/json_file.h"
#include "soccer/role_series.h"

namespace horde {

// Loads agent k's Horde of `series` from folders[k]. `series_yaml` is the series' config.yaml,
// `series_folder` the series (its lua/ copies). UsageError naming the folder and what is wrong:
// a folder count other than the learning agents', a folder that is not a finished replay run,
// a model that differs, a checkpoint that does not load; parameter sharing is refused (the
// agents' weights are one set, which no replay of one agent's stream reproduces).
// Returns, per agent, {"slot", "folder", "replayed"} (the experience file it relearned).
Json load_offline_agents(soccer::RoleSeries& series, const soccer::RoleSeriesConfig& config,
                         const std::string& series_folder, const std::string& series_yaml,
                         const std::vector<std::string>& folders);

// Per agent, whether its Horde's weights (every demon's, copy_weights) equal `other`'s bit for
// bit: the offline agents against the series' checkpoint.
std::vector<bool> same_weights(const soccer::RoleSeries& series, const soccer::RoleSeries& other);

}  // namespace horde
