#include "answers/answer_functions.h"

namespace horde {

const FeatureMapTable& feature_map_types() {
  static const FeatureMapTable table = [] {
    FeatureMapTable t("feature map");
    for (auto entry : {tile_coder_features, dense_features, one_hot_features, table_features}) t.add(entry());
    return t;
  }();
  return table;
}

}  // namespace horde
