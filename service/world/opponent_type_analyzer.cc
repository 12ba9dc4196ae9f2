#include "service/world/opponent_type_analyzer.h"

#include <cmath>
#include <utility>

namespace ss2d {

OpponentTypeAnalyzer::OpponentTypeAnalyzer(std::vector<PlayerType> types,
                                           const OpponentTypeAnalyzerOptions& options)
    : types_(std::move(types)), options_(options) {
  if (types_.size() > 64) types_.resize(64);
  for (Track& t : tracks_) t.votes.assign(types_.size(), 0);
}

void OpponentTypeAnalyzer::Observe(int time, int unum, const Vector2D& pos, const Vector2D& vel,
                                   bool moved_by_rules) {
  if (unum < 1 || unum > 11) return;
  Track& t = tracks_[static_cast<size_t>(unum)];
  if (t.usable && !moved_by_rules && time == t.time + 1) {
    const double moved = pos.Dist(t.pos);
    if (moved >= options_.min_move) {
      const double decay = vel.Length() / moved;
      int closest = -1;
      double closest_diff = options_.tolerance;
      for (size_t i = 0; i < types_.size(); ++i) {
        const double diff = std::fabs(decay - types_[i].player_decay);
        if (diff <= closest_diff) {
          closest_diff = diff;
          closest = static_cast<int>(i);
        }
      }
      if (closest >= 0) ++t.votes[static_cast<size_t>(closest)];
    }
  }
  t.time = time;
  t.pos = pos;
  t.usable = !moved_by_rules;
}

void OpponentTypeAnalyzer::Forget(int unum) {
  if (unum < 1 || unum > 11) return;
  Track& t = tracks_[static_cast<size_t>(unum)];
  t.usable = false;
  t.votes.assign(types_.size(), 0);
}

int OpponentTypeAnalyzer::votes(int unum, int type) const {
  if (unum < 1 || unum > 11 || type < 0 || static_cast<size_t>(type) >= types_.size()) return 0;
  return tracks_[static_cast<size_t>(unum)].votes[static_cast<size_t>(type)];
}

int OpponentTypeAnalyzer::Best(int unum, const std::array<bool, 64>& taken,
                               int* second_votes) const {
  const Track& t = tracks_[static_cast<size_t>(unum)];
  int best = -1;
  int best_votes = 0;
  int second = 0;
  for (size_t i = 0; i < types_.size(); ++i) {
    if (taken[i]) continue;
    const int v = t.votes[i];
    if (v > best_votes) {
      second = best_votes;
      best_votes = v;
      best = static_cast<int>(i);
    } else if (v > second) {
      second = v;
    }
  }
  *second_votes = second;
  if (best < 0 || best_votes < options_.min_votes) return -1;
  if (best_votes < options_.dominance * second) return -1;
  return best;
}

std::array<int, 12> OpponentTypeAnalyzer::Types() const {
  std::array<int, 12> result;
  result.fill(-1);
  std::array<bool, 64> taken{};
  // Rounds: fix the clearest players first, then let the others choose
  // among the types left (pt_max 1), until nothing changes.
  for (int round = 0; round < 11; ++round) {
    int pick_unum = -1;
    int pick_type = -1;
    double pick_margin = -1.0;
    for (int unum = 1; unum <= 11; ++unum) {
      if (result[static_cast<size_t>(unum)] >= 0) continue;
      int second = 0;
      const int type = Best(unum, taken, &second);
      if (type < 0) continue;
      const double margin = tracks_[static_cast<size_t>(unum)].votes[static_cast<size_t>(type)] -
                            options_.dominance * second;
      if (margin > pick_margin) {
        pick_margin = margin;
        pick_unum = unum;
        pick_type = type;
      }
    }
    if (pick_unum < 0) break;
    result[static_cast<size_t>(pick_unum)] = pick_type;
    taken[static_cast<size_t>(pick_type)] = true;
  }
  return result;
}

}  // namespace ss2d
