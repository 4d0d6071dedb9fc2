// The report of `horde check`: the environment, the series (soccer), the signals, feature
// maps, demons by learner kind, banks, solo demons, policies and the weight memory reserved.
#pragma once

#include <iosfwd>
#include <string>

#include "apps/horde/load_horde.h"

namespace horde {

// Writes the report of a config that loaded and compiled (`loaded.ok()`); `name` heads it
// ("NAME: ok").
void write_check_report(const std::string& name, const LoadedHorde& loaded, std::ostream& out);

}  // namespace horde
