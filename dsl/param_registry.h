// The bridge from core's type tables (core/horde/type_table.h: `type:` names with ParamSpec
// parameters, filled by core/, questions/, answers/ and soccer/) to the schema language:
// each ParamSpec becomes a schema field with the same type, range, choices, default and doc.
#pragma once

#include <vector>

#include "core/horde/params.h"
#include "core/horde/type_table.h"
#include "dsl/schema.h"
#include "dsl/type_registry.h"

namespace horde {

// The schema field of one parameter (signal names refer to the "signal" scope).
Field field_from_param(const ParamSpec& param);
// The fields of a parameter list, in order.
std::vector<Field> fields_from_params(const std::vector<ParamSpec>& params);
// A parameter value (e.g. a default) as a spec.
Spec spec_from_param_value(const ParamValue& value);

// A TypeRegistry over a core TypeTable, converted once at construction.
template <class Builder>
class TableRegistry final : public TypeRegistry {
 public:
  explicit TableRegistry(const TypeTable<Builder>& table) {
    for (const auto& entry : table.entries()) registry_.add(entry.type, fields_from_params(entry.params), entry.doc);
  }
  const std::vector<Field>* parameters(std::string_view type) const override { return registry_.parameters(type); }
  std::vector<std::string> names() const override { return registry_.names(); }
  std::string describe(std::string_view type) const override { return registry_.describe(type); }

 private:
  SchemaRegistry registry_;
};

}  // namespace horde
