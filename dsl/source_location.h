// Where a config value came from: a file position (YAML gives line and column, Lua a line),
// a command-line override, or a schema default. Every spec node carries one, so that every
// error and every provenance comment can name its origin.
#pragma once

#include <string>

namespace horde {

// The kind of place a value came from.
enum class Origin {
  unknown,        // built in code (tests, tools)
  file,           // a YAML file: line and column
  lua,            // a value produced by a Lua config: file and (where known) line
  override_text,  // a command-line override `key=value`
  default_value,  // filled in from the schema's default
};

struct SourceLocation {
  Origin origin = Origin::unknown;
  std::string file;   // file path as the user wrote it (relative to the working folder)
  int line = 0;       // 1-based; 0 when unknown
  int column = 0;     // 1-based; 0 when unknown
  int index = 0;      // override: its 1-based position on the command line
  std::string text;   // override: its text, e.g. "run.seed=3"

  // A position in a YAML (or other text) file.
  static SourceLocation in_file(std::string file, int line, int column);
  // A value produced by a Lua config; line 0 when only the file is known.
  static SourceLocation in_lua(std::string file, int line);
  // The k-th command-line override (1-based) with its text.
  static SourceLocation in_override(int index, std::string text);
  // A value the schema filled in.
  static SourceLocation from_default();

  // "f.yaml:3:5", "gen.lua:12", "gen.lua", "override #2 `run.seed=3`", "default" or "".
  std::string str() const;
  // As str(), with " (lua)" after Lua positions: the provenance comment text.
  std::string provenance() const;
  // True for a file position with at least a file name.
  bool in_a_file() const { return origin == Origin::file || origin == Origin::lua; }
};

}  // namespace horde
