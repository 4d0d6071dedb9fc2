#include "core/features/action_features.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "core/check.h"
#include "core/features/tile_coder.h"

namespace horde {
namespace {

SparseVector features(std::initializer_list<std::pair<Index, Real>> entries) {
  SparseVector v(entries.size());
  for (auto [i, x] : entries) v.push(i, x);
  return v;
}

std::vector<std::pair<Index, Real>> entries(const SparseVector& v) {
  std::vector<std::pair<Index, Real>> out;
  for (std::size_t k = 0; k < v.size(); ++k) out.emplace_back(v.index(k), v.value(k));
  return out;
}

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(StateActionIndex, IsIOfATimesAPlusA) {
  EXPECT_EQ(state_action_index(0, 0, 12), 0u);
  EXPECT_EQ(state_action_index(5, 3, 12), 63u);
  EXPECT_EQ(state_action_index(83333, 11, 12), 999999u + 8u);
  // The A weights of one state feature are contiguous.
  for (Index a = 0; a < 12; ++a) EXPECT_EQ(state_action_index(7, a, 12), 84u + a);
}

TEST(StateMemoryFor, RoundsUpSoThePaperMemoryFits) {
  EXPECT_EQ(state_memory_for(1000001, 12), 83334u);
  EXPECT_EQ(state_memory_for(1000001, 12) * 12, 1000008u);
  EXPECT_EQ(state_memory_for(24, 12), 2u);
  EXPECT_EQ(state_memory_for(25, 12), 3u);
  EXPECT_EQ(state_memory_for(5, 1), 5u);
}

TEST(ActionFeatures, ReportsItsSizes) {
  const ActionFeatures f(83334, 12);
  EXPECT_EQ(f.actions(), 12u);
  EXPECT_EQ(f.state_memory(), 83334u);
  EXPECT_EQ(f.memory(), 1000008u);
}

TEST(ActionFeatures, EncodesOneActionKeepingOrderAndValues) {
  const ActionFeatures f(10, 3);
  const SparseVector state = features({{2, 1}, {9, 1}, {0, 0.5}});
  SparseVector out(3);
  f.encode(state, 1, out);
  EXPECT_EQ(entries(out), (std::vector<std::pair<Index, Real>>{{7, 1}, {28, 1}, {1, 0.5}}));
  f.encode(state, 2, out);  // overwrites
  EXPECT_EQ(entries(out), (std::vector<std::pair<Index, Real>>{{8, 1}, {29, 1}, {2, 0.5}}));
}

TEST(ActionFeatures, EncodesAllActions) {
  const ActionFeatures f(10, 3);
  const SparseVector state = features({{2, 1}, {9, 0.25}});
  std::vector<SparseVector> out(3, SparseVector(2));
  f.encode_all(state, out);
  EXPECT_EQ(entries(out[0]), (std::vector<std::pair<Index, Real>>{{6, 1}, {27, 0.25}}));
  EXPECT_EQ(entries(out[1]), (std::vector<std::pair<Index, Real>>{{7, 1}, {28, 0.25}}));
  EXPECT_EQ(entries(out[2]), (std::vector<std::pair<Index, Real>>{{8, 1}, {29, 0.25}}));
}

TEST(ActionFeatures, PaperLayoutGivesEveryActionItsOwnTilesAndBias) {
  const Index actions = 12;
  TileCoderConfig config;
  config.input_count = 1;
  config.memory = state_memory_for(1000001, actions);
  config.groups = {{.variables = {{.input = 0, .min = 0, .max = 1, .resolution = 16}}, .tilings = 16}};
  const TileCoder coder(config);
  const ActionFeatures f(coder.memory(), actions);
  SparseVector state = coder.make_output();
  coder.encode(std::vector<double>{0.4}, state);
  std::vector<SparseVector> out(actions, SparseVector(coder.active_count()));
  f.encode_all(state, out);
  for (Index a = 0; a < actions; ++a) {
    ASSERT_EQ(out[a].size(), 17u);
    for (std::size_t k = 0; k < 17; ++k) {
      EXPECT_EQ(out[a].index(k), state.index(k) * actions + a);
      EXPECT_LT(out[a].index(k), f.memory());
    }
    EXPECT_EQ(out[a].index(16), (coder.bias_index()) * actions + a);  // one bias per action
  }
}

TEST(ActionFeatures, RejectsBadParameters) {
  EXPECT_EQ(message_of([] { ActionFeatures(10, 0); }), "ActionFeatures: actions = 0: expected an integer >= 1");
  EXPECT_EQ(message_of([] { ActionFeatures(0, 12); }), "ActionFeatures: state_memory = 0: expected an integer >= 1");
  EXPECT_EQ(message_of([] { ActionFeatures(1u << 30, 4); }),
            "ActionFeatures: state_memory * actions = 4294967296: expected a state-action memory below 2^32 (Index is "
            "32 bits)");
  EXPECT_THROW(ActionFeatures(10, 0), InvalidParameter);
  EXPECT_NO_THROW(ActionFeatures((1u << 30) - 1, 4));
}

TEST(ActionFeatures, RejectsBadCalls) {
  const ActionFeatures f(10, 3);
  const SparseVector state = features({{2, 1}, {10, 1}});
  SparseVector out(2);
  EXPECT_EQ(message_of([&] { f.encode(features({{2, 1}}), 3, out); }),
            "ActionFeatures::encode: action 3 is not below actions = 3");
  EXPECT_EQ(message_of([&] { f.encode(state, 0, out); }),
            "ActionFeatures: state feature index 10 is not below state_memory = 10");
  SparseVector small(1);
  EXPECT_EQ(message_of([&] { f.encode(features({{1, 1}, {2, 1}}), 0, small); }),
            "ActionFeatures::encode: output capacity 1 is below the 2 state features");
  std::vector<SparseVector> two(2, SparseVector(2));
  EXPECT_EQ(message_of([&] { f.encode_all(features({{1, 1}}), two); }),
            "ActionFeatures::encode_all: 2 output vectors given, expected actions = 3");
  std::vector<SparseVector> three(3, SparseVector(1));
  EXPECT_EQ(message_of([&] { f.encode_all(features({{1, 1}, {2, 1}}), three); }),
            "ActionFeatures::encode_all: output capacity 1 is below the 2 state features");
  EXPECT_THROW(f.encode(state, 0, out), std::out_of_range);
}

}  // namespace
}  // namespace horde
