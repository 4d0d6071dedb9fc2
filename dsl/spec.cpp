#include "dsl/spec.h"

#include <cmath>
#include <utility>

#include "dsl/lua/lua_function.h"
#include "dsl/yaml_scalar.h"

namespace horde {

Spec Spec::null(SourceLocation where) {
  Spec spec;
  spec.location_ = std::move(where);
  return spec;
}

Spec Spec::boolean(bool value, SourceLocation where) {
  Spec spec;
  spec.value_.emplace<bool>(value);
  spec.location_ = std::move(where);
  return spec;
}

Spec Spec::integer(std::int64_t value, SourceLocation where) {
  Spec spec;
  spec.value_.emplace<std::int64_t>(value);
  spec.location_ = std::move(where);
  return spec;
}

Spec Spec::real(double value, SourceLocation where) {
  Spec spec;
  spec.value_.emplace<double>(value);
  spec.location_ = std::move(where);
  return spec;
}

Spec Spec::string(std::string value, SourceLocation where) {
  Spec spec;
  spec.value_.emplace<std::string>(std::move(value));
  spec.location_ = std::move(where);
  return spec;
}

Spec Spec::list(List items, SourceLocation where) {
  Spec spec;
  spec.value_.emplace<List>(std::move(items));
  spec.location_ = std::move(where);
  return spec;
}

Spec Spec::map(Map entries, SourceLocation where) {
  Spec spec;
  spec.value_.emplace<Map>(std::move(entries));
  spec.location_ = std::move(where);
  return spec;
}

Spec Spec::function(FunctionPtr function, SourceLocation where) {
  Spec spec;
  spec.value_.emplace<FunctionPtr>(std::move(function));
  spec.location_ = std::move(where);
  return spec;
}

double Spec::as_number() const {
  return is_int() ? static_cast<double>(as_int()) : std::get<double>(value_);
}

const Spec::Entry* Spec::find_entry(std::string_view key) const {
  if (!is_map()) return nullptr;
  for (const Entry& entry : entries()) {
    if (entry.key == key) return &entry;
  }
  return nullptr;
}

Spec::Entry* Spec::find_entry(std::string_view key) {
  return const_cast<Entry*>(std::as_const(*this).find_entry(key));
}

const Spec* Spec::find(std::string_view key) const {
  const Entry* entry = find_entry(key);
  return entry ? &entry->value : nullptr;
}

Spec* Spec::find(std::string_view key) { return const_cast<Spec*>(std::as_const(*this).find(key)); }

Spec& Spec::set(std::string key, Spec value, SourceLocation key_location) {
  if (Entry* entry = find_entry(key)) {
    entry->value = std::move(value);
    return entry->value;
  }
  entries().push_back(Entry{std::move(key), std::move(key_location), std::move(value)});
  return entries().back().value;
}

bool Spec::erase(std::string_view key) {
  if (!is_map()) return false;
  Map& map = entries();
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->key == key) {
      map.erase(it);
      return true;
    }
  }
  return false;
}

std::vector<std::string> Spec::keys() const {
  std::vector<std::string> out;
  if (!is_map()) return out;
  for (const Entry& entry : entries()) out.push_back(entry.key);
  return out;
}

const std::string* Spec::element_name() const {
  const Spec* name = find("name");
  return name && name->is_string() ? &name->as_string() : nullptr;
}

const Spec* Spec::find_named(std::string_view name) const {
  if (!is_list()) return nullptr;
  for (const Spec& item : items()) {
    const std::string* item_name = item.element_name();
    if (item_name && *item_name == name) return &item;
  }
  return nullptr;
}

Spec* Spec::find_named(std::string_view name) {
  return const_cast<Spec*>(std::as_const(*this).find_named(name));
}

const Spec* Spec::at(const KeyPath& path) const {
  const Spec* node = this;
  for (const KeyPath::Segment& segment : path.segments()) {
    if (segment.is_index) {
      node = node->is_list() && segment.index < node->items().size() ? &node->items()[segment.index] : nullptr;
    } else {
      node = node->is_list() ? node->find_named(segment.key) : node->find(segment.key);
    }
    if (!node) return nullptr;
  }
  return node;
}

Spec* Spec::at(const KeyPath& path) { return const_cast<Spec*>(std::as_const(*this).at(path)); }

namespace {

// Reports "PATH: expected WHAT, got DESCRIPTION" at the node's location.
void mismatch(const Spec& spec, const KeyPath& path, Diagnostics& diagnostics, const std::string& what) {
  if (spec.is_string() && is_out_of_range_number(spec.as_string())) {
    diagnostics.error(spec.location(), path,
                      "the number " + spec.as_string() + " is out of the range of a 64-bit real (magnitudes from "
                      "2.2e-308 to 1.8e308, or 0)");
    return;
  }
  if (spec.is_real() && what == "an integer" && std::isfinite(spec.as_number()) &&
      std::floor(spec.as_number()) == spec.as_number()) {
    diagnostics.error(spec.location(), path, spec.describe() + " does not fit in a 64-bit integer");
    return;
  }
  diagnostics.error(spec.location(), path, "expected " + what + ", got " + spec.describe());
}

}  // namespace

std::optional<bool> Spec::get_bool(const KeyPath& path, Diagnostics& diagnostics) const {
  if (is_bool()) return as_bool();
  mismatch(*this, path, diagnostics, "a boolean (true or false)");
  return std::nullopt;
}

std::optional<std::int64_t> Spec::get_int(const KeyPath& path, Diagnostics& diagnostics) const {
  if (is_int()) return as_int();
  if (is_real()) {
    const double value = as_number();
    // Lua writes 1e6 as a float; accept it when it is a whole number an int64 can hold.
    if (std::isfinite(value) && std::floor(value) == value && std::fabs(value) < 9.2e18) {
      return static_cast<std::int64_t>(value);
    }
  }
  mismatch(*this, path, diagnostics, "an integer");
  return std::nullopt;
}

std::optional<double> Spec::get_number(const KeyPath& path, Diagnostics& diagnostics) const {
  if (is_number()) return as_number();
  mismatch(*this, path, diagnostics, "a number");
  return std::nullopt;
}

std::optional<std::string> Spec::get_string(const KeyPath& path, Diagnostics& diagnostics) const {
  if (is_string()) return as_string();
  mismatch(*this, path, diagnostics, "a string");
  return std::nullopt;
}

const Spec::List* Spec::get_list(const KeyPath& path, Diagnostics& diagnostics) const {
  if (is_list()) return &items();
  mismatch(*this, path, diagnostics, "a list");
  return nullptr;
}

const Spec::Map* Spec::get_map(const KeyPath& path, Diagnostics& diagnostics) const {
  if (is_map()) return &entries();
  mismatch(*this, path, diagnostics, "a map");
  return nullptr;
}

std::string Spec::kind_name(Kind kind) {
  switch (kind) {
    case Kind::null: return "null";
    case Kind::boolean: return "a boolean";
    case Kind::integer: return "an integer";
    case Kind::real: return "a number";
    case Kind::string: return "a string";
    case Kind::list: return "a list";
    case Kind::map: return "a map";
    case Kind::function: return "a Lua function";
  }
  return "?";
}

std::string Spec::describe() const {
  switch (kind()) {
    case Kind::boolean: return std::string("a boolean (") + (as_bool() ? "true" : "false") + ")";
    case Kind::integer: return "an integer (" + std::to_string(as_int()) + ")";
    case Kind::real: return "a number (" + format_real(as_number()) + ")";
    case Kind::string: {
      const std::string& text = as_string();
      return text.size() <= 40 ? "a string ('" + text + "')" : "a string";
    }
    default: return kind_name(kind());
  }
}

bool Spec::same_value(const Spec& other) const {
  if (is_number() && other.is_number()) {
    if (is_int() && other.is_int()) return as_int() == other.as_int();
    const double a = as_number(), b = other.as_number();
    return a == b || (std::isnan(a) && std::isnan(b));
  }
  if (kind() != other.kind()) return false;
  switch (kind()) {
    case Kind::null: return true;
    case Kind::boolean: return as_bool() == other.as_bool();
    case Kind::string: return as_string() == other.as_string();
    case Kind::list: {
      if (items().size() != other.items().size()) return false;
      for (std::size_t i = 0; i < items().size(); ++i) {
        if (!items()[i].same_value(other.items()[i])) return false;
      }
      return true;
    }
    case Kind::map: {
      if (entries().size() != other.entries().size()) return false;
      for (std::size_t i = 0; i < entries().size(); ++i) {
        const Entry& a = entries()[i];
        const Entry& b = other.entries()[i];
        if (a.key != b.key || !a.value.same_value(b.value)) return false;
      }
      return true;
    }
    case Kind::function: return as_function()->identity == other.as_function()->identity;
    default: return false;
  }
}

}  // namespace horde
