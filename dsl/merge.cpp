#include "dsl/merge.h"

#include <set>
#include <string>

namespace horde {

bool is_named_list(const Spec& spec) {
  if (!spec.is_list() || spec.items().empty()) return false;
  for (const Spec& item : spec.items()) {
    if (!item.element_name()) return false;
  }
  return true;
}

void merge_onto(Spec& base, const Spec& overlay) {
  if (base.is_map() && overlay.is_map()) {
    for (const Spec::Entry& entry : overlay.entries()) {
      if (Spec* existing = base.find(entry.key)) {
        merge_onto(*existing, entry.value);
      } else {
        base.entries().push_back(entry);
      }
    }
    return;
  }
  if (is_named_list(base) && is_named_list(overlay)) {
    std::set<std::string> overlay_names;  // a name twice in one file is a duplicate for validation, not a merge
    for (const Spec& item : overlay.items()) {
      const bool again = !overlay_names.insert(*item.element_name()).second;
      if (Spec* existing = again ? nullptr : base.find_named(*item.element_name())) {
        merge_onto(*existing, item);
      } else {
        base.items().push_back(item);
      }
    }
    return;
  }
  base = overlay;
}

}  // namespace horde
