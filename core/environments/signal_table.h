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

// The values a signal takes, declared by its environment: a tile coder uses it when a config
// gives no range of its own.
struct SignalRange {
  double min = 0;  // lowest value
  double max = 0;  // highest value (> min)
};

class SignalTable {
 public:
  // names: one per observation slot, in slot order; each non-empty and distinct
  // (throws std::invalid_argument otherwise).
  explicit SignalTable(std::vector<std::string> names);
  // The same, with a declared range per slot (ranges.size() == names.size(); an absent range
  // is std::nullopt).
  SignalTable(std::vector<std::string> names, std::vector<std::optional<SignalRange>> ranges);

  std::size_t size() const noexcept { return names_.size(); }                   // number of signals
  const std::string& name(std::size_t index) const { return names_.at(index); } // name of slot index
  const std::vector<std::string>& names() const noexcept { return names_; }     // all names, slot order
  std::optional<std::size_t> find(std::string_view name) const noexcept;        // slot of name, if any
  // Slot of name; throws std::out_of_range naming the signal and listing the known ones.
  std::size_t index(std::string_view name) const;
  // The declared range of slot index, if its environment declared one.
  std::optional<SignalRange> range(std::size_t index) const noexcept {
    return index < ranges_.size() ? ranges_[index] : std::nullopt;
  }

 private:
  std::vector<std::string> names_;
  std::vector<std::optional<SignalRange>> ranges_;  // empty, or one per slot  // slot order; a handful of names, so lookup is a linear scan
};

}  // namespace horde
