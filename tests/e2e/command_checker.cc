#include "tests/e2e/command_checker.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>

namespace ss2d::e2e {
namespace {

struct Command {
  std::string name;
  std::vector<std::string> args;  // quoted strings keep their quotes
};

bool IsNumber(const std::string& token) {
  if (token.empty()) return false;
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size() && std::isfinite(value);
}

bool IsInteger(const std::string& token) {
  if (token.empty()) return false;
  for (size_t i = 0; i < token.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(token[i])) && !(i == 0 && token[i] == '-')) {
      return false;
    }
  }
  return true;
}

bool OneOf(const std::string& token, std::initializer_list<const char*> words) {
  for (const char* word : words) {
    if (token == word) return true;
  }
  return false;
}

bool AllNumbers(const std::vector<std::string>& args) {
  for (const std::string& a : args) {
    if (!IsNumber(a)) return false;
  }
  return true;
}

// "" on success, else the reason.
std::string CheckOne(const Command& c) {
  const auto& a = c.args;
  const size_t n = a.size();
  auto numbers = [&](size_t lo, size_t hi) -> std::string {
    if (n < lo || n > hi || !AllNumbers(a)) return "bad arguments";
    return "";
  };
  if (c.name == "dash") return numbers(1, 2);
  if (c.name == "turn" || c.name == "turn_neck" || c.name == "catch") return numbers(1, 1);
  if (c.name == "kick" || c.name == "move" || c.name == "change_focus") return numbers(2, 2);
  if (c.name == "tackle") {
    if (n < 1 || n > 2 || !IsNumber(a[0])) return "bad arguments";
    if (n == 2 && !OneOf(a[1], {"on", "off", "true", "false"})) return "bad foul flag";
    return "";
  }
  if (c.name == "change_view") {
    if (n < 1 || n > 2 || !OneOf(a[0], {"narrow", "normal", "wide"})) return "bad width";
    if (n == 2 && !OneOf(a[1], {"high", "low"})) return "bad quality";
    return "";
  }
  if (c.name == "say") {
    if (n != 1) return "say takes one message";
    std::string text = a[0];
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
      text = text.substr(1, text.size() - 2);
    }
    if (text.empty() || text.size() > 10) return "say message length";
    for (char ch : text) {
      if (!std::isalnum(static_cast<unsigned char>(ch)) &&
          std::string(" ().+*/?<>_-").find(ch) == std::string::npos) {
        return "say character";
      }
    }
    return "";
  }
  if (c.name == "pointto") {
    if (n == 1 && a[0] == "off") return "";
    return numbers(2, 2);
  }
  if (c.name == "attentionto") {
    if (n == 1 && a[0] == "off") return "";
    if (n == 2 && OneOf(a[0], {"our", "opp", "l", "r", "left", "right"}) && IsInteger(a[1])) {
      return "";
    }
    return "bad arguments";
  }
  if (OneOf(c.name, {"done", "bye", "score", "sense_body", "synch_see"})) {
    return n == 0 ? "" : "takes no arguments";
  }
  if (c.name == "ear") {
    // rcssserver's grammar: (ear (on|off TEAM [partial|complete|p|c])),
    // TEAM one of our opp left l right r or a team name.
    if (n < 2 || n > 3 || !OneOf(a[0], {"on", "off"})) return "bad arguments";
    if (n == 3 && !OneOf(a[2], {"partial", "complete", "p", "c"})) return "bad ear mode";
    return "";
  }
  if (c.name == "compression") return n == 1 && IsInteger(a[0]) ? "" : "bad arguments";
  return "unknown command";
}

}  // namespace

CheckedCommands CheckCommands(const std::string& datagram) {
  CheckedCommands result;
  std::string text = datagram;
  while (!text.empty() && text.back() == '\0') text.pop_back();
  std::vector<Command> commands;
  size_t i = 0;
  auto fail = [&](const std::string& why) {
    result.ok = false;
    result.error = why + " at " + std::to_string(i) + " in: " + text;
    return result;
  };
  while (i < text.size()) {
    if (text[i] == ' ') {
      ++i;
      continue;
    }
    if (text[i] != '(') return fail("expected '('");
    ++i;
    Command command;
    std::string token;
    bool have_name = false;
    auto flush = [&] {
      if (token.empty()) return;
      if (!have_name) {
        command.name = token;
        have_name = true;
      } else {
        command.args.push_back(token);
      }
      token.clear();
    };
    bool closed = false;
    bool inner = false, inner_closed = false;
    while (i < text.size() && !closed) {
      const char ch = text[i];
      if (ch == '"') {
        flush();
        const size_t end = text.find('"', i + 1);
        if (end == std::string::npos) return fail("unterminated string");
        command.args.push_back(text.substr(i, end - i + 1));
        i = end + 1;
      } else if (ch == ' ') {
        flush();
        ++i;
      } else if (ch == ')' && inner) {
        flush();
        ++i;
        inner = false;
        inner_closed = true;
      } else if (ch == ')') {
        flush();
        ++i;
        closed = true;
      } else if (ch == '(' && command.name == "ear" && !inner && command.args.empty()) {
        // (ear (on|off TEAM [MODE])): the one nested list there is.
        inner = true;
        ++i;
      } else if (ch == '(') {
        return fail("nested list");
      } else {
        token.push_back(ch);
        ++i;
      }
    }
    if (!closed) return fail("unterminated command");
    if (command.name == "ear" && !inner_closed) return fail("(ear ...) without its list");
    if (!have_name) return fail("empty command");
    commands.push_back(std::move(command));
  }
  if (commands.empty()) return fail("no command");
  static const std::set<std::string> kBody = {"dash", "turn", "kick", "tackle", "catch", "move"};
  for (const Command& c : commands) {
    const std::string why = CheckOne(c);
    if (!why.empty()) return fail("(" + c.name + " ...): " + why);
    result.names.push_back(c.name);
    if (kBody.count(c.name)) ++result.body_commands;
    if (c.name == "done") result.done = true;
  }
  result.ok = true;
  return result;
}

}  // namespace ss2d::e2e
