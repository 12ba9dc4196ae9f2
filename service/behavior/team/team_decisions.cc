#include "service/behavior/team/team_decisions.h"

#include <cstddef>

namespace ss2d {

TeamMarking TeamMarking::From(const MarkAssignment& marks, const WorldState& w, TeamCycle cycle,
                              int decided_by) {
  TeamMarking out;
  out.cycle = cycle;
  out.decided_by = decided_by;
  for (size_t unum = 1; unum < out.assigned.size(); ++unum) {
    const int opponent = marks.opponent[unum];
    out.zone[unum] = marks.zone[unum];
    out.assigned[unum] = opponent >= 0 || marks.zone[unum];
    if (opponent >= 0 && static_cast<size_t>(opponent) < w.opponents.size()) {
      out.opponent_unum[unum] = w.opponents[static_cast<size_t>(opponent)].unum;
    }
    if (out.assigned[unum]) out.spot[unum] = marks.spot[unum];
  }
  return out;
}

}  // namespace ss2d
