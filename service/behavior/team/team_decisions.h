// TeamDecisions: where the players of one team share a decision taken once
// per cycle for the whole team, so every player follows the same one.
//
// The only shared decision so far is the defensive marking assignment
// (TeamMarking). Without sharing, every player computes the assignment
// from its own world model; under perception those models differ, so two
// players may pick the same opponent and leave another free. With a
// TeamDecisions attached (Strategy::SetTeam) and the strategy's
// `shared_marking` on, the first player of the team that needs the
// assignment in a cycle computes it from its own world and publishes it;
// the team's other players reuse it in that cycle. Only the assignment is
// shared (who marks whom and where each marker stands), never a player's
// perceived world.
//
// Implemented by serving::TeamState (one per (match, team) of the brain).
// An assigner that computes elsewhere (e.g. a later OMAM MarkingAssigner on
// its own thread) publishes through PublishMarking; players read through
// Marking or FindMarking. Implementations are thread-safe: the sessions of
// one team decide concurrently.
#ifndef SS2D_SERVICE_BEHAVIOR_TEAM_TEAM_DECISIONS_H_
#define SS2D_SERVICE_BEHAVIOR_TEAM_TEAM_DECISIONS_H_

#include <array>
#include <memory>
#include <tuple>

#include "absl/functional/function_ref.h"
#include "service/behavior/team/defensive_assigner.h"
#include "service/geom/vector2d.h"
#include "service/world/world_state.h"

namespace ss2d {

// The server's clock of one cycle: the time and, during stoppages, the
// cycles it has stood still (WorldState::cycle, stopped_cycles).
struct TeamCycle {
  int cycle = 0;
  int stopped = 0;

  static TeamCycle Of(const WorldState& w) { return {w.cycle, w.stopped_cycles}; }
  friend bool operator==(const TeamCycle& a, const TeamCycle& b) {
    return a.cycle == b.cycle && a.stopped == b.stopped;
  }
  friend bool operator!=(const TeamCycle& a, const TeamCycle& b) { return !(a == b); }
  friend bool operator<(const TeamCycle& a, const TeamCycle& b) {
    return std::tie(a.cycle, a.stopped) < std::tie(b.cycle, b.stopped);
  }
};

// One cycle's marking assignment for the whole team, in terms every
// player's world can use: MarkAssignment's opponent indices belong to the
// world they were computed from, so they become the opponent's unum here,
// and the spots are in our frame (the same for every player of the team).
struct TeamMarking {
  TeamCycle cycle;
  // The player whose world it was computed from (0: published by someone
  // else than a player, e.g. a team-level assigner).
  int decided_by = 0;
  // Per unum 1..11 (index 0 unused): the player stands at spot[unum]
  // (marking an opponent or covering a zone).
  std::array<bool, 12> assigned{};
  // It covers a zone (no opponent).
  std::array<bool, 12> zone{};
  // The marked opponent's unum as the decider saw it (0: unknown or none).
  std::array<int, 12> opponent_unum{};
  std::array<Vector2D, 12> spot{};

  // `marks` computed from `w` by player `decided_by` in `cycle`.
  static TeamMarking From(const MarkAssignment& marks, const WorldState& w, TeamCycle cycle,
                          int decided_by);
};

class TeamDecisions {
 public:
  using MarkingPtr = std::shared_ptr<const TeamMarking>;

  virtual ~TeamDecisions() = default;

  // The team's marking for `cycle`, never null. When one is published for
  // that cycle it is returned (reused). Otherwise `compute` runs exactly
  // once, in the first caller, and its result is published for the cycle
  // (its `cycle` field is set to `cycle`); callers for the same cycle that
  // arrive meanwhile wait for it and get the same object. `compute` must
  // not call back into this object.
  virtual MarkingPtr Marking(const TeamCycle& cycle, absl::FunctionRef<TeamMarking()> compute) = 0;

  // Publishes `marking` for marking.cycle unless one is published (or
  // being computed) for that cycle already: first come, first served.
  // Returns the marking in force for the cycle (waits for one being
  // computed).
  virtual MarkingPtr PublishMarking(TeamMarking marking) = 0;

  // The marking published for `cycle`, or null (also while one is being
  // computed: never waits).
  virtual MarkingPtr FindMarking(const TeamCycle& cycle) const = 0;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_TEAM_TEAM_DECISIONS_H_
