#include "dsl/param_registry.h"

#include <cstdint>
#include <string>
#include <type_traits>

namespace horde {
namespace {

Schema with_bounds(Schema schema, const ParamSpec& param) {
  if (param.min) schema = param.min_exclusive ? schema.above(*param.min) : schema.at_least(*param.min);
  if (param.max) schema = schema.at_most(*param.max);
  return schema;
}

// Builders narrow integer parameters to 32 bits (sizes, counts, indices): without a bound of
// its own, an integer must fit, or 4294967296 would wrap to 0. Checked before narrowing.
Schema with_integer_bounds(const ParamSpec& param) {
  return with_bounds(Schema::integer(), param).then([](Spec& value, const KeyPath& path, ValidationContext& context) {
    constexpr std::int64_t kLowest = -2147483648LL, kHighest = 2147483647LL;
    if (!value.is_int() || (value.as_int() >= kLowest && value.as_int() <= kHighest)) return;
    const bool low = value.as_int() < kLowest;
    context.diagnostics.error(value.location(), path,
                              std::to_string(value.as_int()) + " is out of range: it is stored in 32 bits (" +
                                  (low ? "at least " + std::to_string(kLowest) : "at most " + std::to_string(kHighest)) +
                                  ")");
  });
}

Schema schema_of(const ParamSpec& param) {
  switch (param.type) {
    case ParamSpec::Type::number: return with_bounds(Schema::number(), param);
    case ParamSpec::Type::integer: return with_integer_bounds(param);
    case ParamSpec::Type::boolean: return Schema::boolean();
    case ParamSpec::Type::text:
      return param.choices.empty() ? Schema::string() : Schema::string().one_of(param.choices);
    case ParamSpec::Type::signal: return Schema::string().refers_to("signal");
    case ParamSpec::Type::numbers: return Schema::list(with_bounds(Schema::number(), param));
    case ParamSpec::Type::signals: return Schema::list(Schema::string().refers_to("signal"));
    case ParamSpec::Type::records: return Schema::list(Schema::record(fields_from_params(param.fields)));
    case ParamSpec::Type::record: return Schema::record(fields_from_params(param.fields));
    case ParamSpec::Type::texts: {
      const Schema element = param.choices.empty() ? Schema::string() : Schema::string().one_of(param.choices);
      const Schema list = Schema::list(element);
      std::string expected = "a string or a list of strings";
      if (!param.choices.empty()) {
        expected = "one of";
        for (const auto& c : param.choices) expected += (expected == "one of" ? " " : ", ") + c;
        expected += ", or a list of them";
      }
      return Schema::custom(expected, [list](Spec& value, const KeyPath& path, ValidationContext& context) {
        if (value.is_string()) value = Spec::list({value}, value.location());
        validate(value, list, path, context);
        if (value.is_list() && value.items().empty())
          context.diagnostics.error(value.location(), path, "expected at least one entry");
      });
    }
  }
  return Schema::any();
}

}  // namespace

Spec spec_from_param_value(const ParamValue& value) {
  return std::visit(
      [](const auto& v) -> Spec {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, double>) {
          return Spec::real(v);
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          return Spec::integer(v);
        } else if constexpr (std::is_same_v<T, bool>) {
          return Spec::boolean(v);
        } else if constexpr (std::is_same_v<T, std::string>) {
          return Spec::string(v);
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          Spec::List items;
          for (double x : v) items.push_back(Spec::real(x));
          return Spec::list(std::move(items));
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          Spec::List items;
          for (const std::string& x : v) items.push_back(Spec::string(x));
          return Spec::list(std::move(items));
        } else {
          Spec::List items;
          for (const Params& record : v) {
            Spec map = Spec::map();
            for (const auto& [key, inner] : record.values()) map.set(key, spec_from_param_value(inner));
            items.push_back(std::move(map));
          }
          return Spec::list(std::move(items));
        }
      },
      value);
}

Field field_from_param(const ParamSpec& param) {
  Schema schema = schema_of(param).doc(param.doc);
  if (param.required) return required(param.name, schema, param.doc);
  if (param.fallback) return defaulted(param.name, schema, spec_from_param_value(*param.fallback), param.doc);
  if (param.type == ParamSpec::Type::record) return defaulted(param.name, schema, Spec::map(), param.doc);
  return optional(param.name, schema, param.doc);
}

std::vector<Field> fields_from_params(const std::vector<ParamSpec>& params) {
  std::vector<Field> fields;
  fields.reserve(params.size());
  for (const ParamSpec& param : params) fields.push_back(field_from_param(param));
  return fields;
}

}  // namespace horde
