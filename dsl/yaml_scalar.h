// YAML scalars both ways, by the YAML 1.2 core schema: reading a plain (unquoted) scalar as
// null, boolean, integer, real or string, and writing values so that they read back exactly
// (shortest round-trip reals, quotes only where a plain string would be misread).
#pragma once

#include <string>
#include <string_view>

#include "dsl/spec.h"

namespace horde {

// null (~, null, empty), true/false, decimal/0x/0o integers, reals (incl. .inf, .nan), else string.
Spec resolve_plain_scalar(const std::string& text, SourceLocation where);

// True when `text` is written as a number (YAML 1.2 core) that a 64-bit integer or real
// cannot hold (1e400, 1e-400): resolve_plain_scalar leaves it a string, and errors say why.
bool is_out_of_range_number(std::string_view text);

// The shortest text that reads back as the same double, always recognisable as a real:
// "0.1", "1.0", "1.0e-05", ".inf", "-.inf", ".nan".
std::string format_real(double value);

// `text` as a YAML scalar: plain when it reads back as the same string, else double-quoted
// with escapes.
std::string quote_string(std::string_view text);

}  // namespace horde
