// The role-assignment environment: decisions every 100 cycles, reward pieces, goals terminal,
// the striker's pseudo-termination, and the game loop's external roles.
#include <gtest/gtest.h>
#include <set>
#include <map>

#include "soccer/role_environment.h"

namespace horde::soccer {
namespace {

// n players a side against `opponent`, every teammate and opponent among the state variables.
RoleEnvironmentConfig sides_of(int n, const char* opponent = "marker") {
  RoleEnvironmentConfig c;
  c.team_size = n;
  c.opponent = opponent;
  c.variables = {1, n, n};
  return c;
}

TEST(RoleEnvironment, DecisionsEveryHundredCyclesWithThePapersRewardPieces) {
  SimParams p;
  p.clock.game_cycles = 3000;
  RoleEnvironment env(p, sides_of(5));
  int decision_points = 0, actions = 0, closed = 0, pseudo = 0, terminal = 0;
  int last_cycle = -1;
  while (env.advance()) {
    const int cycle = env.game().state().cycle;
    bool any_terminal = false;
    for (const AgentStep& a : env.agents()) {
      EXPECT_GE(a.slot, 1);  // the goalie never learns
      EXPECT_LT(a.slot, 5);
      EXPECT_EQ(a.variable_count, 28);
      if (a.has_previous) {
        ++closed;
        // r = dx - 0.01 per cycle - 5 if crowded; intervals are at most 100 cycles.
        EXPECT_NEAR(a.reward, a.pieces.ball_dx - 0.01 * a.pieces.cycles - (a.pieces.crowded ? 5 : 0), 1e-12);
        EXPECT_LE(a.pieces.cycles, 100);
        EXPECT_GT(a.pieces.cycles, 0);
        pseudo += a.pseudo_terminal;
        if (a.terminal) {
          ++terminal;
          any_terminal = true;
          EXPECT_EQ(std::abs(a.z), 100);
        } else {
          EXPECT_EQ(a.z, 0);
        }
      }
      if (a.must_act) {
        env.act(a.slot, (a.slot * 3 + cycle / 100) % kChoosableRoles);
        ++actions;
      }
    }
    if (!any_terminal) {
      EXPECT_EQ(cycle % 100, 0);
      EXPECT_GT(cycle, last_cycle);
      last_cycle = cycle;
      ++decision_points;
    }
  }
  EXPECT_EQ(decision_points, 30);
  EXPECT_GT(actions, 30 * 2);   // most of the 4 field players decide every time
  EXPECT_LT(actions, 30 * 4);   // ... but not the striker(s)
  EXPECT_GT(pseudo, 0);         // somebody became striker
  EXPECT_GT(closed, actions - 8);
  EXPECT_TRUE(env.game().over());
  (void)terminal;
}

TEST(RoleEnvironment, ChosenRolesAreTakenAndBadActionsRejected) {
  SimParams p;
  p.clock.game_cycles = 400;
  RoleEnvironment env(p, sides_of(3));
  ASSERT_TRUE(env.advance());
  ASSERT_FALSE(env.agents().empty());
  for (const AgentStep& a : env.agents())
    if (a.must_act) env.act(a.slot, action_of(Role::kEX1R));
  ASSERT_TRUE(env.advance());  // next decision point at cycle 100
  EXPECT_EQ(env.game().state().cycle, 100);
  bool seen = false;
  for (int k = 1; k < 3; ++k) {
    const Role r = env.game().control(player_index(Side::kLeft, k)).role;
    EXPECT_TRUE(r == Role::kEX1R || r == Role::kSK) << role_name(r);
    seen |= r == Role::kEX1R;
  }
  EXPECT_TRUE(seen);
  EXPECT_THROW(env.act(1, 12), std::invalid_argument);
  EXPECT_THROW(env.act(0, 1), std::invalid_argument);
}

TEST(RoleEnvironment, AGoalClosesEveryOpenDecisionAsTerminal) {
  SimParams p;
  p.clock.game_cycles = 30000;
  RoleEnvironment env(p, sides_of(3, "swarm"));
  bool goal_seen = false;
  while (!goal_seen && env.advance()) {
    for (const AgentStep& a : env.agents()) {
      if (a.terminal) {
        goal_seen = true;
        EXPECT_FALSE(a.must_act);
        EXPECT_TRUE(a.has_previous);
        const auto& score = env.game().referee().score;
        EXPECT_EQ(a.z, score[0] + score[1] == 1 && score[0] == 1 ? 100 : a.z);
        EXPECT_EQ(std::abs(a.z), 100);
      }
      if (a.must_act) env.act(a.slot, 4);
    }
  }
  EXPECT_TRUE(goal_seen);
}


// The hand-tuned advice (AgentStep::hand_tuned_action, the `hand_tuned_role` signal): at 5v5 the
// three supporters are told the first three priority roles, ST, BM and FL, one each, whenever
// their beliefs agree on the striker (with no striker known, four agents share the first four);
// an agent that follows it takes that role.
TEST(RoleEnvironment, HandTunedAdviceFillsThePriorityRoles) {
  SimParams p;
  p.clock.game_cycles = 6000;
  p.perception.mode = PerceptionMode::kFullState;  // one shared belief: the advice cannot clash
  RoleEnvironment env(p, sides_of(5));
  const std::set<int> first_three = {action_of(Role::kST), action_of(Role::kBM), action_of(Role::kFL)};
  std::set<int> first_four = first_three;
  first_four.insert(action_of(Role::kFR));
  int points = 0, three_distinct = 0, followed = 0, checked = 0;
  std::map<int, int> told;  // slot -> advised action at the last decision point
  while (env.advance()) {
    if (env.game().state().cycle % 100 != 0) continue;  // a goal's stop
    for (const auto& [slot, action] : told) {
      const Role r = env.game().control(player_index(Side::kLeft, slot)).role;
      if (r == Role::kSK) continue;  // became the striker meanwhile
      ++checked;
      followed += r == kChoosable[action];
    }
    told.clear();
    std::set<int> advised;
    for (const AgentStep& a : env.agents()) {
      if (!a.must_act) continue;
      EXPECT_GE(a.hand_tuned_action, 0);
      EXPECT_LT(a.hand_tuned_action, kChoosableRoles);
      EXPECT_TRUE(first_four.count(a.hand_tuned_action)) << role_name(kChoosable[a.hand_tuned_action]);
      advised.insert(a.hand_tuned_action);
      told[a.slot] = a.hand_tuned_action;
      env.act(a.slot, a.hand_tuned_action);
    }
    ++points;
    three_distinct += told.size() == 3 && advised == first_three;
  }
  EXPECT_EQ(points, 60);
  EXPECT_GT(three_distinct, 45) << "of " << points;  // the striker is agreed on almost always
  EXPECT_GT(checked, 100);
  EXPECT_EQ(followed, checked);
}

// With decide_on_striker_exit, an agent that stops being the striker is asked at once (a stop off
// the 100-cycle grid holding only such agents) and holds the role it is given from that cycle;
// without it, every stop but a goal's is on the grid.
TEST(RoleEnvironment, DecideOnStrikerExitAsksTheLeavingStrikerAtOnce) {
  SimParams p;
  p.clock.game_cycles = 6000;
  RoleEnvironmentConfig c = sides_of(5);
  for (const bool on : {false, true}) {
    c.decide_on_striker_exit = on;
    RoleEnvironment env(p, c);
    int off_grid = 0, goals = 0;
    while (env.advance()) {
      const int cycle = env.game().state().cycle;
      bool goal = false;
      for (const AgentStep& a : env.agents()) goal = goal || a.terminal;
      goals += goal;
      if (cycle % 100 != 0 && !goal) {
        ++off_grid;
        ASSERT_FALSE(env.agents().empty());
        for (const AgentStep& a : env.agents()) {
          EXPECT_TRUE(a.must_act);
          EXPECT_FALSE(a.pseudo_terminal);
          const int g = player_index(Side::kLeft, a.slot);
          EXPECT_NE(env.game().control(g).role, Role::kSK) << "slot " << a.slot << " at cycle " << cycle;
          const int action = (a.hand_tuned_action + 5) % kChoosableRoles;  // not what it held: the change shows
          env.act(a.slot, action);
          EXPECT_EQ(env.game().control(g).field_role, kChoosable[action]);
        }
      } else {
        for (const AgentStep& a : env.agents())
          if (a.must_act) env.act(a.slot, a.hand_tuned_action);
      }
    }
    if (on) {
      EXPECT_GT(off_grid, 10);  // strikers change many times in two minutes
    } else {
      EXPECT_EQ(off_grid, 0);
    }
  }
}

}  // namespace
}  // namespace horde::soccer
