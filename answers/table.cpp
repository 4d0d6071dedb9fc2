// table: explicit feature rows selected by a state-index signal (Baird's counterexample).
#include <stdexcept>

#include "answers/answer_functions.h"
#include "core/features/fixed_features.h"

namespace horde {
namespace {

class TableFeatureMap final : public FeatureMap {
 public:
  TableFeatureMap(Index input, const std::vector<std::vector<double>>& rows) : input_(input), table_(rows) {}
  void encode(std::span<const double> signals, SparseVector& out) const override {
    const double s = signals[input_];
    if (!(s >= 0 && s < static_cast<double>(table_.states())))
      throw std::domain_error("table features: state " + std::to_string(s) + " outside [0, " +
                              std::to_string(table_.states()) + ")");
    table_.encode(static_cast<std::size_t>(s), out);
  }
  std::size_t max_active() const noexcept override { return table_.active_count(); }
  Index memory() const noexcept override { return table_.memory(); }

 private:
  Index input_;
  FixedFeatures table_;
};

}  // namespace

TypeEntry<FeatureMapBuilder> table_features() {
  ParamSpec values = typed_param("values", ParamSpec::Type::numbers, "the rows, flattened row after row", true);
  return {"table", "explicit feature rows selected by a state-index signal (e.g. Baird's features)",
          {signal_param("signal", "the state index"),
           bounded(required(integer_param("width", "features per row")), 1, std::nullopt), values},
          [](const Params& p, const SignalLookup& lookup, std::size_t) -> std::shared_ptr<const FeatureMap> {
            const auto width = static_cast<std::size_t>(p.integer("width"));
            const auto& flat = p.numbers("values");
            if (flat.empty() || flat.size() % width != 0)
              throw std::invalid_argument("values: " + std::to_string(flat.size()) +
                                          " numbers do not make whole rows of width " + std::to_string(width));
            std::vector<std::vector<double>> rows;
            for (std::size_t k = 0; k < flat.size(); k += width) rows.emplace_back(flat.begin() + k, flat.begin() + k + width);
            return std::make_shared<TableFeatureMap>(lookup(p.text("signal")), rows);
          }};
}

}  // namespace horde
