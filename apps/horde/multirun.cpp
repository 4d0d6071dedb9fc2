#include "apps/horde/multirun.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace horde {
namespace {

// The text without leading and trailing blanks.
std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return "";
  return std::string(s.substr(first, s.find_last_not_of(" \t") - first + 1));
}

// Splits at the commas that are outside brackets, braces, parentheses and quotes.
std::vector<std::string> split_top_level(std::string_view text) {
  std::vector<std::string> parts;
  int depth = 0;
  char quote = 0;
  std::size_t start = 0;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char ch = text[k];
    if (quote) {
      if (ch == quote) quote = 0;
    } else if (ch == '\'' || ch == '"') {
      quote = ch;
    } else if (ch == '[' || ch == '{' || ch == '(') {
      ++depth;
    } else if ((ch == ']' || ch == '}' || ch == ')') && depth > 0) {
      --depth;
    } else if (ch == ',' && depth == 0) {
      parts.push_back(trim(text.substr(start, k - start)));
      start = k + 1;
    }
  }
  parts.push_back(trim(text.substr(start)));
  return parts;
}

// The arguments of `name(...)` when `text` is such a call.
std::optional<std::vector<std::string>> call_arguments(const std::string& text, const std::string& name) {
  if (text.rfind(name + "(", 0) != 0 || text.back() != ')') return std::nullopt;
  return split_top_level(std::string_view(text).substr(name.size() + 1, text.size() - name.size() - 2));
}

// True when the whole text is an integer.
bool is_integer(const std::string& s) {
  std::size_t used = 0;
  try {
    std::stoll(s, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == s.size();
}

// The whole text as a number, if it is one.
std::optional<double> number(const std::string& s) {
  std::size_t used = 0;
  try {
    const double x = std::stod(s, &used);
    if (used == s.size()) return x;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// The shortest text that reads back as x.
std::string shortest(double x) {
  char buf[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::stod(buf) == x) break;
  }
  return buf;
}

// The values of range(start, stop[, step]), integers when every argument is one.
std::vector<std::string> range_values(const std::vector<std::string>& args, const std::string& text, std::string* error) {
  std::vector<std::string> out;
  auto fail = [&](const std::string& why) {
    *error = "'" + text + "': " + why;
    return std::vector<std::string>{};
  };
  if (args.size() < 2 || args.size() > 3) return fail("expected range(start, stop[, step])");
  std::vector<double> v;
  bool integers = true;
  for (const auto& a : args) {
    const auto x = number(a);
    if (!x) return fail("'" + a + "' is not a number");
    v.push_back(*x);
    integers = integers && is_integer(a);
  }
  const double step = args.size() == 3 ? v[2] : 1.0;
  if (step == 0) return fail("the step is 0");
  const double count = std::ceil((v[1] - v[0]) / step);
  for (double k = 0; k < count; ++k) {
    const double x = v[0] + k * step;
    out.push_back(integers ? std::to_string(static_cast<long long>(x)) : shortest(x));
  }
  if (out.empty()) return fail("the range is empty");
  return out;
}

}  // namespace

std::optional<std::vector<std::string>> sweep_values(std::string_view raw, std::string* error) {
  const std::string text = trim(raw);
  if (!text.empty()) {
    if (auto args = call_arguments(text, "range")) return range_values(*args, text, error);
    if (auto args = call_arguments(text, "choice")) {
      if (args->size() == 1 && args->front().empty()) *error = "'" + text + "': expected choice(a, b, ...)";
      return *args;
    }
  }
  std::vector<std::string> parts = split_top_level(text);
  if (parts.size() == 1) return std::nullopt;
  return parts;
}

std::optional<std::pair<std::string, std::string>> split_override(std::string_view text) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos) return std::nullopt;
  return std::make_pair(std::string(text.substr(0, eq)), std::string(text.substr(eq + 1)));
}

std::vector<std::vector<std::string>> expand_axes(const std::vector<SweepAxis>& axes, Expansion expansion) {
  std::vector<std::vector<std::string>> cells(1);
  if (axes.empty()) return cells;
  if (expansion == Expansion::zip) {
    const std::size_t n = axes[0].values.size();
    for (const auto& axis : axes)
      if (axis.values.size() != n) throw std::invalid_argument("zip needs lists of equal lengths");
    cells.assign(n, {});
    for (std::size_t k = 0; k < n; ++k)
      for (const auto& axis : axes) cells[k].push_back(axis.key + "=" + axis.values[k]);
    return cells;
  }
  for (const auto& axis : axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& cell : cells) {
      for (const auto& value : axis.values) {
        next.push_back(cell);
        next.back().push_back(axis.key + "=" + value);
      }
    }
    cells = std::move(next);
  }
  return cells;
}

namespace {

// The key's last dotted segment, without +/++ prefix.
std::string last_segment(const std::string& key) {
  const std::string bare = key.substr(key.find_first_not_of('+'));
  const auto dot = bare.rfind('.');
  return dot == std::string::npos ? bare : bare.substr(dot + 1);
}

}  // namespace

std::string combination_name(const std::vector<SweepAxis>& axes, const std::vector<std::string>& overrides) {
  std::string name;
  for (std::size_t a = 0; a < axes.size() && a < overrides.size(); ++a) {
    std::string key = last_segment(axes[a].key);
    for (std::size_t b = 0; b < axes.size(); ++b)
      if (b != a && last_segment(axes[b].key) == key) key = axes[a].key;
    name += (a ? "," : "") + key + "=" + overrides[a].substr(axes[a].key.size() + 1);
  }
  return name;
}

}  // namespace horde
