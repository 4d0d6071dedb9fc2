#include "apps/horde/sweep_file.h"

#include <algorithm>
#include <filesystem>

#include "apps/horde/load_horde.h"
#include "apps/horde/multirun.h"
#include "apps/horde/whole_number.h"
#include "dsl/canonical_yaml.h"
#include "dsl/yaml_loader.h"

namespace horde {
namespace {

const std::vector<std::string> kKeys = {"base", "overrides", "variants", "parameters", "expand", "seeds", "metrics", "baseline"};

// Reads one sweep file's sections into a plan, reporting what is wrong where it is written.
class SweepReader {
 public:
  SweepReader(const Spec& root, const std::string& path, Diagnostics& diagnostics)
      : root_(root), path_(path), diagnostics_(diagnostics) {}

  // The plan, or nullopt when anything was wrong (all reported).
  std::optional<SweepPlan> read() {
    if (!root_.is_map()) {
      diagnostics_.error(root_.location(), "a sweep file is a map (base:, variants:, parameters:, seeds:, metrics:)");
      return std::nullopt;
    }
    for (const Spec::Entry& e : root_.entries()) {
      if (std::find(kKeys.begin(), kKeys.end(), e.key) == kKeys.end())
        diagnostics_.error(e.key_location, KeyPath().key(e.key), "unknown key").suggest(e.key, kKeys);
    }
    plan_.name = config_name(path_);
    read_base();
    if (const Spec* list = root_.find("overrides")) plan_.common = overrides(*list, KeyPath().key("overrides"));
    read_variants();
    read_parameters();
    read_seeds();
    read_metrics();
    read_baseline();
    check_base();
    if (diagnostics_.has_errors()) return std::nullopt;
    return plan_;
  }

 private:
  // base: the config path, made relative to the working folder.
  void read_base() {
    if (const Spec* base = root_.find("base")) {
      if (auto text = base->get_string(KeyPath().key("base"), diagnostics_)) plan_.base = relative_to_file(*text);
    }
  }

  // Without base:, every variant names its own config and there are no parameters.
  void check_base() {
    if (root_.find("base") || diagnostics_.has_errors()) return;
    const bool own = !plan_.variants.empty() && root_.find("parameters") == nullptr &&
                     std::all_of(plan_.variants.begin(), plan_.variants.end(), [](const SweepVariant& v) { return !v.config.empty(); });
    if (!own)
      diagnostics_.error(root_.location(), KeyPath().key("base"),
                         "missing: the base config's path, relative to this file (only a sweep whose every variant "
                         "names its own config: can do without)");
  }

  // A list of override strings.
  std::vector<PlannedOverride> overrides(const Spec& list, const KeyPath& path) {
    std::vector<PlannedOverride> out;
    if (list.is_null()) return out;
    const Spec::List* items = list.get_list(path, diagnostics_);
    if (!items) return out;
    for (std::size_t k = 0; k < items->size(); ++k) {
      if (auto text = (*items)[k].get_string(path.index(k), diagnostics_)) out.push_back({*text, (*items)[k].location()});
    }
    return out;
  }

  // variants: name -> overrides.
  void read_variants() {
    const Spec* variants = root_.find("variants");
    if (!variants) return;
    const Spec::Map* entries = variants->get_map(KeyPath().key("variants"), diagnostics_);
    if (!entries) return;
    for (const Spec::Entry& e : *entries) plan_.variants.push_back(variant(e));
  }

  // One variant: a list of overrides, or {config: PATH, overrides: [...]} to start from a
  // config of its own instead of the base.
  SweepVariant variant(const Spec::Entry& e) {
    const KeyPath path = KeyPath().key("variants").key(e.key);
    SweepVariant v{e.key, {}, e.key_location, ""};
    if (!e.value.is_map()) {
      v.overrides = overrides(e.value, path);
      return v;
    }
    static const std::vector<std::string> keys = {"config", "overrides"};
    for (const Spec::Entry& k : e.value.entries()) {
      if (std::find(keys.begin(), keys.end(), k.key) == keys.end())
        diagnostics_.error(k.key_location, path.key(k.key), "unknown key (a variant is a list of overrides or {config:, overrides:})")
            .suggest(k.key, keys);
    }
    if (const Spec* list = e.value.find("overrides")) v.overrides = overrides(*list, path.key("overrides"));
    const Spec* config = e.value.find("config");
    if (!config) {
      diagnostics_.error(e.value.location(), path.key("config"), "missing: the variant's config path, relative to this file");
    } else if (auto text = config->get_string(path.key("config"), diagnostics_)) {
      v.config = relative_to_file(*text);
    }
    return v;
  }

  // A path written in the sweep file, made usable from the working folder.
  std::string relative_to_file(const std::string& text) const {
    return (std::filesystem::path(path_).parent_path() / text).lexically_normal().string();
  }

  // The values of one parameter: a list, or a sweep text ('range(1,6)', 'a,b').
  std::optional<SweepAxis> axis(const Spec::Entry& e, std::vector<SourceLocation>& where) {
    const KeyPath path = KeyPath().key("parameters").key(e.key);
    SweepAxis axis{e.key, {}};
    if (e.value.is_list() && !e.value.items().empty()) {
      for (const Spec& item : e.value.items()) {
        axis.values.push_back(print_flow(item));
        where.push_back(item.location());
      }
      return axis;
    }
    std::string error;
    const auto values = e.value.is_string() ? sweep_values(e.value.as_string(), &error) : std::nullopt;
    if (!values || !error.empty()) {
      diagnostics_.error(e.value.location(), path,
                         error.empty() ? "expected a non-empty list of values (or 'range(a,b)', 'a,b,c'), got " +
                                             e.value.describe()
                                       : error);
      return std::nullopt;
    }
    axis.values = *values;
    where.assign(where.size() + values->size(), e.value.location());
    return axis;
  }

  // parameters: one variant per grid or zip combination.
  void read_parameters() {
    const Spec* parameters = root_.find("parameters");
    const Expansion expansion = read_expansion();
    if (!parameters) return;
    const Spec::Map* entries = parameters->get_map(KeyPath().key("parameters"), diagnostics_);
    if (!entries) return;
    std::vector<SweepAxis> axes;
    std::vector<std::vector<SourceLocation>> where;
    for (const Spec::Entry& e : *entries) {
      std::vector<SourceLocation> at;
      if (auto a = axis(e, at)) {
        axes.push_back(std::move(*a));
        where.push_back(std::move(at));
      }
    }
    if (axes.empty()) return;
    if (expansion == Expansion::zip && !zip_lengths_match(axes, *parameters)) return;
    std::vector<std::size_t> position(axes.size(), 0);
    for (const auto& combination : expand_axes(axes, expansion)) {
      SweepVariant combined{combination_name(axes, combination), {}, parameters->location(), ""};
      for (std::size_t a = 0; a < combination.size(); ++a) {
        const std::size_t value = value_index(axes[a], combination[a]);
        combined.overrides.push_back({combination[a], where[a][value]});
      }
      plan_.variants.push_back(std::move(combined));
    }
  }

  // The position of `override_text`'s value among the axis's values.
  static std::size_t value_index(const SweepAxis& axis, const std::string& override_text) {
    const std::string value = override_text.substr(axis.key.size() + 1);
    for (std::size_t k = 0; k < axis.values.size(); ++k)
      if (axis.values[k] == value) return k;
    return 0;
  }

  // Zip needs lists of one length; false (reported) otherwise.
  bool zip_lengths_match(const std::vector<SweepAxis>& axes, const Spec& parameters) {
    for (const SweepAxis& a : axes) {
      if (a.values.size() == axes[0].values.size()) continue;
      diagnostics_.error(parameters.location(), KeyPath().key("parameters"),
                         "expand: zip needs lists of equal lengths, but " + axes[0].key + " has " +
                             std::to_string(axes[0].values.size()) + " values and " + a.key + " has " +
                             std::to_string(a.values.size()));
      return false;
    }
    return true;
  }

  // expand: grid (the default) or zip.
  Expansion read_expansion() {
    const Spec* expand = root_.find("expand");
    if (!expand) return Expansion::grid;
    const auto text = expand->get_string(KeyPath().key("expand"), diagnostics_);
    if (text == "zip") return Expansion::zip;
    if (text && *text != "grid")
      diagnostics_.error(expand->location(), KeyPath().key("expand"), "expected grid or zip, got '" + *text + "'");
    return Expansion::grid;
  }

  // seeds: a list of integers or a sweep text; never empty.
  void read_seeds() {
    const Spec* seeds = root_.find("seeds");
    const KeyPath path = KeyPath().key("seeds");
    const std::size_t errors_before = diagnostics_.error_count();
    if (!seeds) {
      diagnostics_.error(root_.location(), path, "missing: the seeds of every variant ([1, 2, 3] or 'range(1,6)')");
      return;
    }
    if (seeds->is_string()) {
      std::string error;
      const auto values = sweep_values(seeds->as_string(), &error);
      if (!error.empty()) diagnostics_.error(seeds->location(), path, error);
      for (const std::string& v : values ? *values : std::vector<std::string>{seeds->as_string()})
        add_seed(Spec::string(v, seeds->location()), v, path);
    } else if (const Spec::List* items = seeds->get_list(path, diagnostics_)) {
      for (std::size_t k = 0; k < items->size(); ++k) add_seed((*items)[k], print_flow((*items)[k]), path.index(k));
    }
    if (plan_.seeds.empty() && diagnostics_.error_count() == errors_before) diagnostics_.error(seeds->location(), path, "the seed list is empty");
  }

  // One seed: an integer >= 0.
  void add_seed(const Spec& item, const std::string& text, const KeyPath& path) {
    const std::optional<long long> seed = whole_number(text);
    if (!seed || *seed < 0)
      diagnostics_.error(item.location(), path, "expected an integer seed >= 0, got " + item.describe());
    else
      plan_.seeds.push_back(static_cast<std::uint64_t>(*seed));
  }

  // metrics: summary.json path -> lower or higher.
  void read_metrics() {
    const Spec* metrics = root_.find("metrics");
    if (!metrics) return;
    const Spec::Map* entries = metrics->get_map(KeyPath().key("metrics"), diagnostics_);
    if (!entries) return;
    for (const Spec::Entry& e : *entries) {
      const auto way = e.value.get_string(KeyPath().key("metrics").key(e.key), diagnostics_);
      if (way && *way != "lower" && *way != "higher")
        diagnostics_.error(e.value.location(), KeyPath().key("metrics").key(e.key),
                           "expected lower or higher (which way is better), got '" + *way + "'");
      plan_.metrics.push_back({e.key, way == "higher"});
    }
  }

  // baseline: a variant name (default: the first variant).
  void read_baseline() {
    if (plan_.variants.empty() && !diagnostics_.has_errors())
      diagnostics_.error(root_.location(), "no variants: give variants: or parameters:");
    if (const Spec* baseline = root_.find("baseline")) {
      if (auto name = baseline->get_string(KeyPath().key("baseline"), diagnostics_)) plan_.baseline = *name;
      baseline_where_ = baseline->location();
    } else if (!plan_.variants.empty()) {
      plan_.baseline = plan_.variants.front().name;
    }
    bool found = plan_.baseline.empty();
    for (const auto& v : plan_.variants) found = found || v.name == plan_.baseline;
    if (!found) diagnostics_.error(baseline_where_, KeyPath().key("baseline"), "no variant is named '" + plan_.baseline + "'");
  }

  const Spec& root_;
  const std::string& path_;
  Diagnostics& diagnostics_;
  SweepPlan plan_;
  SourceLocation baseline_where_;
};

}  // namespace

std::optional<SweepPlan> load_sweep_file(const std::string& path, Diagnostics& diagnostics) {
  std::optional<Spec> root = load_yaml_file(path, diagnostics);
  if (!root || diagnostics.has_errors()) return std::nullopt;
  return SweepReader(*root, path, diagnostics).read();
}

bool is_sweep_file(const std::string& path) {
  Diagnostics ignored;
  std::optional<Spec> root = load_yaml_file(path, ignored);
  return root && root->is_map() && (root->find("base") != nullptr || root->find("variants") != nullptr);
}

}  // namespace horde
