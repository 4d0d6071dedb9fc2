#include "dsl/compose.h"

#include <algorithm>
#include <filesystem>

#include "dsl/lua_loader.h"
#include "dsl/merge.h"
#include "dsl/yaml_loader.h"

namespace horde {
namespace fs = std::filesystem;
namespace {

bool is_lua_file(const std::string& path) { return fs::path(path).extension() == ".lua"; }

std::string canonical_name(const std::string& path) {
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(path, error);
  return error ? fs::path(path).lexically_normal().string() : canonical.string();
}

}  // namespace

std::optional<Spec> Composer::compose(const std::string& path) {
  return compose_file(path, SourceLocation(), KeyPath());
}

std::optional<Spec> Composer::compose_text(std::string_view text, const std::string& path) {
  return compose_file(path, SourceLocation(), KeyPath(), text);
}

std::optional<Spec> Composer::compose_file(const std::string& path, const SourceLocation& site,
                                           const KeyPath& site_path, std::optional<std::string_view> text) {
  const std::string canonical = canonical_name(path);
  if (std::find(chain_canonical_.begin(), chain_canonical_.end(), canonical) != chain_canonical_.end()) {
    std::string cycle;
    for (const std::string& file : chain_) cycle += file + " -> ";
    diagnostics_.error(site, site_path, "include cycle: " + cycle + path);
    return std::nullopt;
  }
  const bool included = site.origin != Origin::unknown;
  std::error_code error;
  if (included && !fs::is_regular_file(path, error)) {
    diagnostics_.error(site, site_path, "cannot include '" + path + "': no such file");
    return std::nullopt;
  }
  if (included && !included_from_.count(path)) included_from_[path] = site;

  std::optional<Spec> own;
  if (text) {
    own = is_lua_file(path) ? load_lua_text(*text, path, lua_, diagnostics_, limits_)
                            : load_yaml_text(*text, path, diagnostics_, limits_);
  } else {
    own = is_lua_file(path) ? load_lua_file(path, lua_, diagnostics_, limits_)
                            : load_yaml_file(path, diagnostics_, limits_);
  }
  if (!own) return std::nullopt;
  if (!text && std::find(files_.begin(), files_.end(), path) == files_.end()) files_.push_back(path);
  if (!own->is_map()) {
    diagnostics_.error(own->location(), "a config must be a map of sections (environment, demons, ...), got " +
                                            own->describe());
    return std::nullopt;
  }

  chain_.push_back(path);
  chain_canonical_.push_back(canonical);
  Spec composed = Spec::map({}, own->location());
  for (auto& [include, include_path] : take_includes(*own)) {
    const std::string base = (fs::path(path).parent_path() / include.as_string()).lexically_normal().string();
    if (std::optional<Spec> loaded = compose_file(base, include.location(), include_path)) {
      merge_onto(composed, *loaded);
    }
  }
  chain_.pop_back();
  chain_canonical_.pop_back();
  merge_onto(composed, *own);
  return composed;
}

std::vector<std::pair<Spec, KeyPath>> Composer::take_includes(Spec& own) {
  std::vector<std::pair<Spec, KeyPath>> includes;
  const Spec* value = own.find("include");
  if (!value) return includes;
  const KeyPath path = KeyPath().key("include");
  if (value->is_string()) {
    includes.emplace_back(*value, path);
  } else if (value->is_list() || (value->is_map() && value->entries().empty())) {
    for (std::size_t i = 0; value->is_list() && i < value->items().size(); ++i) {
      const Spec& item = value->items()[i];
      if (item.is_string()) {
        includes.emplace_back(item, path.index(i));
      } else {
        diagnostics_.error(item.location(), path.index(i), "expected a file path, got " + item.describe());
      }
    }
  } else {
    diagnostics_.error(value->location(), path, "expected a file path or a list of file paths, got " +
                                                    value->describe());
  }
  own.erase("include");
  return includes;
}

void Composer::add_include_notes(Diagnostics& diagnostics) const {
  for (Diagnostic& diagnostic : diagnostics.all()) {
    if (!diagnostic.location.in_a_file()) continue;
    std::string file = diagnostic.location.file;
    for (int depth = 0; depth < 32; ++depth) {
      auto site = included_from_.find(file);
      if (site == included_from_.end()) break;
      diagnostic.note("included from " + site->second.str());
      file = site->second.file;
    }
  }
}

}  // namespace horde
