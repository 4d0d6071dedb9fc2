#include "dsl/source_location.h"

#include <utility>

namespace horde {

SourceLocation SourceLocation::in_file(std::string file, int line, int column) {
  SourceLocation where;
  where.origin = Origin::file;
  where.file = std::move(file);
  where.line = line;
  where.column = column;
  return where;
}

SourceLocation SourceLocation::in_lua(std::string file, int line) {
  SourceLocation where;
  where.origin = Origin::lua;
  where.file = std::move(file);
  where.line = line;
  return where;
}

SourceLocation SourceLocation::in_override(int index, std::string text) {
  SourceLocation where;
  where.origin = Origin::override_text;
  where.index = index;
  where.text = std::move(text);
  return where;
}

SourceLocation SourceLocation::from_default() {
  SourceLocation where;
  where.origin = Origin::default_value;
  return where;
}

std::string SourceLocation::str() const {
  switch (origin) {
    case Origin::unknown:
      return "";
    case Origin::default_value:
      return "default";
    case Origin::override_text:
      return std::string("override #").append(std::to_string(index)).append(" `").append(text).append("`");
    case Origin::file:
    case Origin::lua:
      break;
  }
  std::string out = file;
  if (line > 0) out.append(":").append(std::to_string(line));
  if (line > 0 && column > 0) out.append(":").append(std::to_string(column));
  return out;
}

std::string SourceLocation::provenance() const {
  return origin == Origin::lua ? str() + " (lua)" : str();
}

}  // namespace horde
