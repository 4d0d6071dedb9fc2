#include "core/environments/signal_table.h"

#include <stdexcept>

namespace horde {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

SignalTable::SignalTable(std::vector<std::string> names) : names_(std::move(names)) {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i].empty()) throw std::invalid_argument("SignalTable: signal " + std::to_string(i) + " has an empty name");
    for (std::size_t j = 0; j < i; ++j)
      if (names_[j] == names_[i]) throw std::invalid_argument("SignalTable: signal \"" + names_[i] + "\" appears twice");
  }
}

SignalTable::SignalTable(std::vector<std::string> names, std::vector<std::optional<SignalRange>> ranges)
    : SignalTable(std::move(names)) {
  if (ranges.size() != names_.size())
    throw std::invalid_argument("SignalTable: " + std::to_string(ranges.size()) + " ranges for " +
                                std::to_string(names_.size()) + " signals");
  for (std::size_t i = 0; i < ranges.size(); ++i)
    if (ranges[i] && !(ranges[i]->min < ranges[i]->max))
      throw std::invalid_argument("SignalTable: signal \"" + names_[i] + "\" has an empty range");
  ranges_ = std::move(ranges);
}

std::optional<std::size_t> SignalTable::find(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return i;
  return std::nullopt;
}

std::size_t SignalTable::index(std::string_view name) const {
  if (auto i = find(name)) return *i;
  throw std::out_of_range("SignalTable: no signal \"" + std::string(name) + "\"; known signals: " + joined(names_));
}

}  // namespace horde
