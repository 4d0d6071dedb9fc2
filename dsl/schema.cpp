#include "dsl/schema.h"

#include <cmath>
#include <set>
#include <utility>

#include "dsl/did_you_mean.h"
#include "dsl/type_registry.h"
#include "dsl/yaml_scalar.h"

namespace horde {
namespace {

// Whether `text` is UTF-8: no stray continuation byte, no truncated sequence, no byte C0, C1 or F5-FF.
bool valid_utf8(const std::string& text) {
  for (std::size_t k = 0; k < text.size();) {
    const auto byte = static_cast<unsigned char>(text[k]);
    const std::size_t extra = byte < 0x80 ? 0 : (byte >> 5) == 0x6 ? 1 : (byte >> 4) == 0xE ? 2 : (byte >> 3) == 0x1E ? 3 : 4;
    if (extra == 4 || byte == 0xC0 || byte == 0xC1 || byte > 0xF4) return false;
    if (extra > 0 && k + extra >= text.size()) return false;
    for (std::size_t j = 1; j <= extra; ++j)
      if ((static_cast<unsigned char>(text[k + j]) & 0xC0) != 0x80) return false;
    k += extra + 1;
  }
  return true;
}

// Bounds print as written by people: 0 and 1, not 0.0 and 1.0.
std::string bound_text(double value) {
  if (std::isfinite(value) && std::floor(value) == value && std::fabs(value) < 1e15) {
    return std::to_string(static_cast<long long>(value));
  }
  return format_real(value);
}

// The value as it appears in a message.
std::string value_text(const Spec& value) {
  return value.is_int() ? std::to_string(value.as_int()) : format_real(value.as_number());
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& word : words) {
    if (!out.empty()) out += ", ";
    out += word;
  }
  return out;
}

// Marks a filled-in default (and everything inside it) as coming from the schema.
void relocate(Spec& value, const SourceLocation& where) {
  value.set_location(where);
  if (value.is_list()) {
    for (Spec& item : value.items()) relocate(item, where);
  } else if (value.is_map()) {
    for (Spec::Entry& entry : value.entries()) {
      entry.key_location = where;
      relocate(entry.value, where);
    }
  }
}

}  // namespace

// Walks a value and its schema together.
class Validator {
 public:
  explicit Validator(ValidationContext& context) : context_(context), diagnostics_(context.diagnostics) {}

  void run(Spec& value, const Schema& schema, const KeyPath& path) {
    const std::size_t errors_before = diagnostics_.error_count();
    switch (schema.kind_) {
      case Schema::Kind::any: break;
      case Schema::Kind::boolean: value.get_bool(path, diagnostics_); break;
      case Schema::Kind::integer: integer(value, schema, path); break;
      case Schema::Kind::number: number(value, schema, path); break;
      case Schema::Kind::string: string(value, schema, path); break;
      case Schema::Kind::list: list(value, schema, path); break;
      case Schema::Kind::record: record(value, schema.fields(), path, ""); break;
      case Schema::Kind::dictionary: dictionary(value, schema, path); break;
      case Schema::Kind::typed: typed(value, schema, path); break;
      case Schema::Kind::custom: schema.check_(value, path, context_); break;
    }
    if (schema.then_ && diagnostics_.error_count() == errors_before) schema.then_(value, path, context_);
  }

 private:
  void integer(Spec& value, const Schema& schema, const KeyPath& path) {
    std::optional<std::int64_t> read = value.get_int(path, diagnostics_);
    if (!read) return;
    value = Spec::integer(*read, value.location());
    check_range(value, schema, path);
  }

  void number(Spec& value, const Schema& schema, const KeyPath& path) {
    std::optional<double> read = value.get_number(path, diagnostics_);
    if (!read) return;
    check_range(value, schema, path);
    value = Spec::real(*read, value.location());
  }

  void check_range(const Spec& value, const Schema& schema, const KeyPath& path) {
    const double x = value.as_number();
    const bool low_ok = !schema.low_ || (schema.low_open_ ? x > *schema.low_ : x >= *schema.low_);
    const bool high_ok = !schema.high_ || x <= *schema.high_;
    if (std::isnan(x) || !low_ok || !high_ok) {
      diagnostics_.error(value.location(), path, value_text(value) + " is out of range: expected " + schema.expected());
    }
  }

  void string(Spec& value, const Schema& schema, const KeyPath& path) {
    std::optional<std::string> text = value.get_string(path, diagnostics_);
    if (!text) return;
    if (!schema.choices_.empty()) {
      for (const std::string& choice : schema.choices_) {
        if (choice == *text) return;
      }
      diagnostics_.error(value.location(), path, "'" + *text + "' is not " + schema.expected())
          .suggest(*text, schema.choices_);
      return;
    }
    if (!schema.scope_.empty()) check_reference(*text, schema.scope_, value.location(), path, context_);
  }

  void list(Spec& value, const Schema& schema, const KeyPath& path) {
    if (value.is_map() && value.entries().empty()) value = Spec::list({}, value.location());  // Lua's {}
    if (!value.get_list(path, diagnostics_)) return;
    std::vector<KeyPath> paths = element_paths(value, schema, path);
    for (std::size_t i = 0; i < value.items().size(); ++i) run(value.items()[i], schema.element(), paths[i]);
  }

  // Element paths: `list.NAME` for keyed lists (first occurrence of a valid name), else `list[i]`.
  // Also reports invalid and duplicate names.
  std::vector<KeyPath> element_paths(const Spec& value, const Schema& schema, const KeyPath& path) {
    std::vector<KeyPath> paths;
    std::map<std::string, SourceLocation> seen;
    for (std::size_t i = 0; i < value.items().size(); ++i) {
      paths.push_back(path.index(i));
      if (schema.key_field_.empty()) continue;
      const Spec* name = value.items()[i].find(schema.key_field_);
      if (!name || !name->is_string()) continue;
      const std::string& text = name->as_string();
      const KeyPath name_path = path.index(i).key(schema.key_field_);
      if (!valid_name(text, name->location(), name_path, schema.key_what_)) continue;
      if (auto first = seen.find(text); first != seen.end()) {
        diagnostics_.error(name->location(), name_path, "duplicate " + schema.key_what_ + " name '" + text + "'")
            .note("first declared at " + first->second.str());
        continue;
      }
      seen.emplace(text, name->location());
      paths.back() = path.key(text);
    }
    return paths;
  }

  bool valid_name(const std::string& name, const SourceLocation& where, const KeyPath& path, const std::string& what) {
    if (!valid_utf8(name)) {
      diagnostics_.error(where, path, what + " name is not valid UTF-8 (it would break the CSV records)");
      return false;
    }
    std::string problem;
    if (name.empty()) problem = "must not be empty";
    else if (name.find_first_of(",\"\n\r") != std::string::npos)
      problem = "must not contain a comma, a double quote or a line break (it would break the CSV records)";
    else if (name.find_first_of("[]") != std::string::npos) problem = "must not contain '[' or ']'";
    else if (name.find_first_not_of("0123456789") == std::string::npos) problem = "must not be a number (it would read as a list index)";
    else if (name.find_first_of(" \t\n=") != std::string::npos) problem = "must not contain spaces or '='";
    if (problem.empty()) return true;
    diagnostics_.error(where, path, what + " name '" + name + "' " + problem);
    return false;
  }

  // Validates a map against `fields`: present keys (in schema order), then missing keys and
  // defaults, then unknown keys; the result holds its keys in schema order.
  void record(Spec& value, const std::vector<Field>& fields, const KeyPath& path, const std::string& type) {
    if (!value.get_map(path, diagnostics_)) return;
    std::vector<std::string> known;
    for (const Field& field : fields) known.push_back(field.key);
    std::vector<std::optional<Spec::Entry>> slots(fields.size());
    std::vector<bool> used(value.entries().size(), false);
    for (std::size_t f = 0; f < fields.size(); ++f) {
      Spec::Entry* entry = value.find_entry(fields[f].key);
      if (!entry) continue;
      used[static_cast<std::size_t>(entry - value.entries().data())] = true;
      run(entry->value, fields[f].schema, path.key(fields[f].key));
      slots[f] = Spec::Entry{entry->key, entry->key_location, std::move(entry->value)};
    }
    for (std::size_t f = 0; f < fields.size(); ++f) {
      if (slots[f]) continue;
      if (fields[f].presence == Field::Presence::required) {
        diagnostics_.error(value.location(), path, "missing required key '" + fields[f].key + "'");
      } else if (fields[f].presence == Field::Presence::defaulted) {
        Spec filled = fields[f].default_value;
        relocate(filled, SourceLocation::from_default());
        run(filled, fields[f].schema, path.key(fields[f].key));
        slots[f] = Spec::Entry{fields[f].key, SourceLocation::from_default(), std::move(filled)};
      }
    }
    for (std::size_t i = 0; i < used.size(); ++i) {
      if (used[i]) continue;
      const Spec::Entry& entry = value.entries()[i];
      Diagnostic& diagnostic = diagnostics_.error(entry.key_location, path.key(entry.key),
                                                  type.empty() ? "unknown key '" + entry.key + "'"
                                                               : "unknown key '" + entry.key + "' for " + type);
      diagnostic.suggest(entry.key, known);
      if (diagnostic.notes.empty()) diagnostic.note("expected one of: " + joined(known));
    }
    Spec::Map ordered;
    for (std::optional<Spec::Entry>& slot : slots) {
      if (slot) ordered.push_back(std::move(*slot));
    }
    value.entries() = std::move(ordered);
  }

  void dictionary(Spec& value, const Schema& schema, const KeyPath& path) {
    if (value.is_list() && value.items().empty()) value = Spec::map({}, value.location());
    if (!value.get_map(path, diagnostics_)) return;
    for (Spec::Entry& entry : value.entries()) run(entry.value, schema.element(), path.key(entry.key));
  }

  void typed(Spec& value, const Schema& schema, const KeyPath& path) {
    if (!value.is_map()) {
      diagnostics_.error(value.location(), path, "expected " + schema.expected() + ", got " + value.describe());
      return;
    }
    const Spec* type = value.find("type");
    if (!type) {
      diagnostics_.error(value.location(), path, "missing required key 'type' (the " + schema.what_ + " type)");
      return;
    }
    std::optional<std::string> name = type->get_string(path.key("type"), diagnostics_);
    if (!name) return;
    std::vector<Field> fields{required("type", Schema::string())};
    fields.insert(fields.end(), schema.fields().begin(), schema.fields().end());
    if (!schema.registry_) {
      // Unchecked types: keep every parameter as written, after the known fields.
      for (const Spec::Entry& entry : value.entries()) {
        bool listed = false;
        for (const Field& field : fields) listed = listed || field.key == entry.key;
        if (!listed) fields.push_back(optional(entry.key, Schema::any()));
      }
      record(value, fields, path, "");
      return;
    }
    const std::vector<Field>* parameters = schema.registry_->parameters(*name);
    if (!parameters) {
      const std::vector<std::string> names = schema.registry_->names();
      Diagnostic& diagnostic =
          diagnostics_.error(type->location(), path.key("type"), "unknown " + schema.what_ + " type '" + *name + "'");
      diagnostic.suggest(*name, names);
      if (diagnostic.notes.empty()) diagnostic.note("known " + schema.what_ + " types: " + joined(names));
      return;
    }
    fields.insert(fields.end(), parameters->begin(), parameters->end());
    record(value, fields, path, schema.what_ + " type '" + *name + "'");
  }

  ValidationContext& context_;
  Diagnostics& diagnostics_;
};

Schema Schema::any() { return Schema(); }

Schema Schema::boolean() {
  Schema schema;
  schema.kind_ = Kind::boolean;
  return schema;
}

Schema Schema::integer() {
  Schema schema;
  schema.kind_ = Kind::integer;
  return schema;
}

Schema Schema::number() {
  Schema schema;
  schema.kind_ = Kind::number;
  return schema;
}

Schema Schema::string() {
  Schema schema;
  schema.kind_ = Kind::string;
  return schema;
}

Schema Schema::list(Schema element) {
  Schema schema;
  schema.kind_ = Kind::list;
  schema.element_ = std::make_shared<const Schema>(std::move(element));
  return schema;
}

Schema Schema::record(std::vector<Field> fields) {
  Schema schema;
  schema.kind_ = Kind::record;
  schema.fields_ = std::make_shared<const std::vector<Field>>(std::move(fields));
  return schema;
}

Schema Schema::dictionary(Schema value) {
  Schema schema;
  schema.kind_ = Kind::dictionary;
  schema.element_ = std::make_shared<const Schema>(std::move(value));
  return schema;
}

Schema Schema::typed(const TypeRegistry* registry, std::string what, std::vector<Field> common) {
  Schema schema;
  schema.kind_ = Kind::typed;
  schema.registry_ = registry;
  schema.what_ = std::move(what);
  schema.fields_ = std::make_shared<const std::vector<Field>>(std::move(common));
  return schema;
}

Schema Schema::custom(std::string expected, Check check) {
  Schema schema;
  schema.kind_ = Kind::custom;
  schema.expected_ = std::move(expected);
  schema.check_ = std::move(check);
  return schema;
}

Schema Schema::in_range(double low, double high) const {
  Schema schema = *this;
  schema.low_ = low;
  schema.low_open_ = false;
  schema.high_ = high;
  return schema;
}

Schema Schema::above(double low) const {
  Schema schema = *this;
  schema.low_ = low;
  schema.low_open_ = true;
  return schema;
}

Schema Schema::at_least(double low) const {
  Schema schema = *this;
  schema.low_ = low;
  schema.low_open_ = false;
  return schema;
}

Schema Schema::at_most(double high) const {
  Schema schema = *this;
  schema.high_ = high;
  return schema;
}

Schema Schema::one_of(std::vector<std::string> choices) const {
  Schema schema = *this;
  schema.choices_ = std::move(choices);
  return schema;
}

Schema Schema::refers_to(std::string scope) const {
  Schema schema = *this;
  schema.scope_ = std::move(scope);
  return schema;
}

Schema Schema::keyed_by(std::string field, std::string what) const {
  Schema schema = *this;
  schema.key_field_ = std::move(field);
  schema.key_what_ = std::move(what);
  return schema;
}

Schema Schema::then(Check check) const {
  Schema schema = *this;
  schema.then_ = std::move(check);
  return schema;
}

Schema Schema::doc(std::string text) const {
  Schema schema = *this;
  schema.doc_ = std::move(text);
  return schema;
}

const std::vector<Field>& Schema::fields() const {
  static const std::vector<Field> none;
  return fields_ ? *fields_ : none;
}

std::string Schema::expected() const {
  if (!expected_.empty()) return expected_;
  std::string base;
  switch (kind_) {
    case Kind::any: return "any value";
    case Kind::boolean: return "a boolean (true or false)";
    case Kind::integer: base = "an integer"; break;
    case Kind::number: base = "a number"; break;
    case Kind::string:
      if (!choices_.empty()) return "one of: " + joined(choices_);
      return scope_.empty() ? "a string" : "the name of a declared " + scope_;
    case Kind::list: return "a list";
    case Kind::record: return "a map";
    case Kind::dictionary: return "a map of names";
    case Kind::typed: return "a map with 'type:' (a " + what_ + ")";
    case Kind::custom: return expected_;
  }
  if (low_ && high_) {
    return base + " in " + (low_open_ ? "(" : "[") + bound_text(*low_) + ", " + bound_text(*high_) + "]";
  }
  if (low_) return base + (low_open_ ? " > " : " >= ") + bound_text(*low_);
  if (high_) return base + " <= " + bound_text(*high_);
  return base;
}

Field required(std::string key, Schema schema, std::string doc) {
  return Field{std::move(key), std::move(schema), Field::Presence::required, Spec(), std::move(doc)};
}

Field optional(std::string key, Schema schema, std::string doc) {
  return Field{std::move(key), std::move(schema), Field::Presence::optional, Spec(), std::move(doc)};
}

Field defaulted(std::string key, Schema schema, Spec value, std::string doc) {
  return Field{std::move(key), std::move(schema), Field::Presence::defaulted, std::move(value), std::move(doc)};
}

bool check_reference(const std::string& name, const std::string& scope, const SourceLocation& where,
                     const KeyPath& path, ValidationContext& context) {
  auto found = context.scopes.find(scope);
  if (found == context.scopes.end() || !found->second.closed) return true;
  for (const std::string& known : found->second.names) {
    if (known == name) return true;
  }
  Diagnostic& diagnostic = context.diagnostics.error(where, path, "unknown " + scope + " '" + name + "'");
  diagnostic.suggest(name, found->second.names);
  if (diagnostic.notes.empty()) {
    // "policy" -> "policies", "signal" -> "signals"
    const std::string plural = scope.ends_with('y') ? scope.substr(0, scope.size() - 1) + "ies" : scope + "s";
    diagnostic.note(found->second.names.empty() ? "no " + plural + " are declared"
                                                : "declared " + plural + ": " + joined(found->second.names));
  }
  return false;
}

void validate(Spec& value, const Schema& schema, const KeyPath& path, ValidationContext& context) {
  Validator(context).run(value, schema, path);
}

}  // namespace horde
