// dense: signals used directly as feature values (a linear φ of the observation).
#include "answers/answer_functions.h"

namespace horde {

TypeEntry<FeatureMapBuilder> dense_features() {
  ParamSpec signals = typed_param("signals", ParamSpec::Type::signals, "the signals used as feature values", true);
  return {"dense", "signals used directly as feature values", {signals, boolean_param("bias", "append a constant 1", false)},
          [](const Params& p, const SignalLookup& lookup, std::size_t n) -> std::shared_ptr<const FeatureMap> {
            DenseFeaturesConfig c;
            c.inputs = lookup_all(p.names("signals"), lookup);
            c.input_count = static_cast<Index>(n);
            c.bias = p.boolean("bias");
            return std::make_shared<DenseFeatureMap>(std::move(c));
          }};
}

}  // namespace horde
