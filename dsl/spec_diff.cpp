#include "dsl/spec_diff.h"

#include "dsl/canonical_yaml.h"
#include "dsl/merge.h"

namespace horde {
namespace {

// The root itself has no key path; show it as ".".
std::string shown(const KeyPath& path) { return path.empty() ? "." : path.str(); }

class Differ {
 public:
  void run(const Spec& a, const Spec& b, const KeyPath& path) {
    if (a.is_map() && b.is_map()) {
      for (const Spec::Entry& entry : a.entries()) {
        if (const Spec* other = b.find(entry.key)) {
          run(entry.value, *other, path.key(entry.key));
        } else {
          removed(path.key(entry.key), entry.value);
        }
      }
      for (const Spec::Entry& entry : b.entries()) {
        if (!a.find(entry.key)) added(path.key(entry.key), entry.value);
      }
      return;
    }
    if (is_named_list(a) && is_named_list(b)) {
      for (const Spec& item : a.items()) {
        const std::string& name = *item.element_name();
        if (const Spec* other = b.find_named(name)) {
          run(item, *other, path.key(name));
        } else {
          removed(path.key(name), item);
        }
      }
      for (const Spec& item : b.items()) {
        if (!a.find_named(*item.element_name())) added(path.key(*item.element_name()), item);
      }
      return;
    }
    if (a.is_list() && b.is_list()) {
      const std::size_t common = std::min(a.items().size(), b.items().size());
      for (std::size_t i = 0; i < common; ++i) run(a.items()[i], b.items()[i], path.index(i));
      for (std::size_t i = common; i < a.items().size(); ++i) removed(path.index(i), a.items()[i]);
      for (std::size_t i = common; i < b.items().size(); ++i) added(path.index(i), b.items()[i]);
      return;
    }
    if (!a.same_value(b)) lines_.push_back("~ " + shown(path) + ": " + print_flow(a) + " -> " + print_flow(b));
  }

  std::vector<std::string> lines() const { return lines_; }

 private:
  void added(const KeyPath& path, const Spec& value) { lines_.push_back("+ " + shown(path) + ": " + print_flow(value)); }
  void removed(const KeyPath& path, const Spec& value) {
    lines_.push_back("- " + shown(path) + ": " + print_flow(value));
  }

  std::vector<std::string> lines_;
};

}  // namespace

std::vector<std::string> diff_specs(const Spec& before, const Spec& after) {
  Differ differ;
  differ.run(before, after, KeyPath());
  return differ.lines();
}

}  // namespace horde
