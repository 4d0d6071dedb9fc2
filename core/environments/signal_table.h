// The names of the signals in an observation: a name -> index table fixed when the
// environment is built, so that feature maps and configs can look a signal up once, by
// name, and then read it by index every step.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace horde {

class SignalTable {
 public:
  // names: one per observation slot, in slot order; each non-empty and distinct
  // (throws std::invalid_argument otherwise).
  explicit SignalTable(std::vector<std::string> names);

  std::size_t size() const noexcept { return names_.size(); }                   // number of signals
  const std::string& name(std::size_t index) const { return names_.at(index); } // name of slot index
  const std::vector<std::string>& names() const noexcept { return names_; }     // all names, slot order
  std::optional<std::size_t> find(std::string_view name) const noexcept;        // slot of name, if any
  // Slot of name; throws std::out_of_range naming the signal and listing the known ones.
  std::size_t index(std::string_view name) const;

 private:
  std::vector<std::string> names_;  // slot order; a handful of names, so lookup is a linear scan
};

}  // namespace horde
