#include "client-agent/coach/fatigue_tracker.h"

#include <algorithm>
#include <utility>

namespace ss2d::agent {

FatigueTracker::FatigueTracker(std::vector<PlayerType> types, const ServerParam& sp,
                               double noise_power)
    : types_(std::move(types)), sp_(sp), noise_power_(noise_power) {}

void FatigueTracker::StartPlayer(int unum, int type_id) {
  if (unum < 1 || unum > 11) return;
  Track& t = tracks_[static_cast<size_t>(unum)];
  t.type_id = type_id;
  t.spent = 0.0;
  t.last_time = -1;
}

void FatigueTracker::Observe(int time, int unum, const Vector2D& vel, bool moved_by_rules) {
  if (unum < 1 || unum > 11) return;
  Track& t = tracks_[static_cast<size_t>(unum)];
  const int half = sp_.half_time_cycles > 0 ? std::max(0, time - 1) / sp_.half_time_cycles : 0;
  if (half != t.half) {
    // rcssserver gives every player his stamina_capacity again at half time.
    t.half = half;
    t.spent = 0.0;
  }
  const bool next = t.last_time >= 0 && time == t.last_time + 1;
  if (next && !moved_by_rules && t.type_id >= 0 && static_cast<size_t>(t.type_id) < types_.size()) {
    const PlayerType& type = types_[static_cast<size_t>(t.type_id)];
    const double rate = type.dash_power_rate * type.effort_max;
    if (type.player_decay > 0.0 && rate > 0.0) {
      const Vector2D accel = vel / type.player_decay - t.last_vel;
      const double power = std::min(accel.Length() / rate, sp_.max_dash_power);
      if (power >= noise_power_) t.spent += power;
    }
  }
  t.last_time = time;
  t.last_vel = vel;
}

double FatigueTracker::Spent(int unum) const {
  if (unum < 1 || unum > 11) return 0.0;
  return tracks_[static_cast<size_t>(unum)].spent;
}

}  // namespace ss2d::agent
