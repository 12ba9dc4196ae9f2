// MatchParams: the server parameters and the player types of one match, as
// a session received them at init. Value type; shared read-only.
#ifndef SS2D_SERVICE_PARAMS_MATCH_PARAMS_H_
#define SS2D_SERVICE_PARAMS_MATCH_PARAMS_H_

#include <cstddef>
#include <vector>

#include "service/params/player_type.h"
#include "service/params/server_param.h"

namespace ss2d {

struct MatchParams {
  ServerParam server;
  // Indexed by type id; types[0] is the default type. Derived values filled.
  std::vector<PlayerType> types;

  // The type with `id`, or the default type when the id is unknown.
  const PlayerType& Type(int id) const {
    static const PlayerType kDefault = PlayerType{}.Derive(ServerParam{});
    if (id >= 0 && static_cast<size_t>(id) < types.size()) return types[static_cast<size_t>(id)];
    return types.empty() ? kDefault : types[0];
  }
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_PARAMS_MATCH_PARAMS_H_
