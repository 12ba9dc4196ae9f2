// Writing player commands in rcssserver's S-expression syntax (v18).
//
// WriteCommands turns one cycle's typed commands into the text of one
// datagram, e.g. "(dash 80 0)(turn_neck 30)". Numbers are written with
// enough precision and never as NaN/inf (such values are clamped to 0 and
// reported through CommandWriteReport). Say messages are limited to the
// characters the server accepts, so the datagram always parses. The
// init/reconnect/bye lines are here too. Thread-safe (no shared state).
#ifndef SS2D_CLIENT_AGENT_PROTOCOL_COMMAND_WRITER_H_
#define SS2D_CLIENT_AGENT_PROTOCOL_COMMAND_WRITER_H_

#include <string>
#include <string_view>

#include "ss2d/brain/v1/commands.pb.h"

namespace ss2d::agent {

// All commands of `commands` in the server's order: the body command first,
// then turn_neck, change_view, say, pointto, attentionto, change_focus, and
// (done) when `commands.has_done()` or `append_done`.
std::string WriteCommands(const brain::v1::PlayerCommands& commands, bool append_done);

// What WriteCommands had to repair on the way out.
struct CommandWriteReport {
  // NaN/inf arguments written as 0.
  int non_finite_values = 0;
  // Characters dropped from say messages (outside [-0-9a-zA-Z ().+*/?<>_]).
  int dropped_say_chars = 0;
};

// As above, and fills `report` (which must not be null).
std::string WriteCommands(const brain::v1::PlayerCommands& commands, bool append_done,
                          CommandWriteReport* report);

// A number as the writer formats it: about 6 significant digits, fixed
// notation (never an exponent), no trailing zeros, NaN/inf -> "0".
std::string FormatNumber(double value);

std::string WriteInit(std::string_view team_name, int version, bool goalie);
std::string WriteReconnect(std::string_view team_name, int unum);
std::string WriteBye();
// (ear (on|off opp)): whether the server sends this player the opponents'
// say messages.
std::string WriteEarForOpponents(bool on);

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_PROTOCOL_COMMAND_WRITER_H_
