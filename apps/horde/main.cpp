// horde: the user's door to the Horde runtime (see `horde help`). The subcommands are the
// rows of one table (commands.h).
#include <cstdio>
#include <exception>
#include <iostream>

#include "apps/horde/commands.h"
#include "soccer/soccer_roles.h"

int main(int argc, char** argv) {
  using namespace horde;
  soccer::register_soccer_environments();
  CommandLine c;
  try {
    c = parse_command_line(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "horde: error: " << e.what() << "\n" << usage();
    return 2;
  }
  try {
    if (c.help) {
      std::cout << command_usage(c.command);
      return 0;
    }
    return find_subcommand(c.command)->run(c);
  } catch (const UsageError& e) {
    std::cerr << "horde: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "horde: error: " << e.what() << "\n";
    return 1;
  }
}
