#include "service/behavior/skills/stamina_policy.h"

#include <algorithm>

namespace ss2d {

double StaminaPolicy::LimitDashPower(const SelfState& self, const PlayerType& type,
                                     const ServerParam& sp, double wanted,
                                     RunUrgency urgency) const {
  double power = std::clamp(wanted, 0.0, sp.max_dash_power);
  // What comes back each cycle: a dash of this power keeps stamina level.
  const double recoverable = std::max(0.0, self.recovery * type.stamina_inc_max);
  const double floor = sp.recover_dec_thr * sp.stamina_max + options_.reserve;
  // Never cross the recovery-loss threshold.
  power = std::min(power, std::max(0.0, self.stamina - floor) + recoverable);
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
