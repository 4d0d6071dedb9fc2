// scripts/horde-completion.bash against the subcommand table (apps/horde/commands.h): the
// script is static (it needs nothing but bash), so this test keeps the two from drifting. It
// must name exactly the table's subcommands (version as --version), offer each its table
// options and --help, and complete the positional words of each in its `case $command` block.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "apps/horde/commands.h"

namespace horde {
namespace {

std::string completion_script() {
  std::ifstream in(std::string(HORDE_SOURCE_DIR) + "/scripts/horde-completion.bash");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// What completion may offer after `horde`: every subcommand but version, typed --version.
std::vector<std::string> typed_commands() {
  std::vector<std::string> names;
  for (const Subcommand& s : subcommands())
    if (s.name != "version") names.push_back(s.name);
  return names;
}

TEST(CompletionTable, NamesExactlyTheTableSubcommands) {
  const std::string script = completion_script();
  ASSERT_FALSE(script.empty()) << "scripts/horde-completion.bash not found";
  std::smatch m;
  ASSERT_TRUE(std::regex_search(script, m, std::regex("\n_horde_commands=\"([^\"]*)\"")));
  EXPECT_EQ(words(m[1]), typed_commands());
  EXPECT_NE(script.find("\"$_horde_commands --help --version\""), std::string::npos)
      << "the first word completes to the subcommands, --help and --version";
}

TEST(CompletionTable, OffersEachSubcommandItsTableOptions) {
  const std::string script = completion_script();
  const auto begin = script.find("declare -gA _horde_options=(");
  ASSERT_NE(begin, std::string::npos);
  const std::string block = script.substr(begin, script.find("\n)", begin) - begin);
  std::map<std::string, std::vector<std::string>> offered;
  const std::regex entry("\\[([a-z-]+)\\]=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(block.begin(), block.end(), entry); it != std::sregex_iterator(); ++it)
    offered[(*it)[1]] = words((*it)[2]);
  std::map<std::string, std::vector<std::string>> expected;
  for (const Subcommand& s : subcommands()) {
    if (s.name == "version") continue;
    std::vector<std::string> options = s.options;
    if (s.name != "help") options.push_back("--help");  // after help come command names
    expected[s.name] = options;
  }
  EXPECT_EQ(offered, expected);
}

TEST(CompletionTable, CompletesThePositionalWordsOfEverySubcommand) {
  const std::string script = completion_script();
  const auto begin = script.find("  case $command in\n");
  ASSERT_NE(begin, std::string::npos);
  const std::string block = script.substr(begin, script.find("\n  esac", begin) - begin);
  std::multiset<std::string> handled;
  const std::regex pattern("\n    ([a-z| -]+)\\)\n");
  for (auto it = std::sregex_iterator(block.begin(), block.end(), pattern); it != std::sregex_iterator(); ++it) {
    std::string names = (*it)[1];
    for (char& ch : names)
      if (ch == '|') ch = ' ';
    for (const std::string& name : words(names)) handled.insert(name);
  }
  const std::vector<std::string> commands = typed_commands();
  EXPECT_EQ(handled, std::multiset<std::string>(commands.begin(), commands.end()));
}

}  // namespace
}  // namespace horde
