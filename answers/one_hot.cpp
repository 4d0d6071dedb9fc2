// one_hot: tabular φ, the (integer) signal selects one of `size` features.
#include "answers/answer_functions.h"

namespace horde {

TypeEntry<FeatureMapBuilder> one_hot_features() {
  return {"one_hot", "tabular features: the (integer) signal selects one of `size` features",
          {signal_param("signal", "the state index"),
           bounded(required(integer_param("size", "number of features")), 1, std::nullopt)},
          [](const Params& p, const SignalLookup& lookup, std::size_t) -> std::shared_ptr<const FeatureMap> {
            return std::make_shared<OneHotFeatureMap>(lookup(p.text("signal")), static_cast<Index>(p.integer("size")));
          }};
}

}  // namespace horde
