// A small declarative schema language for specs: scalars with ranges and enumerations,
// lists, records (a fixed set of keys: required, optional or defaulted), dictionaries
// (user-named keys: signals, features, policies), typed maps whose parameters depend on
// their `type:` (looked up in a TypeRegistry the caller provides), references to declared
// names, and custom checks. validate() reports every problem (unknown keys with "did you
// mean", wrong types, out-of-range values, missing keys, duplicate names), fills defaults,
// normalises numbers (integer → real where a real is expected) and orders record keys as
// the schema lists them, so that the resolved tree prints canonically.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsl/diagnostics.h"
#include "dsl/key_path.h"
#include "dsl/spec.h"

namespace horde {

class TypeRegistry;
struct Field;
struct ValidationContext;

class Schema {
 public:
  // What a value must be.
  enum class Kind { any, boolean, integer, number, string, list, record, dictionary, typed, custom };
  // A check run on a value (custom schemas, and then() refinements).
  using Check = std::function<void(Spec& value, const KeyPath& path, ValidationContext& context)>;

  static Schema any();                                  // anything, left as written
  static Schema boolean();                              // true / false
  static Schema integer();                              // integers (integral reals accepted)
  static Schema number();                               // reals (integers accepted, stored as reals)
  static Schema string();                               // text
  static Schema list(Schema element);                   // a list of `element`
  static Schema record(std::vector<Field> fields);      // a map with exactly these keys
  static Schema dictionary(Schema value);               // a map of user-chosen names to `value`
  // A map whose `type:` selects its parameters from `registry` (nullptr: any type, any
  // parameters). `what` names the kind of thing in messages ("feature", "learner").
  // `common` fields are accepted whatever the type.
  static Schema typed(const TypeRegistry* registry, std::string what, std::vector<Field> common = {});
  // A value checked by `check` alone; `expected` describes it in messages.
  static Schema custom(std::string expected, Check check);

  Schema in_range(double low, double high) const;  // numbers: low <= x <= high
  Schema above(double low) const;                  // numbers: x > low
  Schema at_least(double low) const;               // numbers: x >= low
  Schema at_most(double high) const;               // numbers: x <= high
  Schema one_of(std::vector<std::string> choices) const;  // strings: one of these
  // Strings: a name declared in the context's scope `scope` ("signal", "policy", ...).
  Schema refers_to(std::string scope) const;
  // Lists of maps: each element's `field` is a unique name (`what`: "demon") and element
  // paths read `list.NAME` instead of `list[i]`.
  Schema keyed_by(std::string field, std::string what) const;
  // An extra check, run when the value passed the structural one.
  Schema then(Check check) const;
  // A one-line description shown in documentation.
  Schema doc(std::string text) const;

  Kind kind() const { return kind_; }
  // "a number in [0, 1]", "an integer >= 1", "one of: a, b", "a map with type: ...".
  std::string expected() const;
  const std::vector<Field>& fields() const;          // record and typed (common) fields
  const Schema& element() const { return *element_; }  // list element / dictionary value
  const TypeRegistry* registry() const { return registry_; }
  const std::string& what() const { return what_; }
  const std::string& description() const { return doc_; }

 private:
  friend class Validator;
  Kind kind_ = Kind::any;
  std::optional<double> low_, high_;
  bool low_open_ = false;
  std::vector<std::string> choices_;
  std::string scope_;
  std::string key_field_, key_what_;
  std::shared_ptr<const Schema> element_;
  std::shared_ptr<const std::vector<Field>> fields_;
  const TypeRegistry* registry_ = nullptr;
  std::string what_;
  std::string expected_;
  Check check_, then_;
  std::string doc_;
};

// One key of a record.
struct Field {
  enum class Presence { required, optional, defaulted };
  std::string key;
  Schema schema;
  Presence presence = Presence::optional;
  Spec default_value;  // for Presence::defaulted
  std::string doc;     // one line for documentation and `horde list`
};

// A key that must be present.
Field required(std::string key, Schema schema, std::string doc = "");
// A key that may be absent (nothing is filled in).
Field optional(std::string key, Schema schema, std::string doc = "");
// A key filled with `value` (located "default") when absent.
Field defaulted(std::string key, Schema schema, Spec value, std::string doc = "");

// Names a config declares (signals, policies, ...), for Schema::refers_to.
struct NameScope {
  std::vector<std::string> names;
  bool closed = true;  // false: other names may exist (e.g. environment signals not known)
};

// What validation works with: where errors go, and the declared names.
struct ValidationContext {
  Diagnostics& diagnostics;
  std::map<std::string, NameScope> scopes;  // by scope name ("signal", "policy", "feature")
};

// Validates `value` against `schema` (see the file comment); errors go to context.diagnostics.
void validate(Spec& value, const Schema& schema, const KeyPath& path, ValidationContext& context);

// Checks that `name` is declared in `scope`; reports "unknown WHAT 'name'" (with did you mean)
// at `where` otherwise. Open or absent scopes accept every name.
bool check_reference(const std::string& name, const std::string& scope, const SourceLocation& where,
                     const KeyPath& path, ValidationContext& context);

}  // namespace horde
