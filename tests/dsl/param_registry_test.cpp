// The bridge from core's type tables (ParamSpec) to schema fields.
#include "dsl/param_registry.h"

#include <gtest/gtest.h>

#include "dsl/canonical_yaml.h"
#include "dsl/yaml_loader.h"

namespace horde {
namespace {

// ParamSpecs written out in full (the test does not depend on core's shorthands).
ParamSpec param(std::string name, ParamSpec::Type type, bool required = false,
                std::optional<ParamValue> fallback = std::nullopt) {
  ParamSpec spec;
  spec.name = std::move(name);
  spec.type = type;
  spec.doc = "doc of " + spec.name;
  spec.required = required;
  spec.fallback = std::move(fallback);
  return spec;
}

TypeTable<int> sample_table() {
  TypeTable<int> table("feature map");
  ParamSpec tilings = param("tilings", ParamSpec::Type::integer, false, std::int64_t{16});
  tilings.min = 1;
  ParamSpec rate = param("rate", ParamSpec::Type::number, true);
  rate.min = 0;
  rate.min_exclusive = true;
  rate.max = 1;
  ParamSpec kind = param("kind", ParamSpec::Type::text, false, std::string("hashed"));
  kind.choices = {"hashed", "dense"};
  ParamSpec variables = param("variables", ParamSpec::Type::records);
  variables.fields = {param("signal", ParamSpec::Type::signal, true),
                      param("width", ParamSpec::Type::number, false, 1.0)};
  table.add({"tile_coder", "hashed tile coding",
             {tilings, rate, kind, param("inputs", ParamSpec::Type::signals), variables,
              param("bias", ParamSpec::Type::boolean, false, true), param("scale", ParamSpec::Type::numbers)},
             0});
  return table;
}

TEST(ParamRegistry, ConvertsEveryParameterKindWithItsBoundsAndDefaults) {
  const TableRegistry<int> registry(sample_table());
  EXPECT_EQ(registry.names(), std::vector<std::string>{"tile_coder"});
  EXPECT_EQ(registry.describe("tile_coder"), "hashed tile coding");
  EXPECT_EQ(registry.parameters("nope"), nullptr);
  const std::vector<Field>& fields = *registry.parameters("tile_coder");
  ASSERT_EQ(fields.size(), 7u);
  EXPECT_EQ(fields[0].schema.expected(), "an integer >= 1");
  EXPECT_EQ(fields[0].presence, Field::Presence::defaulted);
  EXPECT_EQ(print_flow(fields[0].default_value), "16");
  EXPECT_EQ(fields[1].schema.expected(), "a number in (0, 1]");
  EXPECT_EQ(fields[1].presence, Field::Presence::required);
  EXPECT_EQ(fields[2].schema.expected(), "one of: hashed, dense");
  EXPECT_EQ(fields[3].schema.kind(), Schema::Kind::list);
  EXPECT_EQ(fields[3].schema.element().expected(), "the name of a declared signal");
  EXPECT_EQ(fields[3].presence, Field::Presence::optional);
  EXPECT_EQ(fields[4].schema.element().fields().size(), 2u);
  EXPECT_EQ(fields[6].doc, "doc of scale");
}

TEST(ParamRegistry, ValidatesConfigsLikeAnyRegistry) {
  const TableRegistry<int> registry(sample_table());
  Diagnostics diagnostics;
  Spec spec = *load_yaml_text("{type: tile_coder, rate: 1.5, kind: dens, variables: [{signal: ball.x}, {width: 2}]}",
                              "p.yaml", diagnostics);
  ValidationContext context{diagnostics, {{"signal", NameScope{{"ball.x"}, true}}}};
  validate(spec, Schema::typed(&registry, "feature"), KeyPath().key("f"), context);
  EXPECT_EQ(diagnostics.report(),
            "p.yaml:1:26: error: f.rate: 1.5 is out of range: expected a number in (0, 1]\n"
            "p.yaml:1:37: error: f.kind: 'dens' is not one of: hashed, dense\n"
            "  note: did you mean 'dense'?\n"
            "p.yaml:1:73: error: f.variables[1]: missing required key 'signal'\n"
            "3 errors\n");
  Diagnostics clean;
  Spec good = *load_yaml_text("{type: tile_coder, rate: 0.5, variables: [{signal: ball.x}]}", "p.yaml", clean);
  ValidationContext good_context{clean, {{"signal", NameScope{{"ball.x"}, true}}}};
  validate(good, Schema::typed(&registry, "feature"), KeyPath(), good_context);
  EXPECT_FALSE(clean.has_errors()) << clean.report();
  EXPECT_EQ(print_flow(good),
            "{type: tile_coder, tilings: 16, rate: 0.5, kind: hashed, variables: [{signal: ball.x, width: 1.0}], "
            "bias: true}");
}

}  // namespace
}  // namespace horde
