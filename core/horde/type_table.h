// A table of registered types keyed by the `type:` strings users write in configs
// (OpenSpiel-style registration by name): each entry has its parameters, a one-line doc and
// a builder. questions/, answers/ and core/environments fill tables; the DSL validates
// configs against them and `horde list` prints them.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/horde/params.h"

namespace horde {

template <class Builder>
struct TypeEntry {
  std::string type;               // the `type:` string
  std::string doc;                // one line
  std::vector<ParamSpec> params;  // its parameters (not counting `type:`)
  Builder build;                  // makes the product from validated Params
};

template <class Builder>
class TypeTable {
 public:
  explicit TypeTable(std::string what) : what_(std::move(what)) {}  // what: "feature map", ...

  // Registers a type; std::logic_error if the name is taken (a programming error).
  void add(TypeEntry<Builder> entry) {
    if (find(entry.type)) throw std::logic_error(what_ + " type '" + entry.type + "' registered twice");
    entries_.push_back(std::move(entry));
  }
  const TypeEntry<Builder>* find(std::string_view type) const noexcept {
    for (const auto& e : entries_)
      if (e.type == type) return &e;
    return nullptr;
  }
  // The entry for `type`; std::invalid_argument "unknown WHAT type 'x' (known: ...)" otherwise.
  const TypeEntry<Builder>& at(std::string_view type) const {
    if (const auto* e = find(type)) return *e;
    std::string known;
    for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.type;
    throw std::invalid_argument("unknown " + what_ + " type '" + std::string(type) + "' (known: " + known + ")");
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.type);
    return out;
  }
  const std::vector<TypeEntry<Builder>>& entries() const noexcept { return entries_; }
  const std::string& what() const noexcept { return what_; }

 private:
  std::string what_;
  std::vector<TypeEntry<Builder>> entries_;  // in registration order
};

}  // namespace horde
