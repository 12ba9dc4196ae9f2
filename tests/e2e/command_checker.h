// CheckCommands: an independent checker (not the proxy's writer or the
// server's parser) for one datagram a player sent rcssserver.
//
// Contract: the datagram must be a sequence of top-level (name args...)
// commands (an optional trailing NUL is allowed), each a known v18 player
// command with the right number and kind of arguments (finite numbers,
// the allowed keywords, a quoted or bare say message). Reports the command
// names, how many are body commands (dash turn kick tackle catch move) and
// whether (done) is present. Thread-safe.
#ifndef SS2D_TESTS_E2E_COMMAND_CHECKER_H_
#define SS2D_TESTS_E2E_COMMAND_CHECKER_H_

#include <string>
#include <vector>

namespace ss2d::e2e {

struct CheckedCommands {
  bool ok = false;
  std::string error;  // why not ok
  std::vector<std::string> names;
  int body_commands = 0;
  bool done = false;
};

CheckedCommands CheckCommands(const std::string& datagram);

}  // namespace ss2d::e2e

#endif  // SS2D_TESTS_E2E_COMMAND_CHECKER_H_
