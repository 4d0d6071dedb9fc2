// Parameters of registered types (feature maps, signal functions, policies, environments,
// learners), in plain data that core/ understands without YAML: ParamSpec describes a
// parameter (type, default, range, one-line doc) and Params carries validated values. The
// DSL turns ParamSpecs into schema fields and validated config nodes into Params.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace horde {

class Params;

// One parameter value. Records (lists of parameter maps) describe e.g. a tile coder's variables.
using ParamValue = std::variant<double, std::int64_t, bool, std::string, std::vector<double>,
                                std::vector<std::string>, std::vector<Params>>;

class Params {
 public:
  void set(std::string name, ParamValue value);  // adds or replaces
  bool has(std::string_view name) const noexcept;
  // Typed reads; std::invalid_argument "parameter 'x': missing" or "...: expected a number".
  double number(std::string_view name) const;               // a number (integers accepted)
  std::int64_t integer(std::string_view name) const;        // an integer (integral numbers accepted)
  bool boolean(std::string_view name) const;
  const std::string& text(std::string_view name) const;
  const std::vector<double>& numbers(std::string_view name) const;
  const std::vector<std::string>& names(std::string_view name) const;
  const std::vector<Params>& records(std::string_view name) const;
  // Reads with a fallback when absent.
  double number_or(std::string_view name, double fallback) const;
  std::int64_t integer_or(std::string_view name, std::int64_t fallback) const;
  bool boolean_or(std::string_view name, bool fallback) const;
  std::string text_or(std::string_view name, std::string fallback) const;
  const std::vector<std::pair<std::string, ParamValue>>& values() const noexcept { return values_; }

 private:
  const ParamValue& get(std::string_view name) const;
  std::vector<std::pair<std::string, ParamValue>> values_;  // in insertion order
};

// Describes one parameter of a registered type.
struct ParamSpec {
  enum class Type {
    number,   // a real
    integer,  // a whole number
    boolean,  // true / false
    text,     // a string (choices, if given, restrict it)
    signal,   // the name of a signal
    numbers,  // a list of reals
    signals,  // a list of signal names
    records,  // a list of maps, each with `fields`
    record,   // one map with `fields` (always present; its values reach Params as "name.field")
    texts,    // a list of strings (choices, if given, restrict each); one string is a list of one
  };
  std::string name;                   // the key users write
  Type type = Type::number;
  std::string doc;                    // one line, shown by `horde list`
  bool required = false;              // must be given
  std::optional<ParamValue> fallback; // default when absent and not required (none: stays absent)
  std::optional<double> min, max;     // numbers and integers: inclusive bounds
  bool min_exclusive = false;         // min is a strict bound (x > min)
  std::vector<std::string> choices;   // text: allowed values
  std::vector<ParamSpec> fields;      // records: the keys of each element
};

// Shorthands for registries.
ParamSpec number_param(std::string name, std::string doc, std::optional<double> fallback = std::nullopt);
ParamSpec integer_param(std::string name, std::string doc, std::optional<std::int64_t> fallback = std::nullopt);
ParamSpec boolean_param(std::string name, std::string doc, bool fallback);
ParamSpec text_param(std::string name, std::string doc, std::vector<std::string> choices, std::string fallback);
ParamSpec signal_param(std::string name, std::string doc);   // required
ParamSpec typed_param(std::string name, ParamSpec::Type type, std::string doc, bool is_required);  // any type, no default
ParamSpec record_param(std::string name, std::string doc, std::vector<ParamSpec> fields);  // a nested map
ParamSpec required(ParamSpec spec);                          // marks it required (drops the default)
ParamSpec bounded(ParamSpec spec, std::optional<double> min, std::optional<double> max, bool min_exclusive = false);

}  // namespace horde
