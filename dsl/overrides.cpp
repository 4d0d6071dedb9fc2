#include "dsl/overrides.h"

#include "dsl/did_you_mean.h"
#include "dsl/yaml_loader.h"

namespace horde {
namespace {

// The names of a list's elements or the keys of a map, for "did you mean".
std::vector<std::string> child_names(const Spec& node) {
  std::vector<std::string> names;
  if (node.is_map()) return node.keys();
  if (node.is_list()) {
    for (const Spec& item : node.items()) {
      if (const std::string* name = item.element_name()) names.push_back(*name);
    }
  }
  return names;
}

// Walks an override's path through the tree, creating maps where the action allows.
class Applier {
 public:
  Applier(Spec& root, const Override& change, Diagnostics& diagnostics, const ExistsElsewhere& exists_elsewhere)
      : root_(root), change_(change), diagnostics_(diagnostics), exists_elsewhere_(exists_elsewhere) {}

  bool run() {
    const auto& segments = change_.path.segments();
    Spec* node = &root_;
    KeyPath walked;
    for (std::size_t i = 0; i + 1 < segments.size(); ++i) {
      node = step(*node, segments[i], walked);
      if (!node) return false;
      walked = append(walked, segments[i]);
    }
    return finish(*node, segments.back(), walked);
  }

 private:
  static KeyPath append(const KeyPath& path, const KeyPath::Segment& segment) {
    return segment.is_index ? path.index(segment.index) : path.key(segment.key);
  }

  bool may_create(const KeyPath& path) const {
    if (change_.action == Override::Action::add || change_.action == Override::Action::set_or_add) return true;
    return change_.action == Override::Action::set && exists_elsewhere_ && exists_elsewhere_(path);
  }

  // One step down from `node` (at `path`); nullptr (error reported) when it does not exist.
  Spec* step(Spec& node, const KeyPath::Segment& segment, const KeyPath& path) {
    const KeyPath next = append(path, segment);
    if (segment.is_index) {
      if (!node.is_list()) return not_a_container(node, path, "a list");
      if (segment.index >= node.items().size()) return out_of_range(node, path, segment.index);
      return &node.items()[segment.index];
    }
    if (node.is_list()) {
      if (Spec* named = node.find_named(segment.key)) return named;
      return missing(node, next, "no element named '" + segment.key + "' in " + path.str());
    }
    if (!node.is_map()) return not_a_container(node, path, "a map");
    if (Spec* child = node.find(segment.key)) return child;
    if (may_create(change_.path)) return &node.set(segment.key, Spec::map({}, change_.where), change_.where);
    return missing(node, next, missing_key_message());
  }

  // Applies the action at the last segment.
  bool finish(Spec& node, const KeyPath::Segment& segment, const KeyPath& path) {
    const KeyPath full = append(path, segment);
    const bool exists = (segment.is_index && node.is_list() && segment.index < node.items().size()) ||
                        (!segment.is_index && (node.is_list() ? node.find_named(segment.key) : node.find(segment.key)));
    if (!segment.is_index && !node.is_list() && !node.is_map()) return not_a_container(node, path, "a map");
    if (segment.is_index && !node.is_list()) return not_a_container(node, path, "a list");
    switch (change_.action) {
      case Override::Action::set:
        if (!exists && !(exists_elsewhere_ && exists_elsewhere_(full))) {
          missing(node, full, missing_key_message());
          return false;
        }
        return write(node, segment, full);
      case Override::Action::add:
        if (exists) {
          diagnostics_.error(change_.where, full,
                             "already set (write '" + full.str() + "=...' to change it)");
          return false;
        }
        return write(node, segment, full);
      case Override::Action::set_or_add:
        return write(node, segment, full);
      case Override::Action::remove:
        if (!exists) {
          missing(node, full, missing_key_message());
          return false;
        }
        erase(node, segment);
        return true;
    }
    return false;
  }

  // Sets (or adds) the value at `segment` of `node`.
  bool write(Spec& node, const KeyPath::Segment& segment, const KeyPath& full) {
    if (segment.is_index) {
      if (segment.index < node.items().size()) {
        node.items()[segment.index] = change_.value;
        return true;
      }
      if (segment.index == node.items().size()) {
        node.items().push_back(change_.value);
        return true;
      }
      out_of_range(node, full.parent(), segment.index);
      return false;
    }
    if (node.is_map()) {
      node.set(segment.key, change_.value, change_.where);
      return true;
    }
    // A key on a list names an element: replace it, or append a new one with that name.
    Spec element = change_.value;
    if (!element.is_map()) {
      diagnostics_.error(change_.where, full, "an element of a named list must be a map, got " + element.describe());
      return false;
    }
    if (!element.find("name")) {
      element.entries().insert(element.entries().begin(),
                               Spec::Entry{"name", change_.where, Spec::string(segment.key, change_.where)});
    }
    if (Spec* existing = node.find_named(segment.key)) {
      *existing = std::move(element);
    } else {
      node.items().push_back(std::move(element));
    }
    return true;
  }

  void erase(Spec& node, const KeyPath::Segment& segment) {
    if (node.is_map()) {
      node.erase(segment.key);
      return;
    }
    auto& items = node.items();
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string* name = items[i].element_name();
      if (segment.is_index ? i == segment.index : (name && *name == segment.key)) {
        items.erase(items.begin() + static_cast<std::ptrdiff_t>(i));
        return;
      }
    }
  }

  // What to say when a key on the path is missing (set and delete are the actions that need one).
  std::string missing_key_message() const {
    if (change_.action == Override::Action::remove) return "no such key to delete";
    return "no such key to set (write '+" + change_.path.str() + "=...' to add it)";
  }

  Spec* missing(const Spec& node, const KeyPath& path, const std::string& message) {
    const auto& last = path.segments().back();
    Diagnostic& diagnostic = diagnostics_.error(change_.where, path, message);
    if (last.is_index) return nullptr;
    if (closest_match(last.key, child_names(node))) {
      diagnostic.suggest(last.key, child_names(node));
      return nullptr;
    }
    // No near child: perhaps a level was written as part of a name (run.log_interval for
    // run.log.interval), so what was written from here on is matched against deeper keys.
    const auto& all = change_.path.segments();
    std::string rest;
    for (std::size_t k = path.segments().size() - 1; k < all.size(); ++k)
      if (!all[k].is_index) rest += (rest.empty() ? "" : ".") + all[k].key;
    std::vector<std::string> deeper;
    add_dotted_keys(node, "", 3, deeper);
    if (auto match = closest_match(rest, deeper)) {
      const std::string parent = path.parent().str();
      diagnostic.note("did you mean '" + (parent.empty() ? "" : parent + ".") + *match + "'?");
    }
    return nullptr;
  }

  // The dotted paths of the keys below `node` (maps only), down to `depth` levels.
  static void add_dotted_keys(const Spec& node, const std::string& prefix, int depth, std::vector<std::string>& out) {
    if (depth == 0 || !node.is_map()) return;
    for (const std::string& key : node.keys()) {
      const std::string dotted = prefix.empty() ? key : prefix + "." + key;
      out.push_back(dotted);
      if (const Spec* child = node.find(key)) add_dotted_keys(*child, dotted, depth - 1, out);
    }
  }

  Spec* not_a_container(const Spec& node, const KeyPath& path, const std::string& expected) {
    diagnostics_.error(change_.where, path, "is " + node.describe() + ", not " + expected);
    return nullptr;
  }

  Spec* out_of_range(const Spec& node, const KeyPath& path, std::size_t index) {
    diagnostics_.error(change_.where, path.index(index),
                       "index " + std::to_string(index) + " is out of range (" + path.str() + " has " +
                           std::to_string(node.items().size()) + " elements)");
    return nullptr;
  }

  Spec& root_;
  const Override& change_;
  Diagnostics& diagnostics_;
  const ExistsElsewhere& exists_elsewhere_;
};

}  // namespace

std::optional<Override> parse_override(std::string_view text, int index, Diagnostics& diagnostics) {
  Override change;
  change.where = SourceLocation::in_override(index, std::string(text));
  std::string_view rest = text;
  if (rest.starts_with("++")) {
    change.action = Override::Action::set_or_add;
    rest.remove_prefix(2);
  } else if (rest.starts_with("+")) {
    change.action = Override::Action::add;
    rest.remove_prefix(1);
  } else if (rest.starts_with("~")) {
    change.action = Override::Action::remove;
    rest.remove_prefix(1);
  }
  const std::size_t equals = rest.find('=');
  const bool removing = change.action == Override::Action::remove;
  if ((removing && equals != std::string_view::npos) || (!removing && equals == std::string_view::npos)) {
    diagnostics.error(change.where, "expected key=value, +key=value, ++key=value or ~key");
    return std::nullopt;
  }
  std::string error;
  std::optional<KeyPath> path = KeyPath::parse(rest.substr(0, equals), &error);
  if (!path) {
    diagnostics.error(change.where, error);
    return std::nullopt;
  }
  change.path = *path;
  if (!removing) {
    std::optional<Spec> value = parse_yaml_value(rest.substr(equals + 1), change.where, diagnostics);
    if (!value) return std::nullopt;
    change.value = std::move(*value);
  }
  return change;
}

bool apply_override(Spec& root, const Override& change, Diagnostics& diagnostics,
                    const ExistsElsewhere& exists_elsewhere) {
  return Applier(root, change, diagnostics, exists_elsewhere).run();
}

}  // namespace horde
