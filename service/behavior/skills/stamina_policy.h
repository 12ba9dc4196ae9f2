// StaminaPolicy: how hard a player may dash, by its stamina and by how
// much the run matters.
//
// rcssserver lowers recovery (for the rest of the half) and effort while
// stamina <= recover_dec_thr * stamina_max (2400 of 8000); recovery never
// comes back. So no dash may take stamina below that threshold plus a
// reserve. Below `tired_share` of stamina_max a non-urgent run is limited
// to what recovers each cycle (recovery * stamina_inc_max, and no more than
// the half's remaining stamina_capacity), so stamina no longer falls; a
// player far from play recovers (walks) when not fresh. A run of several
// planned dashes (a dribble) shares what is above the floor among them.
// The half's stamina_capacity bounds what recovers: with use_empty_capacity
// a player whose capacity is used up spends what is left (see the option),
// and pace_factor spreads the capacity over the rest of the half.
// Pure functions of the inputs; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_SKILLS_STAMINA_POLICY_H_
#define SS2D_SERVICE_BEHAVIOR_SKILLS_STAMINA_POLICY_H_

#include "service/params/player_type.h"
#include "service/params/server_param.h"
#include "service/world/world_state.h"

namespace ss2d {

enum class RunUrgency {
  kCritical,  // chasing the ball, defending a dangerous attack
  kNormal,    // positioning near play
  kRecover,   // far from play: save stamina
};

struct StaminaOptions {
  // Stamina kept above recover_dec_thr * stamina_max (2400) by every dash;
  // 300 is a few cycles of sense/observation lag (our choice).
  double reserve = 300.0;
  // Share of stamina_max under which normal runs use only the recoverable
  // power (HB's role-based dash power is similar; the value is ours).
  double tired_share = 0.5;
  // Share under which a recovering player walks (HB: 0.6-0.7 of max).
  double recover_share = 0.8;
  // Power of a recovering player's walk (fraction of the recoverable).
  double recover_power_factor = 0.5;
  // Once the half's stamina_capacity is used up nothing recovers any more,
  // so the recovery-loss threshold no longer matters: the floor is 0 and a
  // dash may also use the type's extra_stamina (rcssserver limits a dash
  // to stamina + extra_stamina, and a dash at stamina 0 gets that much
  // each cycle). Off, a player whose capacity is empty stands still at the
  // floor for the rest of the half: session 27, in session 26's ctl1 7.4
  // of our 10 field players a match used it up in the first half (p50 at
  // cycle 2770) and 8.6 in the second (p50 at 5790), and over session
  // 26's 110 matches 72 of the 372 goals against came in the last 500
  // cycles of a half (33-43 in each other 500), 6 of our 100 (13-24). On
  // (the default since session 27): se1 8-19 in 10 matches (the old
  // default 29-63 in 30), with the coach's late substitutions 20-41 in 20
  // and 3 goals against in the last 500 cycles of a half (24 in the old
  // default's 30).
  bool use_empty_capacity = true;
  // Pacing: when > 0, a normal run below tired_share and a recovering walk
  // take no more than pace_factor times what the half has left per cycle
  // ((stamina_capacity + stamina above the floor) / cycles left in the
  // half) instead of the recoverable, so the capacity lasts to half time.
  // 0 = off.
  double pace_factor = 0.0;
};

class StaminaPolicy {
 public:
  explicit StaminaPolicy(const StaminaOptions& options = {}) : options_(options) {}

  // The dash power to use instead of `wanted` (>= 0). `half_cycles_left`
  // (cycles to the end of the half, < 0 = unknown) paces normal and
  // recovering runs (pace_factor).
  double LimitDashPower(const SelfState& self, const PlayerType& type, const ServerParam& sp,
                        double wanted, RunUrgency urgency, int half_cycles_left = -1) const;
  // The power each of `dashes` dashes in a row can use (<= max_dash_power)
  // and leave stamina above the floor after the last one: a critical run
  // planned ahead, whose every dash must be the one the plan simulated.
  double PlannedRunPower(const SelfState& self, const PlayerType& type, const ServerParam& sp,
                         int dashes) const;

  const StaminaOptions& options() const { return options_; }

 private:
  // Whether the half's capacity is used up (and use_empty_capacity is on).
  bool CapacityEmpty(const SelfState& self, const ServerParam& sp) const;
  // What comes back next cycle: a dash of this power keeps stamina level
  // (with the capacity empty, the extra_stamina a dash gets at stamina 0).
  double Recoverable(const SelfState& self, const PlayerType& type, const ServerParam& sp) const;
  // Stamina every dash must leave: the recovery-loss threshold + reserve
  // (0 with the capacity empty).
  double Floor(const SelfState& self, const ServerParam& sp) const;

  StaminaOptions options_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_SKILLS_STAMINA_POLICY_H_
