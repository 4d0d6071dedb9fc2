#include "dsl/key_path.h"

#include <cctype>

namespace horde {
namespace {

// A key prints bare after a dot only if parsing it back gives the same key.
bool needs_brackets(std::string_view key) {
  if (key.empty()) return true;
  for (char c : key) {
    if (c == '.' || c == '[' || c == ']' || c == '=' || std::isspace(static_cast<unsigned char>(c))) return true;
  }
  return false;
}

bool all_digits(std::string_view text) {
  if (text.empty()) return false;
  for (char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

}  // namespace

KeyPath KeyPath::key(std::string_view key) const {
  KeyPath out = *this;
  out.segments_.push_back(Segment{false, std::string(key), 0});
  return out;
}

KeyPath KeyPath::index(std::size_t index) const {
  KeyPath out = *this;
  out.segments_.push_back(Segment{true, "", index});
  return out;
}

KeyPath KeyPath::parent() const {
  KeyPath out = *this;
  if (!out.segments_.empty()) out.segments_.pop_back();
  return out;
}

std::string KeyPath::str() const {
  std::string out;
  for (const Segment& segment : segments_) {
    if (segment.is_index) {
      out += '[';
      out += std::to_string(segment.index);
      out += ']';
    } else if (needs_brackets(segment.key)) {
      out += '[';
      out += segment.key;
      out += ']';
    } else {
      if (!out.empty()) out += ".";
      out += segment.key;
    }
  }
  return out;
}

std::optional<KeyPath> KeyPath::parse(std::string_view text, std::string* error) {
  KeyPath path;
  std::size_t i = 0;
  bool expect_key = true;  // at the start and after a '.'
  while (i < text.size()) {
    if (text[i] == '[') {
      const std::size_t close = text.find(']', i);
      if (close == std::string_view::npos) {
        *error = "unclosed '[' in key path '" + std::string(text) + "'";
        return std::nullopt;
      }
      const std::string_view inside = text.substr(i + 1, close - i - 1);
      if (inside.empty()) {
        *error = "empty '[]' in key path '" + std::string(text) + "'";
        return std::nullopt;
      }
      path = all_digits(inside) ? path.index(std::stoull(std::string(inside))) : path.key(inside);
      i = close + 1;
      expect_key = false;
      continue;
    }
    if (text[i] == '.') {
      if (expect_key) {
        *error = "empty key in key path '" + std::string(text) + "'";
        return std::nullopt;
      }
      expect_key = true;
      ++i;
      continue;
    }
    if (!expect_key) {
      *error = "expected '.' or '[' after ']' in key path '" + std::string(text) + "'";
      return std::nullopt;
    }
    std::size_t end = i;
    while (end < text.size() && text[end] != '.' && text[end] != '[') ++end;
    const std::string_view key = text.substr(i, end - i);
    if (key.find(']') != std::string_view::npos) {
      *error = "unexpected ']' in key path '" + std::string(text) + "'";
      return std::nullopt;
    }
    path = path.key(key);
    i = end;
    expect_key = false;
  }
  if (path.empty() || expect_key) {
    *error = "empty key in key path '" + std::string(text) + "'";
    return std::nullopt;
  }
  return path;
}

}  // namespace horde
