// PlayerCommands: the commands one player sends for one cycle, in the
// brain's own types (converted to the wire format at the serving edge).
//
// At most one body command (rcssserver executes only the first), plus the
// optional others. Angles are relative to the body (the server's meaning);
// a `move` target is in our frame, which is what the server expects.
#ifndef SS2D_SERVICE_ACTION_PLAYER_COMMANDS_H_
#define SS2D_SERVICE_ACTION_PLAYER_COMMANDS_H_

#include <optional>
#include <string>
#include <variant>

#include "service/geom/vector2d.h"

namespace ss2d {

struct DashCmd { double power = 0.0; double direction = 0.0; };
struct TurnCmd { double moment = 0.0; };
struct KickCmd { double power = 0.0; double direction = 0.0; };
struct TackleCmd { double direction = 0.0; bool foul = false; };
struct CatchCmd { double direction = 0.0; };
struct MoveCmd { Vector2D pos; };

using BodyCmd = std::variant<std::monostate, DashCmd, TurnCmd, KickCmd, TackleCmd, CatchCmd, MoveCmd>;

enum class ViewWidthCmd { kNarrow, kNormal, kWide };

struct AttentionCmd { bool off = true; bool our_team = true; int unum = 0; };
struct PointToCmd { bool off = true; double distance = 0.0; double direction = 0.0; };
// v18 (change_focus dist dir): moments added to the focus distance (m) and
// direction (degrees).
struct ChangeFocusCmd { double distance = 0.0; double direction = 0.0; };

struct PlayerCommands {
  BodyCmd body;
  std::optional<double> turn_neck;
  std::optional<ViewWidthCmd> change_view;
  std::optional<std::string> say;
  std::optional<PointToCmd> point_to;
  std::optional<AttentionCmd> attention_to;
  std::optional<ChangeFocusCmd> change_focus;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_ACTION_PLAYER_COMMANDS_H_
