// One seed -> a bit-identical game: the hash of the state of every cycle of a whole game.
#include <gtest/gtest.h>

#include "soccer/game.h"
#include "soccer/team.h"

namespace horde::soccer {
namespace {

std::uint64_t trace(std::uint64_t seed, std::uint64_t game_index, const char* left, const char* right, int size,
                    int cycles = 30000) {
  SimParams p;
  p.clock.game_cycles = cycles;
  GameOptions o;
  o.team_size = size;
  o.seed = seed;
  o.game_index = game_index;
  o.hash_trace = true;
  Game game(p, team_preset(left), team_preset(right), o);
  game.play();
  EXPECT_EQ(game.state().cycle, cycles);
  return game.trace_hash();
}

TEST(Determinism, SameSeedSameTraceOfAWholeGame) {
  const std::uint64_t a = trace(42, 0, "hand_tuned", "marker", 3);
  const std::uint64_t b = trace(42, 0, "hand_tuned", "marker", 3);
  EXPECT_EQ(a, b);
  // A different seed or game index is a different game.
  EXPECT_NE(a, trace(43, 0, "hand_tuned", "marker", 3, 3000));
  EXPECT_NE(trace(42, 0, "hand_tuned", "marker", 3, 3000), trace(42, 1, "hand_tuned", "marker", 3, 3000));
}

TEST(Determinism, EveryTeamAndSizeIsReproducible) {
  for (const char* team : {"swarm", "dribbler", "scram_team", "static", "scram"}) {
    for (int size : {1, 2, 11}) {
      EXPECT_EQ(trace(5, 3, "hand_tuned", team, size, 1500), trace(5, 3, "hand_tuned", team, size, 1500))
          << team << " " << size;
    }
  }
}

}  // namespace
}  // namespace horde::soccer
