#include "dsl/templates.h"

#include <algorithm>
#include <string>
#include <vector>

#include "dsl/merge.h"

namespace horde {
namespace {

// Resolves template uses; `templates` is the `templates:` map (may be null).
class Expander {
 public:
  Expander(const Spec* templates, Diagnostics& diagnostics) : templates_(templates), diagnostics_(diagnostics) {}

  // `node` with its `use:` expanded (node itself when it has none).
  Spec expand(const Spec& node, const KeyPath& path) {
    const Spec* use = node.find("use");
    if (!use) return node;
    Spec result = Spec::map({}, node.location());
    for (const auto& [name, where] : template_names(*use, path.key("use"))) {
      if (const Spec* base = find_template(name, where, path.key("use"))) {
        if (std::find(active_.begin(), active_.end(), name) != active_.end()) {
          std::string cycle;
          for (const std::string& active : active_) cycle += active + " -> ";
          diagnostics_.error(where, path.key("use"), "template cycle: " + cycle + name);
          continue;
        }
        active_.push_back(name);
        merge_onto(result, expand(*base, KeyPath().key("templates").key(name)));
        active_.pop_back();
      }
    }
    Spec own = node;
    own.erase("use");
    merge_onto(result, own);
    result.set_location(node.location());
    return result;
  }

 private:
  // The names in `use:` (a string or a list of strings) with their locations.
  std::vector<std::pair<std::string, SourceLocation>> template_names(const Spec& use, const KeyPath& path) {
    std::vector<std::pair<std::string, SourceLocation>> names;
    if (use.is_string()) {
      names.emplace_back(use.as_string(), use.location());
    } else if (use.is_list()) {
      for (std::size_t i = 0; i < use.items().size(); ++i) {
        const Spec& item = use.items()[i];
        if (item.is_string()) {
          names.emplace_back(item.as_string(), item.location());
        } else {
          diagnostics_.error(item.location(), path.index(i), "expected a template name, got " + item.describe());
        }
      }
    } else {
      diagnostics_.error(use.location(), path, "expected a template name or a list of names, got " + use.describe());
    }
    return names;
  }

  const Spec* find_template(const std::string& name, const SourceLocation& where, const KeyPath& path) {
    const Spec* found = templates_ && templates_->is_map() ? templates_->find(name) : nullptr;
    if (found && found->is_map()) return found;
    if (found) {
      diagnostics_.error(found->location(), KeyPath().key("templates").key(name),
                         "a template must be a map (a partial demon), got " + found->describe());
      return nullptr;
    }
    Diagnostic& diagnostic = diagnostics_.error(where, path, "unknown template '" + name + "'");
    if (templates_ && templates_->is_map()) diagnostic.suggest(name, templates_->keys());
    return nullptr;
  }

  const Spec* templates_;
  Diagnostics& diagnostics_;
  std::vector<std::string> active_;  // templates being expanded (cycle check)
};

}  // namespace

KeyPath demon_path(const Spec& demon, std::size_t index) {
  const std::string* name = demon.element_name();
  return name && !name->empty() ? KeyPath().key("demons").key(*name) : KeyPath().key("demons").index(index);
}

void expand_templates(Spec& root, Diagnostics& diagnostics) {
  if (!root.is_map()) return;
  const Spec templates = root.find("templates") ? *root.find("templates") : Spec();
  if (!templates.is_null() && !templates.is_map()) {
    diagnostics.error(templates.location(), KeyPath().key("templates"),
                      "expected a map of template names to partial demons, got " + templates.describe());
  }
  root.erase("templates");
  Spec* demons = root.find("demons");
  if (!demons || !demons->is_list()) return;
  Expander expander(templates.is_map() ? &templates : nullptr, diagnostics);
  for (std::size_t i = 0; i < demons->items().size(); ++i) {
    Spec& demon = demons->items()[i];
    if (demon.is_map()) demon = expander.expand(demon, demon_path(demon, i));
  }
}

}  // namespace horde
