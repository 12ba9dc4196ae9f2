// The coach's message that tells our players the opponents' player types.
//
// Text: "ot " then one character per opponent unum 1..11: the type id in
// base 36 ('0'-'9', 'a'-'z'; ids 0..35) or '-' while unknown, e.g.
// "ot 0a4e--7h9b2". The coach says it as (say (freeform "ot ...")); a player
// hears (hear T online_coach_left|right (freeform "ot ...")), and the whole
// payload, with or without the (freeform "...") wrapper, decodes.
// Pure functions; thread-safe.
#ifndef SS2D_SERVICE_WORLD_OPPONENT_TYPES_MESSAGE_H_
#define SS2D_SERVICE_WORLD_OPPONENT_TYPES_MESSAGE_H_

#include <array>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"

namespace ss2d {

// types[unum] for unum 1..11 (index 0 unused); ids outside 0..35 are sent
// as unknown.
std::string EncodeOpponentTypes(const std::array<int, 12>& types);

// InvalidArgumentError when `payload` is not such a message.
absl::StatusOr<std::array<int, 12>> DecodeOpponentTypes(std::string_view payload);

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_OPPONENT_TYPES_MESSAGE_H_
