// horde --version: the program's version and the git commit it was built from.
#include <iostream>

#include "apps/horde/build_info.h"
#include "apps/horde/commands.h"

namespace horde {

int version_command(const CommandLine&) {
  std::cout << "horde " << build_version() << " (git " << build_commit() << (build_dirty() ? ", dirty" : "") << ", "
            << build_type() << ", " << build_compiler() << ")\n";
  return 0;
}

}  // namespace horde
