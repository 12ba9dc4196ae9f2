// proto_convert: the brain's PlayerCommands <-> the wire's
// ss2d.brain.v1.PlayerCommands.
//
// ToProto fills the answer of a decision; FromProto reads back what the proxy
// actually sent (DecisionRequest.previous_sent) for WorldModel::OnCommandsSent.
// Wire fields the core type does not model (change_focus, done, view quality)
// are not produced, and ignored when read. Pure functions; thread-safe.
#ifndef SS2D_SERVICE_SERVING_PROTO_CONVERT_H_
#define SS2D_SERVICE_SERVING_PROTO_CONVERT_H_

#include "service/action/player_commands.h"
#include "ss2d/brain/v1/commands.pb.h"

namespace ss2d::serving {

brain::v1::PlayerCommands ToProto(const PlayerCommands& commands);
PlayerCommands FromProto(const brain::v1::PlayerCommands& commands);

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_PROTO_CONVERT_H_
