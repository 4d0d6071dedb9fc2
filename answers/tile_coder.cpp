// tile_coder: hashed tile coding of signals (core/features/tile_coder.h), the paper's φ; by
// default each variable is tiled on its own.
#include <stdexcept>

#include "answers/answer_functions.h"

namespace horde {
namespace {

std::shared_ptr<const FeatureMap> build_tile_coder(const Params& p, const SignalLookup& lookup, std::size_t signals) {
  TileCoderConfig config;
  config.input_count = static_cast<Index>(signals);
  config.memory = static_cast<Index>(p.integer("memory"));
  config.bias = p.boolean("bias");
  config.count_collisions = p.boolean("count_collisions");
  const auto tilings = static_cast<std::uint32_t>(p.integer("tilings"));
  // The DSL has filled each variable's range (from the config or the environment's declaration)
  // and turned `signals` into variables.
  std::vector<TileVariable> variables;
  if (p.has("variables"))
    for (const Params& v : p.records("variables"))
      variables.push_back({lookup(v.text("signal")), v.number("min"), v.number("max"),
                           static_cast<std::uint32_t>(v.integer("resolution")), v.boolean("wrap")});
  if (variables.empty()) throw std::invalid_argument("a tile coder needs `variables` or `signals`");
  if (p.boolean("joint")) {
    config.groups.push_back({variables, tilings});
  } else {
    for (const auto& v : variables) config.groups.push_back({{v}, tilings});
  }
  return std::make_shared<TileFeatureMap>(std::move(config));
}

}  // namespace

TypeEntry<FeatureMapBuilder> tile_coder_features() {
  ParamSpec variables = typed_param("variables", ParamSpec::Type::records,
                                    "the tiled signals, each with its range (default: the range the environment declares)", false);
  variables.fields = {signal_param("signal", "the signal"), number_param("min", "lower end of the range"),
                      number_param("max", "upper end of the range"),
                      bounded(integer_param("resolution", "tiles across the range", 8), 1, std::nullopt),
                      boolean_param("wrap", "periodic variable (angles)", false)};
  return {"tile_coder",
          "hashed tile coding; by default each variable tiled on its own (the paper's layout), joint: true tiles them together",
          {variables,
           typed_param("signals", ParamSpec::Type::signals,
                       "more tiled signals, each over the range its environment declares, at `resolution`", false),
           bounded(integer_param("resolution", "tiles across the range of each of `signals`", 8), 1, std::nullopt),
           bounded(integer_param("tilings", "tilings per group (a power of two)", 16), 1, std::nullopt),
           bounded(integer_param("memory", "hashed feature memory (the paper: 10^6 + 1)", 1000001), 2, std::nullopt),
           boolean_param("bias", "add an always-on feature", true),
           boolean_param("joint", "tile all variables jointly instead of each on its own", false),
           boolean_param("count_collisions", "count hashing collisions (8 bytes per feature)", false)},
          build_tile_coder};
}

}  // namespace horde
