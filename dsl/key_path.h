// A path to a value inside a config: `demons.role.answer.lambda`, `demons[3].learner.alpha`,
// `signals[ball.x]`. Used in error messages, overrides and diffs. A key applied to a list
// selects the element whose `name:` equals it (demons are addressed by name).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace horde {

class KeyPath {
 public:
  // One step: a map key (or a list element's name), or a list index.
  struct Segment {
    bool is_index = false;  // true: `[index]`; false: `.key` (or `[key]` when it needs brackets)
    std::string key;        // the key or element name
    std::size_t index = 0;  // the list index
  };

  KeyPath() = default;

  // This path followed by a map key or element name.
  KeyPath key(std::string_view key) const;
  // This path followed by a list index.
  KeyPath index(std::size_t index) const;
  // This path without its last segment (empty stays empty).
  KeyPath parent() const;

  const std::vector<Segment>& segments() const { return segments_; }
  bool empty() const { return segments_.empty(); }
  std::size_t size() const { return segments_.size(); }

  // Dotted text: keys that contain '.', '[', ']', spaces or are empty are written `[key]`.
  std::string str() const;

  // Parses `a.b[2].c`, `a[b.c].d`; digits in brackets are an index, other text a key.
  // Returns nullopt and sets *error on a malformed path.
  static std::optional<KeyPath> parse(std::string_view text, std::string* error);

 private:
  std::vector<Segment> segments_;
};

}  // namespace horde
