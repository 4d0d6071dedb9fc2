#include "dsl/diagnostics.h"

#include <utility>

#include "dsl/did_you_mean.h"

namespace horde {

Diagnostic& Diagnostic::note(std::string text) {
  notes.push_back(std::move(text));
  return *this;
}

Diagnostic& Diagnostic::suggest(std::string_view word, const std::vector<std::string>& candidates) {
  if (auto match = closest_match(word, candidates)) note("did you mean '" + *match + "'?");
  return *this;
}

std::string Diagnostic::str() const {
  std::string out;
  const std::string where = location.str();
  if (!where.empty()) out += where + ": ";
  out += severity == Severity::error ? "error: " : "warning: ";
  if (!path.empty()) out += path + ": ";
  out += message;
  for (const std::string& line : notes) out += "\n  note: " + line;
  return out;
}

Diagnostic& Diagnostics::error(SourceLocation location, const KeyPath& path, std::string message) {
  items_.push_back(Diagnostic{Severity::error, std::move(location), path.str(), std::move(message), {}});
  return items_.back();
}

Diagnostic& Diagnostics::error(SourceLocation location, std::string message) {
  items_.push_back(Diagnostic{Severity::error, std::move(location), "", std::move(message), {}});
  return items_.back();
}

Diagnostic& Diagnostics::warning(SourceLocation location, const KeyPath& path, std::string message) {
  items_.push_back(Diagnostic{Severity::warning, std::move(location), path.str(), std::move(message), {}});
  return items_.back();
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

std::size_t Diagnostics::error_count() const {
  std::size_t count = 0;
  for (const Diagnostic& item : items_) count += item.severity == Severity::error ? 1 : 0;
  return count;
}

std::string Diagnostics::report() const {
  std::string out;
  for (const Diagnostic& item : items_) out += item.str() + "\n";
  const std::size_t errors = error_count();
  if (errors > 0) out += std::to_string(errors) + (errors == 1 ? " error\n" : " errors\n");
  return out;
}

}  // namespace horde
