// Each answer function of answers/ builds what its doc says, from plain Params: the feature
// maps φ and the behaviours π_b.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "answers/answer_functions.h"
#include "tests/registries/sample_signals.h"

namespace horde {
namespace {

using testing::sample_lookup;

const std::vector<double> state = testing::sample_state();

SparseVector encode(const FeatureMap& map) {
  SparseVector phi(map.max_active());
  map.encode(state, phi);
  return phi;
}

TEST(FeatureMaps, RegisteredInOrder) {
  EXPECT_EQ(feature_map_types().names(), (std::vector<std::string>{"tile_coder", "dense", "one_hot", "table"}));
}

TEST(FeatureMaps, TileCoderEachVariableOnItsOwnByDefault) {
  Params v1, v2, p;
  for (auto* v : {&v1, &v2}) {
    v->set("min", 0.0);
    v->set("max", 10.0);
    v->set("resolution", std::int64_t{8});
    v->set("wrap", false);
  }
  v1.set("signal", std::string("x"));
  v2.set("signal", std::string("y"));
  p.set("variables", std::vector<Params>{v1, v2});
  p.set("tilings", std::int64_t{16});
  p.set("memory", std::int64_t{1000001});
  p.set("bias", true);
  p.set("joint", false);
  p.set("count_collisions", false);
  auto map = feature_map_types().at("tile_coder").build(p, sample_lookup, 3);
  EXPECT_EQ(map->max_active(), 2u * 16 + 1);
  EXPECT_EQ(map->memory(), 1000001u);
  EXPECT_EQ(encode(*map).size(), 33u);
  p.set("joint", true);
  EXPECT_EQ(feature_map_types().at("tile_coder").build(p, sample_lookup, 3)->max_active(), 17u);
  p.set("variables", std::vector<Params>{});
  EXPECT_THROW(feature_map_types().at("tile_coder").build(p, sample_lookup, 3), std::invalid_argument);
}

TEST(FeatureMaps, DenseUsesTheSignalsAsValuesAndAppendsTheBias) {
  Params p;
  p.set("signals", std::vector<std::string>{"y", "x"});
  p.set("bias", true);
  const SparseVector phi = encode(*feature_map_types().at("dense").build(p, sample_lookup, 3));
  ASSERT_EQ(phi.size(), 3u);
  EXPECT_EQ(phi.index(0), 0u);
  EXPECT_DOUBLE_EQ(phi.value(0), -3.0);
  EXPECT_EQ(phi.index(1), 1u);
  EXPECT_DOUBLE_EQ(phi.value(1), 2.0);
  EXPECT_EQ(phi.index(2), 2u);
  EXPECT_DOUBLE_EQ(phi.value(2), 1.0);
}

TEST(FeatureMaps, OneHotSelectsTheFeatureOfTheStateIndex) {
  Params p;
  p.set("signal", std::string("x"));
  p.set("size", std::int64_t{3});
  auto map = feature_map_types().at("one_hot").build(p, sample_lookup, 3);
  const SparseVector phi = encode(*map);
  ASSERT_EQ(phi.size(), 1u);
  EXPECT_EQ(phi.index(0), 2u);
  EXPECT_DOUBLE_EQ(phi.value(0), 1.0);
  EXPECT_EQ(map->memory(), 3u);
  p.set("signal", std::string("y"));
  EXPECT_THROW(encode(*feature_map_types().at("one_hot").build(p, sample_lookup, 3)), std::domain_error);
}

TEST(FeatureMaps, TableSelectsRowsAndRejectsRaggedValues) {
  Params p;
  p.set("signal", std::string("flag"));
  p.set("width", std::int64_t{3});
  p.set("values", std::vector<double>{1, 0, 2, 0, 5, 0});
  const SparseVector phi = encode(*feature_map_types().at("table").build(p, sample_lookup, 3));  // flag = 1: the second row
  ASSERT_EQ(phi.size(), 1u);
  EXPECT_EQ(phi.index(0), 1u);
  EXPECT_DOUBLE_EQ(phi.value(0), 5.0);
  p.set("values", std::vector<double>{1, 0});
  try {
    feature_map_types().at("table").build(p, sample_lookup, 3);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "values: 2 numbers do not make whole rows of width 3");
  }
}

TEST(BehaviourPolicies, EachFillsItsKindAndParameters) {
  PolicyDecl d = uniform_policy().build(Params());
  EXPECT_EQ(d.kind, PolicyKind::uniform);

  Params fixed;
  fixed.set("distribution", std::vector<double>{0.25, 0.75});
  d = fixed_policy().build(fixed);
  EXPECT_EQ(d.kind, PolicyKind::fixed);
  EXPECT_EQ(d.distribution, (std::vector<double>{0.25, 0.75}));

  Params explore;
  explore.set("demon", std::string("control"));
  explore.set("epsilon", 0.2);
  d = epsilon_greedy_policy().build(explore);
  EXPECT_EQ(d.kind, PolicyKind::epsilon_greedy);
  EXPECT_EQ(d.demon, "control");
  EXPECT_DOUBLE_EQ(d.epsilon, 0.2);

  Params perturbed;
  perturbed.set("demon", std::string("actor"));
  perturbed.set("probability", 0.1);
  perturbed.set("beta", 0.3);
  perturbed.set("temperature", 2.0);
  d = perturbed_gibbs_policy().build(perturbed);
  EXPECT_EQ(d.kind, PolicyKind::perturbed_gibbs);
  EXPECT_DOUBLE_EQ(d.probability, 0.1);
  EXPECT_DOUBLE_EQ(d.beta, 0.3);
  EXPECT_DOUBLE_EQ(d.temperature, 2.0);
  EXPECT_EQ(uniform_policy().type, "uniform");
  EXPECT_EQ(fixed_policy().type, "fixed");
  EXPECT_EQ(epsilon_greedy_policy().type, "epsilon_greedy");
  EXPECT_EQ(perturbed_gibbs_policy().type, "perturbed_gibbs");
}

}  // namespace
}  // namespace horde
