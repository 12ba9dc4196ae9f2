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
};

class StaminaPolicy {
 public:
  explicit StaminaPolicy(const StaminaOptions& options = {}) : options_(options) {}

  // The dash power to use instead of `wanted` (>= 0).
  double LimitDashPower(const SelfState& self, const PlayerType& type, const ServerParam& sp,
                        double wanted, RunUrgency urgency) const;
  // The power each of `dashes` dashes in a row can use (<= max_dash_power)
  // and leave stamina above the floor after the last one: a critical run
  // planned ahead, whose every dash must be the one the plan simulated.
  double PlannedRunPower(const SelfState& self, const PlayerType& type, const ServerParam& sp,
                         int dashes) const;

  const StaminaOptions& options() const { return options_; }

 private:
  // What comes back next cycle: a dash of this power keeps stamina level.
  static double Recoverable(const SelfState& self, const PlayerType& type, const ServerParam& sp);
  // Stamina every dash must leave: the recovery-loss threshold + reserve.
  double Floor(const ServerParam& sp) const;

  StaminaOptions options_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_SKILLS_STAMINA_POLICY_H_
