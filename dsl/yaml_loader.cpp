#include "dsl/yaml_loader.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <optional>

#include "dsl/read_file.h"
#include "dsl/yaml_scalar.h"

namespace horde {
namespace {

// Converts yaml-cpp nodes to spec nodes; `locate` turns a mark into a location.
class Converter {
 public:
  Converter(std::string_view text, std::function<SourceLocation(const YAML::Mark&)> locate, Diagnostics& diagnostics,
            std::size_t max_values)
      : text_(text), locate_(std::move(locate)), diagnostics_(diagnostics), values_left_(max_values) {}

  // The spec for `node`; `fallback` locates nodes whose mark yaml-cpp leaves unset.
  Spec convert(const YAML::Node& node, const SourceLocation& fallback, const KeyPath& path) {
    if (exhausted_) return Spec::null(fallback);
    if (values_left_ == 0) {
      // An alias is expanded at every use: 9 aliases of 9 aliases, 7 deep, are 10^7 values.
      exhausted_ = true;
      diagnostics_.error(node.Mark().is_null() ? fallback : locate_(node.Mark()), path,
                         "the config expands to more than " + std::to_string(max_values_) +
                             " values (every use of a YAML alias counts); a config file may hold at most that many");
      return Spec::null(fallback);
    }
    --values_left_;
    if (node.IsMap() || node.IsSequence()) check_collection_tag(node, path);
    switch (node.Type()) {
      case YAML::NodeType::Sequence: return convert_sequence(node, path);
      case YAML::NodeType::Map: return convert_map(node, path);
      case YAML::NodeType::Scalar: return convert_scalar(node, path);
      default: return Spec::null(null_location(node, fallback));
    }
  }

 private:
  Spec convert_sequence(const YAML::Node& node, const KeyPath& path) {
    const SourceLocation where = locate_(node.Mark());
    Spec::List items;
    std::size_t index = 0;
    for (const YAML::Node& item : node) {
      items.push_back(convert(item, where, path.index(index)));
      ++index;
    }
    return Spec::list(std::move(items), where);
  }

  Spec convert_map(const YAML::Node& node, const KeyPath& path) {
    Spec map = Spec::map({}, locate_(node.Mark()));
    for (const auto& pair : node) {
      const SourceLocation key_where = locate_(pair.first.Mark());
      if (!pair.first.IsScalar()) {
        diagnostics_.error(key_where, path, "map keys must be plain names, not lists or maps");
        continue;
      }
      const std::string key = pair.first.Scalar();
      if (const Spec::Entry* first = map.find_entry(key)) {
        diagnostics_.error(key_where, path.key(key), "duplicate key '" + key + "'")
            .note("first set at " + first->key_location.str());
        continue;
      }
      map.entries().push_back(Spec::Entry{key, key_where, convert(pair.second, key_where, path.key(key))});
    }
    return map;
  }

  // Maps and lists take no tags but the standard ones: `!!python/object` or `!point` would be
  // ignored otherwise, and a reader could think they meant something.
  void check_collection_tag(const YAML::Node& node, const KeyPath& path) {
    const std::string& tag = node.Tag();
    if (tag == "?" || tag == "!" || tag.empty() || tag == "tag:yaml.org,2002:map" || tag == "tag:yaml.org,2002:seq")
      return;
    diagnostics_.error(locate_(node.Mark()), path,
                       "unsupported YAML tag '" + tag + "' on a " + (node.IsMap() ? "map" : "list") +
                           " (tags are not used by Horde configs)");
  }

  Spec convert_scalar(const YAML::Node& node, const KeyPath& path) {
    SourceLocation where = locate_(node.Mark());
    const std::string& tag = node.Tag();
    if (tag == "?") return resolve_plain_scalar(node.Scalar(), std::move(where));
    if (tag != "!" && tag != "tag:yaml.org,2002:str") {
      diagnostics_.error(where, path, "unsupported YAML tag '" + tag + "' (tags are not used by Horde configs)");
    }
    move_to_block_content(node.Mark(), where);
    return Spec::string(node.Scalar(), std::move(where));
  }

  // A block scalar (`|` or `>`) is located at its first content line, so that the line
  // numbers of inline Lua code written as a block match the file.
  void move_to_block_content(const YAML::Mark& mark, SourceLocation& where) const {
    if (mark.pos < 0 || static_cast<std::size_t>(mark.pos) >= text_.size()) return;
    const char indicator = text_[static_cast<std::size_t>(mark.pos)];
    if (indicator != '|' && indicator != '>') return;
    const std::size_t newline = text_.find('\n', static_cast<std::size_t>(mark.pos));
    if (newline == std::string_view::npos) return;
    std::size_t first = newline + 1;
    while (first < text_.size() && text_[first] == ' ') ++first;
    where.line += 1;
    where.column = static_cast<int>(first - newline);
  }

  // yaml-cpp marks an implicit null (`key:` with nothing after it) at the next token; use
  // the key's position instead unless the mark really points at a null spelling.
  SourceLocation null_location(const YAML::Node& node, const SourceLocation& fallback) const {
    const YAML::Mark mark = node.Mark();
    if (mark.pos >= 0 && static_cast<std::size_t>(mark.pos) < text_.size()) {
      const std::string_view at = text_.substr(static_cast<std::size_t>(mark.pos));
      if (at.starts_with("~") || at.starts_with("null") || at.starts_with("Null") || at.starts_with("NULL")) {
        return locate_(mark);
      }
    }
    return fallback;
  }

  std::string_view text_;
  std::function<SourceLocation(const YAML::Mark&)> locate_;
  Diagnostics& diagnostics_;
  std::size_t values_left_;       // values this file may still convert to
  std::size_t max_values_ = values_left_;
  bool exhausted_ = false;        // the budget ran out: convert nothing more
};

// The first tab in the indentation of a line at or before `line` (0-based), as a mark; YAML
// forbids tabs there, and yaml-cpp's own message ("illegal map value") does not say so.
std::optional<YAML::Mark> tab_in_indentation(std::string_view text, int line) {
  int current = 0;
  for (std::size_t start = 0; start < text.size() && current <= line; ++current) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    for (std::size_t i = start; i < end && (text[i] == ' ' || text[i] == '\t'); ++i) {
      if (text[i] != '\t') continue;
      YAML::Mark mark;
      mark.line = current;
      mark.column = static_cast<int>(i - start);
      mark.pos = static_cast<int>(i);
      return mark;
    }
    start = end + 1;
  }
  return std::nullopt;
}

}  // namespace

std::optional<Spec> load_yaml_text(std::string_view text, const std::string& file, Diagnostics& diagnostics,
                                   const ConfigLimits& limits) {
  auto locate = [&file](const YAML::Mark& mark) {
    return mark.is_null() ? SourceLocation::in_file(file, 0, 0)
                          : SourceLocation::in_file(file, mark.line + 1, mark.column + 1);
  };
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::DeepRecursion& failure) {
    // yaml-cpp stops at a fixed depth with the message "bad file"; say what it means.
    diagnostics.error(locate(failure.mark), "YAML syntax error: values nested more than " +
                                                std::to_string(failure.depth() - 1) + " levels deep");
    return std::nullopt;
  } catch (const YAML::Exception& failure) {
    if (auto tab = tab_in_indentation(text, failure.mark.is_null() ? 1 << 30 : failure.mark.line)) {
      diagnostics.error(locate(*tab), "YAML syntax error: a tab indents this line; YAML forbids tabs for "
                                      "indentation (indent with spaces)");
    } else {
      diagnostics.error(locate(failure.mark), "YAML syntax error: " + failure.msg);
    }
    return std::nullopt;
  }
  const SourceLocation start = SourceLocation::in_file(file, 1, 1);
  if (!root.IsDefined() || root.IsNull()) return Spec::map({}, start);
  Converter converter(text, locate, diagnostics, limits.values);
  return converter.convert(root, start, KeyPath());
}

std::optional<Spec> load_yaml_file(const std::string& path, Diagnostics& diagnostics, const ConfigLimits& limits) {
  std::string error;
  std::optional<std::string> text = read_file(path, &error, limits.file_bytes);
  if (!text) {
    diagnostics.error(SourceLocation::in_file(path, 0, 0), error);
    return std::nullopt;
  }
  return load_yaml_text(*text, path, diagnostics, limits);
}

std::optional<Spec> parse_yaml_value(std::string_view text, const SourceLocation& where, Diagnostics& diagnostics) {
  if (text.empty()) return Spec::string("", where);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& failure) {
    diagnostics.error(where, "cannot parse the value '" + std::string(text) + "': " + failure.msg);
    return std::nullopt;
  }
  Converter converter(text, [&where](const YAML::Mark&) { return where; }, diagnostics, ConfigLimits().values);
  return converter.convert(root, where, KeyPath());
}

}  // namespace horde
