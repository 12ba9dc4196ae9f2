#include "service/behavior/skills/stamina_policy.h"

#include <algorithm>

namespace ss2d {

bool StaminaPolicy::CapacityEmpty(const SelfState& self, const ServerParam& sp) const {
  return options_.use_empty_capacity && sp.stamina_capacity >= 0.0 && self.stamina_capacity <= 0.0;
}

double StaminaPolicy::Recoverable(const SelfState& self, const PlayerType& type,
                                  const ServerParam& sp) const {
  if (CapacityEmpty(self, sp)) return std::max(0.0, type.extra_stamina);
  // rcssserver adds recovery * stamina_inc_max, but no more than the half's
  // capacity left when there is one (stamina_capacity >= 0).
  double inc = self.recovery * type.stamina_inc_max;
  if (sp.stamina_capacity >= 0.0) inc = std::min(inc, self.stamina_capacity);
  return std::max(0.0, inc);
}

double StaminaPolicy::Floor(const SelfState& self, const ServerParam& sp) const {
  if (CapacityEmpty(self, sp)) return 0.0;
  return sp.recover_dec_thr * sp.stamina_max + options_.reserve;
}

double StaminaPolicy::PlannedRunPower(const SelfState& self, const PlayerType& type,
                                      const ServerParam& sp, int dashes) const {
  const int n = std::max(1, dashes);
  if (CapacityEmpty(self, sp)) {
    // Nothing recovers: n dashes of (stamina + extra) / n each, or the
    // extra_stamina every dash gets at stamina 0, whichever is more.
    const double extra = std::max(0.0, type.extra_stamina);
    const double share = (std::max(0.0, self.stamina) + extra) / n;
    return std::clamp(std::max(share, extra), 0.0, sp.max_dash_power);
  }
  const double above = std::max(0.0, self.stamina - Floor(self, sp));
  const double share = above / n;
  return std::clamp(share + Recoverable(self, type, sp), 0.0, sp.max_dash_power);
}

double StaminaPolicy::LimitDashPower(const SelfState& self, const PlayerType& type,
                                     const ServerParam& sp, double wanted, RunUrgency urgency,
                                     int half_cycles_left) const {
  double power = std::clamp(wanted, 0.0, sp.max_dash_power);
  double recoverable = Recoverable(self, type, sp);
  // Never cross the recovery-loss threshold.
  power = std::min(power, std::max(0.0, self.stamina - Floor(self, sp)) + recoverable);
  // What the half has left per cycle caps the sustained runs.
  if (options_.pace_factor > 0.0 && half_cycles_left > 0 && sp.stamina_capacity >= 0.0 &&
      !CapacityEmpty(self, sp)) {
    const double left =
        std::max(0.0, self.stamina_capacity) + std::max(0.0, self.stamina - Floor(self, sp));
    recoverable = std::min(recoverable, options_.pace_factor * left / half_cycles_left);
  }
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
