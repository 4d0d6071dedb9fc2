#include "dsl/type_registry.h"

namespace horde {

void SchemaRegistry::add(std::string type, std::vector<Field> parameters, std::string doc) {
  for (Entry& entry : entries_) {
    if (entry.type == type) {
      entry.parameters = std::move(parameters);
      entry.doc = std::move(doc);
      return;
    }
  }
  entries_.push_back(Entry{std::move(type), std::move(parameters), std::move(doc)});
}

const std::vector<Field>* SchemaRegistry::parameters(std::string_view type) const {
  for (const Entry& entry : entries_) {
    if (entry.type == type) return &entry.parameters;
  }
  return nullptr;
}

std::vector<std::string> SchemaRegistry::names() const {
  std::vector<std::string> names;
  for (const Entry& entry : entries_) names.push_back(entry.type);
  return names;
}

std::string SchemaRegistry::describe(std::string_view type) const {
  for (const Entry& entry : entries_) {
    if (entry.type == type) return entry.doc;
  }
  return "";
}

}  // namespace horde
