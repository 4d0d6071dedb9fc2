// The spec: a plain-data tree of config values (null, bool, integer, real, string, list,
// map, Lua function) in which every node carries its source location. YAML files, Lua
// configs and command-line overrides all load into it; validation, printing and diffing
// work on it. Maps keep their keys in insertion (declaration) order.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "dsl/diagnostics.h"
#include "dsl/key_path.h"
#include "dsl/source_location.h"

namespace horde {

struct LuaFunction;  // dsl/lua/lua_function.h: a callable Lua function kept alive with its state

class Spec {
 public:
  // The kinds of value, in the order of the variant below.
  enum class Kind { null, boolean, integer, real, string, list, map, function };
  struct Entry;                  // one key of a map, with the key's own location
  using List = std::vector<Spec>;
  using Map = std::vector<Entry>;
  using FunctionPtr = std::shared_ptr<const LuaFunction>;

  Spec() = default;  // null, unknown location

  static Spec null(SourceLocation where = {});                               // null / ~ / nil
  static Spec boolean(bool value, SourceLocation where = {});                // true / false
  static Spec integer(std::int64_t value, SourceLocation where = {});        // 64-bit integer
  static Spec real(double value, SourceLocation where = {});                 // double
  static Spec string(std::string value, SourceLocation where = {});          // text
  static Spec list(List items = {}, SourceLocation where = {});              // sequence
  static Spec map(Map entries = {}, SourceLocation where = {});              // ordered map
  static Spec function(FunctionPtr function, SourceLocation where = {});     // Lua function

  Kind kind() const { return static_cast<Kind>(value_.index()); }
  bool is_null() const { return kind() == Kind::null; }
  bool is_bool() const { return kind() == Kind::boolean; }
  bool is_int() const { return kind() == Kind::integer; }
  bool is_real() const { return kind() == Kind::real; }
  bool is_number() const { return is_int() || is_real(); }  // integer or real
  bool is_string() const { return kind() == Kind::string; }
  bool is_list() const { return kind() == Kind::list; }
  bool is_map() const { return kind() == Kind::map; }
  bool is_function() const { return kind() == Kind::function; }

  const SourceLocation& location() const { return location_; }
  void set_location(SourceLocation where) { location_ = std::move(where); }

  // Unchecked reads: the kind must match (std::bad_variant_access otherwise).
  bool as_bool() const { return std::get<bool>(value_); }
  std::int64_t as_int() const { return std::get<std::int64_t>(value_); }
  double as_number() const;  // integer or real, as a double
  const std::string& as_string() const { return std::get<std::string>(value_); }
  const List& items() const { return std::get<List>(value_); }
  List& items() { return std::get<List>(value_); }
  const Map& entries() const { return std::get<Map>(value_); }
  Map& entries() { return std::get<Map>(value_); }
  const FunctionPtr& as_function() const { return std::get<FunctionPtr>(value_); }

  // Map access (null results on a non-map). set() replaces in place or appends.
  const Spec* find(std::string_view key) const;
  Spec* find(std::string_view key);
  const Entry* find_entry(std::string_view key) const;
  Entry* find_entry(std::string_view key);
  Spec& set(std::string key, Spec value, SourceLocation key_location = {});
  bool erase(std::string_view key);
  std::vector<std::string> keys() const;  // in order

  // List access by element name: the map element whose `name:` is the string `name`.
  const Spec* find_named(std::string_view name) const;
  Spec* find_named(std::string_view name);
  // The `name:` string of a map element, or nullptr.
  const std::string* element_name() const;
  // The node at `path` (keys on lists select elements by name), or nullptr.
  const Spec* at(const KeyPath& path) const;
  Spec* at(const KeyPath& path);

  // Checked reads: on a kind mismatch, report "PATH: expected X, got Y" at this node's
  // location and return nullopt / nullptr. Integral reals are accepted as integers.
  std::optional<bool> get_bool(const KeyPath& path, Diagnostics& diagnostics) const;
  std::optional<std::int64_t> get_int(const KeyPath& path, Diagnostics& diagnostics) const;
  std::optional<double> get_number(const KeyPath& path, Diagnostics& diagnostics) const;
  std::optional<std::string> get_string(const KeyPath& path, Diagnostics& diagnostics) const;
  const List* get_list(const KeyPath& path, Diagnostics& diagnostics) const;
  const Map* get_map(const KeyPath& path, Diagnostics& diagnostics) const;

  // "a number", "a string", ... for messages.
  static std::string kind_name(Kind kind);
  // The kind with the value when short: "a string ('ten')", "an integer (3)", "a map".
  std::string describe() const;
  // Deep equality of values, ignoring locations; integer 1 equals real 1.0; functions are
  // equal when their identities are.
  bool same_value(const Spec& other) const;

 private:
  std::variant<std::monostate, bool, std::int64_t, double, std::string, List, Map, FunctionPtr> value_;
  SourceLocation location_;
};

struct Spec::Entry {
  std::string key;
  SourceLocation key_location;  // where the key itself is written
  Spec value;
};

}  // namespace horde
