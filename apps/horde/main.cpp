// horde: the user's door to the Horde runtime (see `horde help`).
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
    if (c.command == "help") {
      std::cout << (c.positional.empty() ? usage() : command_usage(c.positional[0]));
      return 0;
    }
    if (c.command == "version") return version_command(c);
    if (c.command == "sweep" || (c.command == "run" && c.multirun)) return sweep_command(c);
    if (c.command == "run") return run_command(c);
    if (c.command == "evaluate") return evaluate_command(c);
    if (c.command == "plot") return plot_command(c);
    if (c.command == "run-cell") return run_cell_command(c);
    if (c.command == "report") return report_command(c);
    if (c.command == "check") return check_command(c);
    if (c.command == "print-config") return print_config_command(c);
    if (c.command == "diff") return diff_command(c);
    return list_command(c);
  } catch (const UsageError& e) {
    std::cerr << "horde: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "horde: error: " << e.what() << "\n";
    return 1;
  }
}
