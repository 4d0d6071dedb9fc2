// Errors are data: every problem found while loading a config is collected (not just the
// first) and reported as `FILE:LINE:COL: error: KEY.PATH: MESSAGE`, each with optional notes
// ("did you mean 'lambda'?", "included from base.yaml:3:3", a Lua traceback).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/key_path.h"
#include "dsl/source_location.h"

namespace horde {

// How bad a diagnostic is: errors stop the run, warnings are only shown.
enum class Severity { error, warning };

struct Diagnostic {
  Severity severity = Severity::error;
  SourceLocation location;         // where the offending value is
  std::string path;                // its key path ("" when the problem is not about one value)
  std::string message;             // what is wrong and what was expected
  std::vector<std::string> notes;  // extra lines, each printed as "  note: ..."

  // Adds a note; returns *this so that notes chain.
  Diagnostic& note(std::string text);
  // Adds "did you mean 'X'?" when a candidate is close to `word`; returns *this.
  Diagnostic& suggest(std::string_view word, const std::vector<std::string>& candidates);
  // "LOCATION: error: PATH: MESSAGE" followed by the note lines.
  std::string str() const;
};

class Diagnostics {
 public:
  // Records an error; the reference is valid until the next diagnostic is added.
  Diagnostic& error(SourceLocation location, const KeyPath& path, std::string message);
  // Records an error that is not about one key path.
  Diagnostic& error(SourceLocation location, std::string message);
  // Records a warning.
  Diagnostic& warning(SourceLocation location, const KeyPath& path, std::string message);

  // Appends every diagnostic of `other`, in order.
  void append(const Diagnostics& other);

  bool has_errors() const { return error_count() > 0; }
  std::size_t error_count() const;
  const std::vector<Diagnostic>& all() const { return items_; }
  std::vector<Diagnostic>& all() { return items_; }

  // Every diagnostic in the order found, then "N error(s)" (empty when there is nothing).
  std::string report() const;

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace horde
