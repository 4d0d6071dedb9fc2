#include "dsl/yaml_scalar.h"

#include <charconv>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

namespace horde {
namespace {

bool is_one_of(std::string_view text, std::initializer_list<std::string_view> words) {
  for (std::string_view word : words) {
    if (text == word) return true;
  }
  return false;
}

bool all_of(std::string_view text, int (*predicate)(int)) {
  if (text.empty()) return false;
  for (char c : text) {
    if (!predicate(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

// [-+]?[0-9]+ (also 0x.. and 0o..), parsed into *out when it fits an int64.
bool parse_integer(std::string_view text, std::int64_t* out) {
  int base = 10;
  std::string_view digits = text;
  bool negative = false;
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'o')) {
    base = text[1] == 'x' ? 16 : 8;
    digits = text.substr(2);
    if (!all_of(digits, base == 16 ? isxdigit : isdigit)) return false;
  } else {
    if (!digits.empty() && (digits[0] == '-' || digits[0] == '+')) {
      negative = digits[0] == '-';
      digits = digits.substr(1);
    }
    if (!all_of(digits, isdigit)) return false;
  }
  std::uint64_t magnitude = 0;
  auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), magnitude, base);
  if (error != std::errc() || end != digits.data() + digits.size()) return false;
  if (!negative && magnitude > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return false;
  if (negative && magnitude > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) + 1) return false;
  *out = negative ? static_cast<std::int64_t>(0 - magnitude) : static_cast<std::int64_t>(magnitude);
  return true;
}

// (\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?: a decimal number without its sign.
bool has_decimal_shape(std::string_view rest) {
  std::size_t i = 0, mantissa_digits = 0;
  while (i < rest.size() && std::isdigit(static_cast<unsigned char>(rest[i]))) ++i, ++mantissa_digits;
  if (i < rest.size() && rest[i] == '.') {
    ++i;
    while (i < rest.size() && std::isdigit(static_cast<unsigned char>(rest[i]))) ++i, ++mantissa_digits;
  }
  if (mantissa_digits == 0) return false;
  if (i < rest.size() && (rest[i] == 'e' || rest[i] == 'E')) {
    ++i;
    if (i < rest.size() && (rest[i] == '-' || rest[i] == '+')) ++i;
    if (i == rest.size()) return false;
    while (i < rest.size() && std::isdigit(static_cast<unsigned char>(rest[i]))) ++i;
  }
  return i == rest.size();
}

// [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)? and the .inf/.nan spellings.
bool parse_real(std::string_view text, double* out) {
  std::string_view rest = text;
  bool negative = false;
  if (!rest.empty() && (rest[0] == '-' || rest[0] == '+')) {
    negative = rest[0] == '-';
    rest = rest.substr(1);
  }
  if (is_one_of(rest, {".inf", ".Inf", ".INF"})) {
    *out = negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    return true;
  }
  if (rest.size() == text.size() && is_one_of(text, {".nan", ".NaN", ".NAN"})) {
    *out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (!has_decimal_shape(rest)) return false;
  auto [end, error] = std::from_chars(text.data() + (text[0] == '+' ? 1 : 0), text.data() + text.size(), *out);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

Spec resolve_plain_scalar(const std::string& text, SourceLocation where) {
  if (is_one_of(text, {"", "~", "null", "Null", "NULL"})) return Spec::null(std::move(where));
  if (is_one_of(text, {"true", "True", "TRUE"})) return Spec::boolean(true, std::move(where));
  if (is_one_of(text, {"false", "False", "FALSE"})) return Spec::boolean(false, std::move(where));
  std::int64_t integer = 0;
  if (parse_integer(text, &integer)) return Spec::integer(integer, std::move(where));
  double real = 0;
  if (parse_real(text, &real)) return Spec::real(real, std::move(where));
  return Spec::string(text, std::move(where));
}

bool is_out_of_range_number(std::string_view text) {
  std::string_view rest = text;
  if (!rest.empty() && (rest[0] == '-' || rest[0] == '+')) rest = rest.substr(1);
  if (!has_decimal_shape(rest)) return false;
  std::int64_t integer = 0;
  double real = 0;
  return !parse_integer(text, &integer) && !parse_real(text, &real);
}

std::string format_real(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[64];
  auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  (void)error;  // 64 bytes always hold the shortest form of a double
  std::string text(buffer, end);
  // Keep it a real when read back (and readable by YAML 1.1 tools): 1 -> 1.0, 1e-05 -> 1.0e-05.
  const std::size_t exponent = text.find('e');
  const std::string mantissa = text.substr(0, exponent);
  if (mantissa.find('.') == std::string::npos) {
    text.insert(exponent == std::string::npos ? text.size() : exponent, ".0");
  }
  return text;
}

std::string quote_string(std::string_view text) {
  // Plain only for a conservative alphabet, and only if it does not read as another kind.
  bool plain = !text.empty() && !std::isspace(static_cast<unsigned char>(text.front())) &&
               !std::isspace(static_cast<unsigned char>(text.back()));
  if (plain && std::string_view("-?:,[]{}#&*!|>'\"%@`").find(text.front()) != std::string_view::npos) plain = false;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || c == '_' || c == '.' || c == '/' || c == '-' || c == '+' || c == ' ' || c == '(' ||
          c == ')' || c == '<' || c == '=')) {
      plain = false;
    }
  }
  if (plain && text.find(" #") != std::string_view::npos) plain = false;
  if (plain && !resolve_plain_scalar(std::string(text), {}).is_string()) plain = false;
  // YAML 1.1 readers take these for booleans; quote them so that every reader agrees.
  if (plain && is_one_of(text, {"y", "Y", "n", "N", "yes", "Yes", "YES", "no", "No", "NO", "on", "On", "ON", "off",
                                "Off", "OFF"})) {
    plain = false;
  }
  if (plain) return std::string(text);

  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escape[8];
          std::snprintf(escape, sizeof escape, "\\x%02x", static_cast<unsigned char>(c));
          out += escape;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

}  // namespace horde
