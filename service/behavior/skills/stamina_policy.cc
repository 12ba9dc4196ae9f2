#include "service/behavior/skills/stamina_policy.h"

#include <algorithm>

namespace ss2d {

double StaminaPolicy::Recoverable(const SelfState& self, const PlayerType& type,
                                  const ServerParam& sp) {
  // rcssserver adds recovery * stamina_inc_max, but no more than the half's
  // capacity left when there is one (stamina_capacity >= 0).
  double inc = self.recovery * type.stamina_inc_max;
  if (sp.stamina_capacity >= 0.0) inc = std::min(inc, self.stamina_capacity);
  return std::max(0.0, inc);
}

double StaminaPolicy::Floor(const ServerParam& sp) const {
  return sp.recover_dec_thr * sp.stamina_max + options_.reserve;
}

double StaminaPolicy::PlannedRunPower(const SelfState& self, const PlayerType& type,
                                      const ServerParam& sp, int dashes) const {
  const double above = std::max(0.0, self.stamina - Floor(sp));
  const double share = above / std::max(1, dashes);
  return std::clamp(share + Recoverable(self, type, sp), 0.0, sp.max_dash_power);
}

double StaminaPolicy::LimitDashPower(const SelfState& self, const PlayerType& type,
                                     const ServerParam& sp, double wanted,
                                     RunUrgency urgency) const {
  double power = std::clamp(wanted, 0.0, sp.max_dash_power);
  const double recoverable = Recoverable(self, type, sp);
  // Never cross the recovery-loss threshold.
  power = std::min(power, std::max(0.0, self.stamina - Floor(sp)) + recoverable);
  switch (urgency) {
    case RunUrgency::kCritical:
      break;
    case RunUrgency::kNormal:
      if (self.stamina < options_.tired_share * sp.stamina_max) {
        power = std::min(power, recoverable);
      }
      break;
    case RunUrgency::kRecover:
      if (self.stamina < options_.recover_share * sp.stamina_max) {
        power = std::min(power, recoverable * options_.recover_power_factor);
      }
      break;
  }
  return std::max(0.0, power);
}

}  // namespace ss2d
