// Minimal leveled logging for the proxy: one line per message on stderr,
// prefixed "ss2d-agent[TEAM unum]: " (the program name is settable). The level is set once from
// --log_level; Log() is thread-safe (one fprintf per line).
#ifndef SS2D_CLIENT_AGENT_RUNTIME_LOG_H_
#define SS2D_CLIENT_AGENT_RUNTIME_LOG_H_

#include <string>

#include "absl/status/statusor.h"

namespace ss2d::agent {

enum class LogLevel { kError = 0, kWarning = 1, kInfo = 2, kDebug = 3 };

// "error", "warning", "info" or "debug".
absl::StatusOr<LogLevel> ParseLogLevel(const std::string& name);
void SetLogLevel(LogLevel level);
bool LogEnabled(LogLevel level);
// The part between "ss2d-agent" and ":", e.g. "[MyTeam 3]". Empty by default.
void SetLogTag(std::string tag);
// The program name that starts every line (default "ss2d-agent").
void SetLogProgram(std::string program);
void Log(LogLevel level, const std::string& message);

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_RUNTIME_LOG_H_
