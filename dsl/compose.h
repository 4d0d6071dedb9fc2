// Composition of config files: a config (YAML, or Lua when the name ends in `.lua`) may
// name base configs in `include:` (a path or a list of paths, relative to the including
// file). Bases are merged in order, then the file's own values on top (see merge.h), so
// later values override earlier ones. Include cycles are reported with the whole chain,
// missing files at the include that names them.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/config_limits.h"
#include "dsl/diagnostics.h"
#include "dsl/lua/lua_context.h"
#include "dsl/spec.h"

namespace horde {

class Composer {
 public:
  // Lua configs run in `lua`; problems are reported to `diagnostics`.
  Composer(LuaContext& lua, Diagnostics& diagnostics, ConfigLimits limits = {})
      : lua_(lua), diagnostics_(diagnostics), limits_(limits) {}

  // The composed tree of the config at `path`, without `include:` keys; nullopt when the
  // root itself could not be loaded (a failed include is reported and skipped).
  std::optional<Spec> compose(const std::string& path);
  // The same for a root config given as text; `path` names it (and locates its includes).
  std::optional<Spec> compose_text(std::string_view text, const std::string& path);

  // Config files loaded, in first-read order (Lua function files are in LuaContext::files()).
  const std::vector<std::string>& files() const { return files_; }
  // Where each included file was first included from.
  const std::map<std::string, SourceLocation>& included_from() const { return included_from_; }
  // Adds "included from FILE:LINE:COL" notes (up the include chain) to every diagnostic
  // located in an included file.
  void add_include_notes(Diagnostics& diagnostics) const;

 private:
  // Loads `path` and its includes; `site` is the include naming it (unknown for the root).
  // `text`, when given, replaces reading the file.
  std::optional<Spec> compose_file(const std::string& path, const SourceLocation& site, const KeyPath& site_path,
                                   std::optional<std::string_view> text = std::nullopt);
  // The include entries of `own` (removed from it), each with its location and key path.
  std::vector<std::pair<Spec, KeyPath>> take_includes(Spec& own);

  LuaContext& lua_;
  Diagnostics& diagnostics_;
  ConfigLimits limits_;  // what each file may be and expand to
  std::vector<std::string> files_;
  std::vector<std::string> chain_;            // files being composed, as shown (cycle message)
  std::vector<std::string> chain_canonical_;  // the same, canonical (cycle check)
  std::map<std::string, SourceLocation> included_from_;
};

}  // namespace horde
