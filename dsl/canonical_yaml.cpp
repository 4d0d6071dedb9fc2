#include "dsl/canonical_yaml.h"

#include "dsl/lua/lua_function.h"
#include "dsl/yaml_scalar.h"

namespace horde {
namespace {

std::string function_flow(const LuaFunction& function) {
  switch (function.form) {
    case LuaFunction::Form::inline_source: return "{lua: " + quote_string(function.source) + "}";
    case LuaFunction::Form::file_function:
      return "{file: " + quote_string(function.file) + ", function: " + quote_string(function.name) + "}";
    case LuaFunction::Form::closure: break;
  }
  return "{lua_function: " + quote_string(function.defined_at.str()) + "}";
}

// Values printed on their key's line: scalars, functions and empty collections.
bool prints_inline(const Spec& value) {
  if (value.is_list()) return value.items().empty();
  if (value.is_map()) return value.entries().empty();
  return true;
}

class BlockPrinter {
 public:
  explicit BlockPrinter(const PrintOptions& options) : options_(options) {}

  // Prints `value` as the body of a block; `first` replaces the indentation of its first
  // line (it is "- " after a list dash).
  void block(const Spec& value, int indent, const std::string& first) {
    const std::string pad(static_cast<std::size_t>(indent), ' ');
    bool at_first = true;
    auto prefix = [&]() {
      const std::string text = at_first ? first : pad;
      at_first = false;
      return text;
    };
    if (value.is_map()) {
      for (const Spec::Entry& entry : value.entries()) {
        const std::string head = prefix() + quote_string(entry.key) + ":";
        if (prints_inline(entry.value)) {
          line(head + " " + print_flow(entry.value), entry.value);
        } else if (entry.value.is_map()) {
          out_ += head + "\n";
          block(entry.value, indent + 2, std::string(static_cast<std::size_t>(indent) + 2, ' '));
        } else {
          out_ += head + "\n";
          list(entry.value, indent + 2, std::string(static_cast<std::size_t>(indent) + 2, ' '));
        }
      }
      return;
    }
    if (value.is_list()) {
      list(value, indent, first);
      return;
    }
    line(prefix() + print_flow(value), value);
  }

  std::string text() const { return out_; }

 private:
  void list(const Spec& value, int indent, const std::string& first) {
    const std::string pad(static_cast<std::size_t>(indent), ' ');
    bool at_first = true;
    for (const Spec& item : value.items()) {
      const std::string dash = (at_first ? first : pad) + "- ";
      at_first = false;
      if (prints_inline(item)) {
        line(dash + print_flow(item), item);
      } else {
        block(item, indent + 2, dash);
      }
    }
  }

  void line(const std::string& text, const Spec& value) {
    out_ += text;
    const std::string origin = value.location().provenance();
    if (options_.provenance && !origin.empty()) out_ += "  # " + origin;
    out_ += "\n";
  }

  const PrintOptions& options_;
  std::string out_;
};

}  // namespace

std::string print_flow(const Spec& spec) {
  switch (spec.kind()) {
    case Spec::Kind::null: return "null";
    case Spec::Kind::boolean: return spec.as_bool() ? "true" : "false";
    case Spec::Kind::integer: return std::to_string(spec.as_int());
    case Spec::Kind::real: return format_real(spec.as_number());
    case Spec::Kind::string: return quote_string(spec.as_string());
    case Spec::Kind::function: return function_flow(*spec.as_function());
    case Spec::Kind::list: {
      std::string out = "[";
      for (const Spec& item : spec.items()) out += (out.size() > 1 ? ", " : "") + print_flow(item);
      return out + "]";
    }
    case Spec::Kind::map: {
      std::string out = "{";
      for (const Spec::Entry& entry : spec.entries()) {
        out += (out.size() > 1 ? ", " : "") + quote_string(entry.key) + ": " + print_flow(entry.value);
      }
      return out + "}";
    }
  }
  return "null";
}

std::string print_yaml(const Spec& spec, const PrintOptions& options) {
  if (prints_inline(spec)) return print_flow(spec) + "\n";
  BlockPrinter printer(options);
  printer.block(spec, 0, "");
  return printer.text();
}

}  // namespace horde
