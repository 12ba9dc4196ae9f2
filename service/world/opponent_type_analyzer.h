// OpponentTypeAnalyzer: which heterogeneous type each opponent plays, from
// the online coach's exact, noise-free global view (see_global).
//
// rcssserver moves a player by its velocity and then decays it:
// pos(t) = pos(t-1) + v and vel(t) = v * player_decay, whatever it dashed
// and whatever the movement noise was. So |vel(t)| / |pos(t) - pos(t-1)| is
// the type's player_decay, exactly up to the printed precision, in every
// cycle the player moved (>= min_move) and nothing else moved it
// (collisions, the referee). Each such cycle votes for the type whose
// decay is closest to it, within `tolerance` (the printed values give the
// ratio to about 1e-4; two types of a match can be closer than that, and
// then neither wins). A player's type is the one with at
// least `min_votes` votes and `dominance` times the runner-up's votes (the
// rare collision gives a stray vote). Types a team fields once (pt_max 1):
// a type already identified for one opponent loses the votes of the others.
// A substitution (change_player_type UNUM) forgets that player's votes.
// Not thread-safe; one per coach.
#ifndef SS2D_SERVICE_WORLD_OPPONENT_TYPE_ANALYZER_H_
#define SS2D_SERVICE_WORLD_OPPONENT_TYPE_ANALYZER_H_

#include <array>
#include <vector>

#include "service/geom/vector2d.h"
#include "service/params/player_type.h"

namespace ss2d {

struct OpponentTypeAnalyzerOptions {
  double min_move = 0.15;    // metres moved in the cycle
  double tolerance = 0.001;  // |observed - type decay|
  int min_votes = 3;
  double dominance = 2.0;
};

class OpponentTypeAnalyzer {
 public:
  // types[i] describes type id i.
  explicit OpponentTypeAnalyzer(std::vector<PlayerType> types,
                                const OpponentTypeAnalyzerOptions& options = {});

  // One observed player (unum 1..11) at `time`. Consecutive calls for the
  // same unum at time and time + 1 make an observation; `moved_by_rules`
  // (not play_on, or a referee move) makes the pair unusable.
  void Observe(int time, int unum, const Vector2D& pos, const Vector2D& vel, bool moved_by_rules);
  void Forget(int unum);

  // The type of unum 1..11 (index unum), -1 while unknown.
  std::array<int, 12> Types() const;
  int votes(int unum, int type) const;

 private:
  struct Track {
    int time = -1;
    Vector2D pos;
    bool usable = false;
    std::vector<int> votes;
  };
  int Best(int unum, const std::array<bool, 64>& taken, int* second_votes) const;

  std::vector<PlayerType> types_;
  OpponentTypeAnalyzerOptions options_;
  std::array<Track, 12> tracks_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_OPPONENT_TYPE_ANALYZER_H_
