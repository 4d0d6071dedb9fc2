#include "apps/horde/sweep_plan.h"

#include <cctype>
#include <set>

#include "apps/horde/load_horde.h"
#include "apps/horde/multirun.h"
#include "apps/horde/whole_number.h"

namespace horde {

std::string folder_safe(const std::string& name) {
  std::string out = name;
  for (char& ch : out) {
    const bool plain = std::isalnum(static_cast<unsigned char>(ch)) || std::string("._=,+-").find(ch) != std::string::npos;
    if (!plain) ch = '_';
  }
  return out.empty() || out == "." || out == ".." ? "_" + out : out;
}

const std::string& variant_config(const SweepPlan& plan, const SweepVariant& variant) {
  return variant.config.empty() ? plan.base : variant.config;
}

std::vector<SweepCell> plan_cells(const SweepPlan& plan) {
  std::vector<SweepCell> cells;
  for (const SweepVariant& variant : plan.variants) {
    for (const std::uint64_t seed : plan.seeds) {
      SweepCell cell;
      cell.index = cells.size();
      cell.variant = variant.name;
      cell.seed = seed;
      for (const auto& o : plan.common) cell.overrides.push_back(o.text);
      for (const auto& o : variant.overrides) cell.overrides.push_back(o.text);
      cell.overrides.push_back("run.seed=" + std::to_string(seed));
      cell.folder = "cells/" + folder_safe(variant.name) + "/seed" + std::to_string(seed);
      cell.config = variant_config(plan, variant);
      cells.push_back(std::move(cell));
    }
  }
  return cells;
}

namespace {

bool is_seed_key(const std::string& key) { return key.substr(key.find_first_not_of('+')) == "run.seed"; }

// Seeds from override values; errors at `where`.
void add_seeds(const std::vector<std::string>& values, const SourceLocation& where, SweepPlan& plan,
               Diagnostics& diagnostics) {
  for (const std::string& v : values) {
    const std::optional<long long> seed = whole_number(v);
    if (!seed || *seed < 0) {
      diagnostics.error(where, KeyPath().key("run").key("seed"), "expected an integer seed >= 0, got '" + v + "'");
      continue;
    }
    plan.seeds.push_back(static_cast<std::uint64_t>(*seed));
  }
}

// The base config's own run.seed (0 when it does not load: validation reports why).
std::uint64_t base_seed(const std::string& base, const std::vector<PlannedOverride>& common) {
  std::vector<std::string> texts;
  for (const auto& o : common) texts.push_back(o.text);
  const LoadedHorde loaded = load_horde(base, texts, false);
  const Spec* seed = loaded.config.spec.at(KeyPath().key("run").key("seed"));
  return seed && seed->is_int() && seed->as_int() >= 0 ? static_cast<std::uint64_t>(seed->as_int()) : 0;
}

}  // namespace

std::optional<SweepPlan> plan_from_command_line(const std::string& base, const std::vector<std::string>& overrides,
                                                Diagnostics& diagnostics) {
  SweepPlan plan;
  plan.name = config_name(base);
  plan.base = base;
  std::vector<SweepAxis> axes;
  std::vector<SourceLocation> axis_where;
  bool seeds_given = false;
  const std::size_t errors_before = diagnostics.error_count();
  for (std::size_t k = 0; k < overrides.size(); ++k) {
    const SourceLocation where = SourceLocation::in_override(static_cast<int>(k) + 1, overrides[k]);
    const auto parts = split_override(overrides[k]);
    std::string error;
    const auto values = parts ? sweep_values(parts->second, &error) : std::nullopt;
    if (!error.empty()) diagnostics.error(where, error);
    if (parts && is_seed_key(parts->first)) {
      add_seeds(values ? *values : std::vector<std::string>{parts->second}, where, plan, diagnostics);
      seeds_given = true;
    } else if (values && error.empty()) {
      axes.push_back({parts->first, *values});
      axis_where.push_back(where);
    } else {
      plan.common.push_back({overrides[k], where});
    }
  }
  if (diagnostics.error_count() > errors_before) return std::nullopt;
  if (!seeds_given) plan.seeds.push_back(base_seed(base, plan.common));
  for (const auto& combination : expand_axes(axes, Expansion::grid)) {
    SweepVariant variant{axes.empty() ? "base" : combination_name(axes, combination), {}, axis_where.empty() ? SourceLocation{} : axis_where[0], ""};
    for (std::size_t a = 0; a < combination.size(); ++a) variant.overrides.push_back({combination[a], axis_where[a]});
    plan.variants.push_back(std::move(variant));
  }
  plan.baseline = plan.variants.front().name;
  return plan;
}

namespace {

// Loads one variant's config; its diagnostics, relocated to where each override was written.
Diagnostics check_variant(const SweepPlan& plan, const SweepVariant& variant) {
  std::vector<std::string> texts;
  std::vector<SourceLocation> where;
  for (const auto* list : {&plan.common, &variant.overrides}) {
    for (const auto& o : *list) {
      texts.push_back(o.text);
      where.push_back(o.where);
    }
  }
  if (!plan.seeds.empty()) texts.push_back("run.seed=" + std::to_string(plan.seeds.front()));
  LoadedHorde loaded = load_horde(variant_config(plan, variant), texts, true);
  for (Diagnostic& d : loaded.config.diagnostics.all()) {
    const int k = d.location.index;
    if (d.location.origin == Origin::override_text && k >= 1 && static_cast<std::size_t>(k) <= where.size())
      d.location = where[static_cast<std::size_t>(k) - 1];
  }
  return loaded.config.diagnostics;
}

}  // namespace

void validate_plan(const SweepPlan& plan, Diagnostics& diagnostics) {
  std::set<std::string> reported;  // the common overrides' errors once, not once per variant
  std::vector<const SweepVariant*> seen;
  for (const SweepVariant& variant : plan.variants) {
    for (const SweepVariant* other : seen) {
      if (other->name == variant.name || folder_safe(other->name) == folder_safe(variant.name))
        diagnostics.error(variant.where, "duplicate variant name '" + variant.name + "'")
            .note("first declared at " + other->where.str());
    }
    seen.push_back(&variant);
    const Diagnostics found = check_variant(plan, variant);
    for (const Diagnostic& d : found.all()) {
      if (reported.insert(d.str()).second) diagnostics.all().push_back(d);
    }
  }
  bool found = false;
  for (const SweepVariant& variant : plan.variants) found = found || variant.name == plan.baseline;
  if (!found) diagnostics.error(SourceLocation{}, "baseline '" + plan.baseline + "' names no variant");
}

}  // namespace horde
