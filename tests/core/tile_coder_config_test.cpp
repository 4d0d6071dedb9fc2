#include "core/features/tile_coder_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/check.h"
#include "core/features/tile_coder.h"

namespace horde {
namespace {

// Two inputs, two groups of 16 tilings (one variable each), bias: valid as it stands.
TileCoderConfig valid() {
  TileCoderConfig config;
  config.input_count = 2;
  config.memory = 1000001;
  config.groups = {{.variables = {{.input = 0, .min = -1, .max = 1, .resolution = 8}}, .tilings = 16},
                   {.variables = {{.input = 1, .min = 0, .max = 3, .resolution = 4}}, .tilings = 16}};
  return config;
}

// The message of the InvalidParameter that constructing a TileCoder from `config` throws.
std::string error_of(const TileCoderConfig& config) {
  try {
    TileCoder coder(config);
  } catch (const InvalidParameter& e) {
    return e.what();
  }
  return "no error";
}

TEST(TileCoderConfig, AValidConfigPasses) {
  EXPECT_NO_THROW(validate(valid()));
  EXPECT_EQ(active_count(valid()), 33u);
  TileCoderConfig no_bias = valid();
  no_bias.bias = false;
  EXPECT_EQ(active_count(no_bias), 32u);
}

TEST(TileCoderConfig, RejectsZeroTilings) {
  TileCoderConfig config = valid();
  config.groups[1].tilings = 0;
  EXPECT_EQ(error_of(config), "TileCoder: groups[1].tilings = 0: expected an integer >= 1");
}

TEST(TileCoderConfig, RejectsTilingsThatAreNotAPowerOfTwo) {
  TileCoderConfig config = valid();
  config.groups[0].tilings = 12;
  EXPECT_EQ(error_of(config),
            "TileCoder: groups[0].tilings = 12: expected a power of two (1, 2, 4, 8, 16, ..., 65536) so that the "
            "tilings' odd displacements are all distinct");
  config.groups[0].tilings = 131072;  // a power of two, but beyond the key's 16 bits
  EXPECT_EQ(error_of(config),
            "TileCoder: groups[0].tilings = 131072: expected a power of two (1, 2, 4, 8, 16, ..., 65536) so that the "
            "tilings' odd displacements are all distinct");
}

TEST(TileCoderConfig, RejectsZeroOrTooSmallMemory) {
  TileCoderConfig config = valid();
  config.memory = 0;
  EXPECT_EQ(error_of(config), "TileCoder: memory = 0: expected at least 33 = active features (32 tiles + 1 bias)");
  config.memory = 32;
  EXPECT_EQ(error_of(config), "TileCoder: memory = 32: expected at least 33 = active features (32 tiles + 1 bias)");
  config.bias = false;
  config.memory = 31;
  EXPECT_EQ(error_of(config), "TileCoder: memory = 31: expected at least 32 = active features (32 tiles)");
  config.memory = 32;
  EXPECT_EQ(error_of(config), "no error");
}

TEST(TileCoderConfig, RejectsZeroOrHugeResolution) {
  TileCoderConfig config = valid();
  config.groups[1].variables[0].resolution = 0;
  EXPECT_EQ(error_of(config),
            "TileCoder: groups[1].variables[0].resolution = 0: expected an integer in [1, 16777216] (tiles across "
            "[min, max])");
  config.groups[1].variables[0].resolution = 16777217;
  EXPECT_EQ(error_of(config),
            "TileCoder: groups[1].variables[0].resolution = 16777217: expected an integer in [1, 16777216] (tiles "
            "across [min, max])");
}

TEST(TileCoderConfig, RejectsMaxNotAboveMin) {
  TileCoderConfig config = valid();
  config.groups[0].variables[0].min = 1;
  config.groups[0].variables[0].max = 1;
  EXPECT_EQ(error_of(config), "TileCoder: groups[0].variables[0].max = 1: expected a value > min = 1");
  config.groups[0].variables[0].max = -0.5;
  EXPECT_EQ(error_of(config), "TileCoder: groups[0].variables[0].max = -0.5: expected a value > min = 1");
}

TEST(TileCoderConfig, RejectsNonFiniteBounds) {
  TileCoderConfig config = valid();
  config.groups[0].variables[0].min = std::nan("");
  EXPECT_EQ(error_of(config), "TileCoder: groups[0].variables[0].min = nan: expected a finite value");
  config.groups[0].variables[0].min = 0;
  config.groups[0].variables[0].max = INFINITY;
  EXPECT_EQ(error_of(config), "TileCoder: groups[0].variables[0].max = inf: expected a finite value");
  config.groups[0].variables[0].min = -1.7e308;
  config.groups[0].variables[0].max = 1.7e308;
  EXPECT_EQ(error_of(config), "TileCoder: groups[0].variables[0].max - min = inf: expected a finite width");
}

TEST(TileCoderConfig, RejectsAVariableIndexOutOfRange) {
  TileCoderConfig config = valid();
  config.groups[1].variables[0].input = 2;
  EXPECT_EQ(error_of(config), "TileCoder: groups[1].variables[0].input = 2: expected an index < input_count = 2");
}

TEST(TileCoderConfig, RejectsMissingGroupsVariablesOrInputs) {
  TileCoderConfig config = valid();
  config.groups.clear();
  EXPECT_EQ(error_of(config), "TileCoder: groups.size() = 0: expected at least one tiling group");
  config = valid();
  config.groups[1].variables.clear();
  EXPECT_EQ(error_of(config), "TileCoder: groups[1].variables.size() = 0: expected at least one variable");
  config = valid();
  config.input_count = 0;
  EXPECT_EQ(error_of(config), "TileCoder: input_count = 0: expected an integer >= 1 (length of the input array)");
}

TEST(TileCoderConfig, RejectsTooManyJointVariables) {
  TileCoderConfig config = valid();
  config.groups[0].variables.assign(33, config.groups[0].variables[0]);
  EXPECT_EQ(error_of(config), "TileCoder: groups[0].variables.size() = 33: expected at most 32 variables tiled jointly");
}

TEST(TileCoderConfig, ValidateThrowsTheSameAsTheConstructor) {
  TileCoderConfig config = valid();
  config.groups[0].tilings = 3;
  EXPECT_THROW(validate(config), InvalidParameter);
  EXPECT_THROW(validate(config), std::invalid_argument);  // InvalidParameter is a std::invalid_argument
}

}  // namespace
}  // namespace horde
