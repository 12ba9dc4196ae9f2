#include "service/chain/cooperative_action.h"

namespace ss2d::chain {

const char* ToString(ActionKind kind) {
  switch (kind) {
    case ActionKind::kHold:
      return "hold";
    case ActionKind::kPass:
      return "pass";
    case ActionKind::kDribble:
      return "dribble";
    case ActionKind::kShoot:
      return "shoot";
    case ActionKind::kClear:
      return "clear";
    case ActionKind::kCross:
      return "cross";
  }
  return "?";
}

const char* ToString(PassKind kind) {
  switch (kind) {
    case PassKind::kNone:
      return "none";
    case PassKind::kDirect:
      return "direct";
    case PassKind::kLead:
      return "lead";
    case PassKind::kThrough:
      return "through";
  }
  return "?";
}

}  // namespace ss2d::chain
