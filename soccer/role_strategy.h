// Role assignment behind one interface: each agent, from its own beliefs, asks its team's
// strategy which role to take. Baselines: the paper's hand-tuned priorities, static roles by
// uniform number, SCRAM; an external strategy lets a learner (or a test) choose.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>

#include "soccer/formation.h"
#include "soccer/limits.h"
#include "soccer/roles.h"
#include "soccer/scram.h"

namespace horde::soccer {

// The fixed role priorities of the hand-tuned assignment: with m supporters the first m
// roles are filled [A].
inline constexpr std::array<Role, kChoosableRoles> kRolePriority = {
    Role::kST, Role::kBM, Role::kFL, Role::kFR, Role::kWM, Role::kBL,
    Role::kBR, Role::kEX1M, Role::kWL, Role::kWR, Role::kEX1L, Role::kEX1R};

// Everything one agent uses to choose its role (team frame, its own beliefs).
struct RoleContext {
  int self = 0;                     // team slot (uniform number - 1) of the deciding agent
  int team_size = 1;                // players in the team
  int striker = -1;                 // slot the agent believes is the striker
  bool has_goalie = false;          // slot 0 is a goalie and takes no field role
  std::array<Vec2, kMaxTeamSize> positions{};  // believed positions by slot (own = self-localised)
  const RoleTargets* targets = nullptr;        // the agent's targets for every role
  int cycle = 0;                    // current cycle
  Role previous = Role::kST;        // the role the agent held before this decision
};

// The slots that take field roles (not the goalie, not the striker), in slot order; returns the count.
int supporter_slots(const RoleContext& ctx, int* slots);

// A role assignment strategy. One instance per team; called once per agent per decision.
class RoleStrategy {
 public:
  // Strategies are owned through the base class.
  virtual ~RoleStrategy() = default;
  // The role (one of kChoosable) the deciding agent takes.
  virtual Role choose(const RoleContext& ctx) = 0;
  // Short name, as used by the match program ("hand_tuned", "static", "scram", "external").
  virtual std::string_view name() const = 0;
};

// Paper baseline: roles in priority order, each taken by the nearest agent still free.
class HandTunedRoles final : public RoleStrategy {
 public:
  // RoleStrategy.
  Role choose(const RoleContext& ctx) override;
  std::string_view name() const override { return "hand_tuned"; }
};

// Static baseline: uniform number k (field player) always holds priority role k - 2.
class StaticRoles final : public RoleStrategy {
 public:
  // RoleStrategy.
  Role choose(const RoleContext& ctx) override;
  std::string_view name() const override { return "static"; }
};

// SCRAM baseline: the supporters are mapped to the first m priority roles' targets,
// minimal maximum distance first, then minimal sum of squared distances.
class ScramRoles final : public RoleStrategy {
 public:
  // RoleStrategy.
  Role choose(const RoleContext& ctx) override;
  std::string_view name() const override { return "scram"; }

 private:
  // Preallocated tables, reused at every decision.
  ScramSolver solver_;
};

// Roles set from outside (a learning agent, a test): choose() returns what set_role() gave
// for that slot, or the fallback strategy's choice before the first set_role().
class ExternalRoles final : public RoleStrategy {
 public:
  // Starts with no role set.
  ExternalRoles();
  // RoleStrategy.
  Role choose(const RoleContext& ctx) override;
  std::string_view name() const override { return "external"; }
  // The role slot k takes at its next decision (must be one of kChoosable).
  void set_role(int slot, Role role);
  // Forgets every role set (back to the fallback).
  void clear();

 private:
  // Roles set per slot, whether set, and the strategy used before.
  std::array<Role, kMaxTeamSize> roles_{};
  std::array<bool, kMaxTeamSize> set_{};
  HandTunedRoles fallback_;
};

// A strategy by name ("hand_tuned", "static", "scram", "external"); throws std::invalid_argument.
std::unique_ptr<RoleStrategy> make_role_strategy(std::string_view name);

}  // namespace horde::soccer
