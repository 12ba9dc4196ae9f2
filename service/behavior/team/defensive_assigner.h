// DefensiveAssigner: which opponent each of our field players marks while
// they have the ball, and where the marker stands.
//
// The interface assigns from the world and our formation homes; the
// default ProximityAssigner takes the opponents in danger order (closest to
// our goal first) and gives each the nearest still-free field player
// (home-to-opponent distance, gated by max_assign_dist), never the ball
// chaser or the goalie -- the "Proximity" baseline of the OMAM notes
// (algorithms.md §4); OMAM plugs in behind the same interface. The mark
// spot is `mark_dist` from the opponent toward our goal. Immutable;
// thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_TEAM_DEFENSIVE_ASSIGNER_H_
#define SS2D_SERVICE_BEHAVIOR_TEAM_DEFENSIVE_ASSIGNER_H_

#include <array>
#include <optional>

#include "service/geom/vector2d.h"
#include "service/params/server_param.h"
#include "service/world/world_state.h"

namespace ss2d {

// homes[unum] for unum 1..11 (index 0 unused).
using TeamHomes = std::array<Vector2D, 12>;

struct MarkAssignment {
  // Index into WorldState::opponents per unum (1..11), -1 = none.
  std::array<int, 12> opponent{};
  // Where the marker stands.
  std::array<Vector2D, 12> spot{};
};

class DefensiveAssigner {
 public:
  virtual ~DefensiveAssigner() = default;
  // `chaser_unum`: our player going for the ball (excluded; 0 = none).
  virtual MarkAssignment Assign(const WorldState& w, const TeamHomes& homes, int chaser_unum,
                                const ServerParam& sp) const = 0;
};

struct ProximityAssignerOptions {
  // Opponents farther up than this from our goal line are not marked
  // (metres of x from our goal line: 60 = up to 7.5 m past halfway).
  double max_mark_x_from_goal = 55.0;
  // A player is not sent farther than this from its home (metres).
  double max_assign_dist = 15.0;
  // Goal-side distance from the opponent (metres).
  double mark_dist = 1.8;
  // Unums that never mark (forwards stay up; 0 entries ignored).
  std::array<int, 3> free_unums = {9, 10, 11};
};

class ProximityAssigner : public DefensiveAssigner {
 public:
  explicit ProximityAssigner(const ProximityAssignerOptions& options = {}) : options_(options) {}
  MarkAssignment Assign(const WorldState& w, const TeamHomes& homes, int chaser_unum,
                        const ServerParam& sp) const override;

 private:
  ProximityAssignerOptions options_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_TEAM_DEFENSIVE_ASSIGNER_H_
