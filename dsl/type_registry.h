// The plug-in point for built-in functions: each slot of a config (environments, feature
// maps, policies, learners, signals, γ, cumulants, interests, λ) looks `type:` names up in a
// TypeRegistry, which returns the type's parameters as schema fields or "unknown" (with
// the known names, for "did you mean"). questions/ and answers/ provide registries through
// adapters in dsl/; SchemaRegistry is the ready-made implementation.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dsl/schema.h"

namespace horde {

class TypeRegistry {
 public:
  virtual ~TypeRegistry() = default;
  // The parameters of `type` (not counting `type:` itself), or nullptr when it is unknown.
  virtual const std::vector<Field>* parameters(std::string_view type) const = 0;
  // Every known type name, in a stable order.
  virtual std::vector<std::string> names() const = 0;
  // One line about `type` ("" when undocumented).
  virtual std::string describe(std::string_view type) const = 0;
};

// A TypeRegistry filled in code: add() each type with its parameter fields.
class SchemaRegistry final : public TypeRegistry {
 public:
  // Registers (or replaces) `type`.
  void add(std::string type, std::vector<Field> parameters, std::string doc = "");

  const std::vector<Field>* parameters(std::string_view type) const override;
  std::vector<std::string> names() const override;
  std::string describe(std::string_view type) const override;

 private:
  struct Entry {
    std::string type;
    std::vector<Field> parameters;
    std::string doc;
  };
  std::vector<Entry> entries_;  // in registration order
};

}  // namespace horde
