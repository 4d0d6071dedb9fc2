// What every run folder holds besides its results, written before the first step: the
// resolved config.yaml, overrides.txt, copies of the config's files (Lua under lua/, the
// others under config/) and meta.json (provenance: commit, seed, host, compiler, hash).
#pragma once

#include <cstdint>
#include <string>

#include "apps/horde/command_line.h"
#include "apps/horde/load_horde.h"
#include "apps/horde/run_record.h"

namespace horde {

// Writes status "running", config.yaml (`yaml`), overrides.txt, the file copies and meta.json.
void write_run_inputs(const RunRecord& record, const CommandLine& c, const LoadedHorde& loaded, const std::string& yaml,
                      const RunSettings& run);

// meta.json gains end_time (now) and end_status; every end of a run (done, interrupted, failed)
// calls it. A resumed run's meta.json keeps its first start_time and gets the latest end_time.
void finish_meta(const RunRecord& record, const std::string& status);

// x in hexadecimal (config hashes).
std::string hex(std::uint64_t x);

}  // namespace horde
