// The schema language on its own: types, ranges, choices, records, defaults, key order,
// dictionaries, keyed lists, typed maps, references.
#include "dsl/schema.h"

#include <gtest/gtest.h>

#include "dsl/canonical_yaml.h"
#include "dsl/type_registry.h"
#include "dsl/yaml_loader.h"

namespace horde {
namespace {

// Loads `text`, validates it against `schema`; returns the report and leaves the tree in *out.
std::string check(const std::string& text, const Schema& schema, Spec* out = nullptr,
                  std::map<std::string, NameScope> scopes = {}) {
  Diagnostics diagnostics;
  Spec spec = *load_yaml_text(text, "s.yaml", diagnostics);
  ValidationContext context{diagnostics, std::move(scopes)};
  validate(spec, schema, KeyPath(), context);
  if (out) *out = spec;
  return diagnostics.report();
}

TEST(Schema, DescribesWhatItExpects) {
  EXPECT_EQ(Schema::number().in_range(0, 1).expected(), "a number in [0, 1]");
  EXPECT_EQ(Schema::number().above(0).expected(), "a number > 0");
  EXPECT_EQ(Schema::integer().at_least(1).expected(), "an integer >= 1");
  EXPECT_EQ(Schema::number().above(0).at_most(1).expected(), "a number in (0, 1]");
  EXPECT_EQ(Schema::number().in_range(0.5, 2.25).expected(), "a number in [0.5, 2.25]");
  EXPECT_EQ(Schema::string().one_of({"a", "b"}).expected(), "one of: a, b");
  EXPECT_EQ(Schema::string().refers_to("signal").expected(), "the name of a declared signal");
}

TEST(Schema, RecordFillsDefaultsOrdersKeysAndNormalisesNumbers) {
  const Schema schema = Schema::record({
      required("name", Schema::string()),
      defaulted("rate", Schema::number().above(0), Spec::real(0.5)),
      optional("count", Schema::integer()),
      defaulted("inner", Schema::record({defaulted("flag", Schema::boolean(), Spec::boolean(true))}), Spec::map()),
  });
  Spec spec;
  EXPECT_EQ(check("count: 3.0\nname: x\n", schema, &spec), "");
  EXPECT_EQ(print_flow(spec), "{name: x, rate: 0.5, count: 3, inner: {flag: true}}");
  EXPECT_TRUE(spec.find("count")->is_int());
  EXPECT_EQ(spec.find("rate")->location().str(), "default");
  EXPECT_EQ(check("name: x\nrate: 2\n", schema, &spec), "");
  EXPECT_TRUE(spec.find("rate")->is_real());  // an integer where a real is expected becomes a real
}

TEST(Schema, ReportsEveryProblemOfARecord) {
  const Schema schema = Schema::record({
      required("name", Schema::string()),
      defaulted("rate", Schema::number().above(0), Spec::real(0.5)),
      defaulted("kind", Schema::string().one_of({"accumulating", "replacing"}), Spec::string("accumulating")),
      optional("count", Schema::integer().at_least(1)),
  });
  EXPECT_EQ(check("rate: 0\nkind: acumulating\ncount: 2.5\nnmae: x\n", schema),
            "s.yaml:1:7: error: rate: 0 is out of range: expected a number > 0\n"
            "s.yaml:2:7: error: kind: 'acumulating' is not one of: accumulating, replacing\n"
            "  note: did you mean 'accumulating'?\n"
            "s.yaml:3:8: error: count: expected an integer, got a number (2.5)\n"
            "s.yaml:1:1: error: missing required key 'name'\n"
            "s.yaml:4:1: error: nmae: unknown key 'nmae'\n"
            "  note: did you mean 'name'?\n"
            "5 errors\n");
  EXPECT_EQ(check("zzz: 1\nname: x\n", schema),
            "s.yaml:1:1: error: zzz: unknown key 'zzz'\n"
            "  note: expected one of: name, rate, kind, count\n"
            "1 error\n");
  EXPECT_EQ(check("[1]\n", schema), "s.yaml:1:1: error: expected a map, got a list\n1 error\n");
}

TEST(Schema, KeyedListsUseNamesInPathsAndRejectDuplicates) {
  const Schema schema =
      Schema::list(Schema::record({required("name", Schema::string()), optional("x", Schema::number())}))
          .keyed_by("name", "demon");
  EXPECT_EQ(check("- {name: a, x: no}\n- {name: b}\n- {name: a, x: 1}\n- {name: '7'}\n- {name: 'a[1]'}\n- {x: 2}\n",
                  schema),
            "s.yaml:3:10: error: [2].name: duplicate demon name 'a'\n"
            "  note: first declared at s.yaml:1:10\n"
            "s.yaml:4:10: error: [3].name: demon name '7' must not be a number (it would read as a list index)\n"
            "s.yaml:5:10: error: [4].name: demon name 'a[1]' must not contain '[' or ']'\n"
            "s.yaml:1:16: error: a.x: expected a number, got a string ('no')\n"
            "s.yaml:6:3: error: [5]: missing required key 'name'\n"
            "5 errors\n");
}

TEST(Schema, KeyedNamesThatWouldBreakCsvRecordsAreRefused) {
  // Demon names become CSV fields (metrics.csv, episodes.csv columns): no comma, quote, line break or bad UTF-8.
  const Schema schema = Schema::list(Schema::record({required("name", Schema::string())})).keyed_by("name", "demon");
  EXPECT_EQ(check("- {name: 'a,b'}\n- {name: 'say \"hi\"'}\n- {name: \"x\\ny\"}\n- {name: caf\xe9}\n- {name: caf\xc3\xa9}\n",
                  schema),
            "s.yaml:1:10: error: [0].name: demon name 'a,b' must not contain a comma, a double quote or a line break "
            "(it would break the CSV records)\n"
            "s.yaml:2:10: error: [1].name: demon name 'say \"hi\"' must not contain a comma, a double quote or a line "
            "break (it would break the CSV records)\n"
            "s.yaml:3:10: error: [2].name: demon name 'x\ny' must not contain a comma, a double quote or a line break "
            "(it would break the CSV records)\n"
            "s.yaml:4:10: error: [3].name: demon name is not valid UTF-8 (it would break the CSV records)\n"
            "4 errors\n");
}

TEST(Schema, TypedMapsTakeTheirParametersFromTheRegistry) {
  SchemaRegistry registry;
  registry.add("tile_coder", {defaulted("tilings", Schema::integer().at_least(1), Spec::integer(8))});
  registry.add("dense", {});
  const Schema schema = Schema::dictionary(Schema::typed(&registry, "feature"));
  Spec spec;
  EXPECT_EQ(check("a: {tilings: 4, type: tile_coder}\nb: {type: dense}\n", schema, &spec), "");
  EXPECT_EQ(print_flow(spec), "{a: {type: tile_coder, tilings: 4}, b: {type: dense}}");
  EXPECT_EQ(check("a: {type: tile_codr}\nb: {type: dense, tilings: 3}\nc: {tilings: 3}\nd: {type: hashing}\n", schema),
            "s.yaml:1:11: error: a.type: unknown feature type 'tile_codr'\n"
            "  note: did you mean 'tile_coder'?\n"
            "s.yaml:2:18: error: b.tilings: unknown key 'tilings' for feature type 'dense'\n"
            "  note: expected one of: type\n"
            "s.yaml:3:4: error: c: missing required key 'type' (the feature type)\n"
            "s.yaml:4:11: error: d.type: unknown feature type 'hashing'\n"
            "  note: known feature types: tile_coder, dense\n"
            "4 errors\n");
  // Without a registry every type and parameter is accepted as written.
  EXPECT_EQ(check("a: {z: 1, type: anything, y: 2}\n", Schema::dictionary(Schema::typed(nullptr, "feature")), &spec), "");
  EXPECT_EQ(print_flow(spec), "{a: {type: anything, z: 1, \"y\": 2}}");  // y would be a YAML 1.1 boolean
}

TEST(Schema, ReferencesAreCheckedAgainstClosedScopes) {
  const Schema schema = Schema::list(Schema::string().refers_to("signal"));
  std::map<std::string, NameScope> closed{{"signal", NameScope{{"ball.x", "ball.y"}, true}}};
  EXPECT_EQ(check("[ball.x, bal.y, speed]\n", schema, nullptr, closed),
            "s.yaml:1:10: error: [1]: unknown signal 'bal.y'\n"
            "  note: did you mean 'ball.y'?\n"
            "s.yaml:1:17: error: [2]: unknown signal 'speed'\n"
            "  note: declared signals: ball.x, ball.y\n"
            "2 errors\n");
  std::map<std::string, NameScope> open{{"signal", NameScope{{"ball.x"}, false}}};
  EXPECT_EQ(check("[speed]\n", schema, nullptr, open), "");
}

TEST(Schema, ThenChecksRunOnlyOnStructurallyValidValues) {
  int calls = 0;
  const Schema schema = Schema::integer().then([&calls](Spec&, const KeyPath&, ValidationContext&) { ++calls; });
  check("3\n", schema);
  check("x\n", schema);
  EXPECT_EQ(calls, 1);
}

}  // namespace
}  // namespace horde
