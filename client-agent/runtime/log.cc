#include "client-agent/runtime/log.h"

#include <atomic>
#include <cstdio>
#include <mutex>

#include "absl/strings/str_cat.h"

namespace ss2d::agent {
namespace {

std::atomic<int> g_level{static_cast<int>(LogLevel::kWarning)};
std::mutex g_tag_mu;
std::string g_tag;                     // guarded by g_tag_mu
std::string g_program = "ss2d-agent";  // guarded by g_tag_mu

}  // namespace

absl::StatusOr<LogLevel> ParseLogLevel(const std::string& name) {
  if (name == "error") return LogLevel::kError;
  if (name == "warning") return LogLevel::kWarning;
  if (name == "info") return LogLevel::kInfo;
  if (name == "debug") return LogLevel::kDebug;
  return absl::InvalidArgumentError(
      absl::StrCat("unknown log level '", name, "' (error, warning, info, debug)"));
}

void SetLogLevel(LogLevel level) { g_level.store(static_cast<int>(level)); }

bool LogEnabled(LogLevel level) { return static_cast<int>(level) <= g_level.load(); }

void SetLogTag(std::string tag) {
  std::lock_guard<std::mutex> lock(g_tag_mu);
  g_tag = std::move(tag);
}

void SetLogProgram(std::string program) {
  std::lock_guard<std::mutex> lock(g_tag_mu);
  g_program = std::move(program);
}

void Log(LogLevel level, const std::string& message) {
  if (!LogEnabled(level)) return;
  std::string line;
  {
    std::lock_guard<std::mutex> lock(g_tag_mu);
    line = absl::StrCat(g_program, g_tag, ": ", message, "\n");
  }
  std::fputs(line.c_str(), stderr);
}

}  // namespace ss2d::agent
