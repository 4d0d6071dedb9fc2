#include "answers/answer_functions.h"

#include <stdexcept>

#include "core/features/fixed_features.h"

namespace horde {
namespace {

// Explicit feature rows selected by a state-index signal (Baird's counterexample).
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

const SignalFunctionTable& answer_functions() {
  static const SignalFunctionTable table = [] {
    SignalFunctionTable t("answer function");
    add_common_signal_functions(t);
    return t;
  }();
  return table;
}

const FeatureMapTable& feature_map_types() {
  static const FeatureMapTable table = [] {
    FeatureMapTable t("feature map");
    ParamSpec variables = typed_param("variables", ParamSpec::Type::records,
                                      "the tiled signals, each with its range (default: the range the environment declares)", false);
    variables.fields = {signal_param("signal", "the signal"), number_param("min", "lower end of the range"),
                        number_param("max", "upper end of the range"),
                        bounded(integer_param("resolution", "tiles across the range", 8), 1, std::nullopt),
                        boolean_param("wrap", "periodic variable (angles)", false)};
    t.add({"tile_coder",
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
           build_tile_coder});
    ParamSpec signals = typed_param("signals", ParamSpec::Type::signals, "the signals used as feature values", true);
    t.add({"dense", "signals used directly as feature values", {signals, boolean_param("bias", "append a constant 1", false)},
           [](const Params& p, const SignalLookup& lookup, std::size_t n) -> std::shared_ptr<const FeatureMap> {
             DenseFeaturesConfig c;
             for (const auto& s : p.names("signals")) c.inputs.push_back(lookup(s));
             c.input_count = static_cast<Index>(n);
             c.bias = p.boolean("bias");
             return std::make_shared<DenseFeatureMap>(std::move(c));
           }});
    t.add({"one_hot", "tabular features: the (integer) signal selects one of `size` features",
           {signal_param("signal", "the state index"),
            bounded(required(integer_param("size", "number of features")), 1, std::nullopt)},
           [](const Params& p, const SignalLookup& lookup, std::size_t) -> std::shared_ptr<const FeatureMap> {
             return std::make_shared<OneHotFeatureMap>(lookup(p.text("signal")), static_cast<Index>(p.integer("size")));
           }});
    ParamSpec values = typed_param("values", ParamSpec::Type::numbers, "the rows, flattened row after row", true);
    t.add({"table", "explicit feature rows selected by a state-index signal (e.g. Baird's features)",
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
           }});
    return t;
  }();
  return table;
}

}  // namespace horde
