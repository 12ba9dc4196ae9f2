// MatchParamsFromProto: the init parameters a proxy forwarded (server_param,
// player_param, player_type messages) -> our MatchParams.
//
// Every proto field is optional: an absent field keeps the server's default
// (the defaults of ServerParam / PlayerType). half_time arrives in seconds
// and becomes cycles (s * 1000 / simulator_step). The values are checked
// (finite, in sane ranges; player types numbered 0..N-1 with N <= 64) and a
// bad one gives InvalidArgumentError naming the field. The returned types
// have their derived values filled (PlayerType::Derive); when no types are
// sent, types holds the default type alone. Thread-safe; no state.
#ifndef SS2D_SERVICE_WORLD_PARAM_CONVERT_H_
#define SS2D_SERVICE_WORLD_PARAM_CONVERT_H_

#include "absl/status/statusor.h"
#include "service/params/match_params.h"
#include "ss2d/brain/v1/sensors.pb.h"

namespace ss2d {

// The most player types a match may announce.
inline constexpr int kMaxPlayerTypes = 64;

absl::StatusOr<MatchParams> MatchParamsFromProto(const brain::v1::InitParams& init);

// The pieces, for callers that get them one at a time.
absl::StatusOr<ServerParam> ServerParamFromProto(const brain::v1::ServerParam& proto);
absl::StatusOr<PlayerType> PlayerTypeFromProto(const brain::v1::PlayerType& proto,
                                               const ServerParam& sp);

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PARAM_CONVERT_H_
