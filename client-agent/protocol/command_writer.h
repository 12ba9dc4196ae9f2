// Writing player commands in rcssserver's S-expression syntax (v18).
//
// WriteCommands turns one cycle's typed commands into the text of one
// datagram, e.g. "(dash 80 0)(turn_neck 30)". Numbers are written with
// enough precision and never as NaN/inf (such values are clamped to 0 and
// reported). The init/reconnect/bye lines are here too. Thread-safe.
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

std::string WriteInit(std::string_view team_name, int version, bool goalie);
std::string WriteReconnect(std::string_view team_name, int unum);
std::string WriteBye();

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_PROTOCOL_COMMAND_WRITER_H_
