#include "client-agent/protocol/command_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ss2d::agent {
namespace {

using brain::v1::BodyCommand;
using brain::v1::PlayerCommands;

// Beyond this magnitude a command argument is meaningless; clamping keeps
// the fixed-notation text short.
constexpr double kMaxMagnitude = 1e12;
constexpr int kSignificantDigits = 6;
constexpr int kMaxDecimals = 12;

bool IsSayCharacter(char c) {
  if ((c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')) return true;
  switch (c) {
    case '-':
    case ' ':
    case '(':
    case ')':
    case '.':
    case '+':
    case '*':
    case '/':
    case '?':
    case '<':
    case '>':
    case '_':
      return true;
    default:
      return false;
  }
}

// Appends " <number>", counting a NaN/inf.
void AppendNumber(double value, CommandWriteReport* report, std::string* out) {
  if (!std::isfinite(value)) ++report->non_finite_values;
  out->push_back(' ');
  out->append(FormatNumber(value));
}

void WriteBody(const BodyCommand& body, CommandWriteReport* report, std::string* out) {
  switch (body.command_case()) {
    case BodyCommand::kDash:
      out->append("(dash");
      AppendNumber(body.dash().power(), report, out);
      if (body.dash().has_direction()) AppendNumber(body.dash().direction(), report, out);
      break;
    case BodyCommand::kTurn:
      out->append("(turn");
      AppendNumber(body.turn().moment(), report, out);
      break;
    case BodyCommand::kKick:
      out->append("(kick");
      AppendNumber(body.kick().power(), report, out);
      AppendNumber(body.kick().direction(), report, out);
      break;
    case BodyCommand::kTackle:
      out->append("(tackle");
      AppendNumber(body.tackle().direction(), report, out);
      if (body.tackle().has_foul()) out->append(body.tackle().foul() ? " on" : " off");
      break;
    case BodyCommand::kCatch:
      out->append("(catch");
      AppendNumber(body.catch_().direction(), report, out);
      break;
    case BodyCommand::kMove:
      out->append("(move");
      AppendNumber(body.move().x(), report, out);
      AppendNumber(body.move().y(), report, out);
      break;
    case BodyCommand::COMMAND_NOT_SET:
      return;
  }
  out->push_back(')');
}

void WriteChangeView(const brain::v1::ChangeView& view, std::string* out) {
  const char* width = nullptr;
  switch (view.width()) {
    case brain::v1::VIEW_WIDTH_NARROW:
      width = "narrow";
      break;
    case brain::v1::VIEW_WIDTH_NORMAL:
      width = "normal";
      break;
    case brain::v1::VIEW_WIDTH_WIDE:
      width = "wide";
      break;
    default:
      return;  // the server needs a width
  }
  out->append("(change_view ");
  out->append(width);
  if (view.quality() == brain::v1::VIEW_QUALITY_HIGH) out->append(" high");
  if (view.quality() == brain::v1::VIEW_QUALITY_LOW) out->append(" low");
  out->push_back(')');
}

void WriteSay(const brain::v1::Say& say, CommandWriteReport* report, std::string* out) {
  out->append("(say \"");
  for (const char c : say.message()) {
    if (IsSayCharacter(c)) {
      out->push_back(c);
    } else {
      ++report->dropped_say_chars;
    }
  }
  out->append("\")");
}

}  // namespace

std::string FormatNumber(double value) {
  if (!std::isfinite(value)) return "0";
  value = std::clamp(value, -kMaxMagnitude, kMaxMagnitude);
  const double magnitude = std::fabs(value);
  if (magnitude == 0.0) return "0";
  // Decimals for kSignificantDigits significant digits, in fixed notation.
  const int exponent = static_cast<int>(std::floor(std::log10(magnitude)));
  const int decimals = std::clamp(kSignificantDigits - 1 - exponent, 0, kMaxDecimals);
  char buffer[64];
  const int length = std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  if (length <= 0 || static_cast<size_t>(length) >= sizeof(buffer)) return "0";
  std::string text(buffer, static_cast<size_t>(length));
  if (text.find('.') != std::string::npos) {
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
  }
  if (text == "-0") return "0";
  return text;
}

std::string WriteCommands(const PlayerCommands& commands, bool append_done,
                          CommandWriteReport* report) {
  std::string out;
  out.reserve(96);
  WriteBody(commands.body(), report, &out);
  if (commands.has_turn_neck()) {
    out.append("(turn_neck");
    AppendNumber(commands.turn_neck().moment(), report, &out);
    out.push_back(')');
  }
  if (commands.has_change_view()) WriteChangeView(commands.change_view(), &out);
  if (commands.has_say()) WriteSay(commands.say(), report, &out);
  if (commands.has_point_to()) {
    const brain::v1::PointTo& point = commands.point_to();
    if (point.off()) {
      out.append("(pointto off)");
    } else {
      out.append("(pointto");
      AppendNumber(point.distance(), report, &out);
      AppendNumber(point.direction(), report, &out);
      out.push_back(')');
    }
  }
  if (commands.has_attention_to()) {
    const brain::v1::AttentionTo& attention = commands.attention_to();
    if (attention.off()) {
      out.append("(attentionto off)");
    } else {
      out.append(attention.our_team() ? "(attentionto our " : "(attentionto opp ");
      out.append(std::to_string(attention.unum()));
      out.push_back(')');
    }
  }
  if (commands.has_change_focus()) {
    out.append("(change_focus");
    AppendNumber(commands.change_focus().distance(), report, &out);
    AppendNumber(commands.change_focus().direction(), report, &out);
    out.push_back(')');
  }
  if (commands.has_done() || append_done) out.append("(done)");
  return out;
}

std::string WriteCommands(const PlayerCommands& commands, bool append_done) {
  CommandWriteReport report;
  return WriteCommands(commands, append_done, &report);
}

std::string WriteInit(std::string_view team_name, int version, bool goalie) {
  std::string out = "(init ";
  out.append(team_name);
  out.append(" (version ");
  out.append(std::to_string(version));
  out.push_back(')');
  if (goalie) out.append(" (goalie)");
  out.push_back(')');
  return out;
}

std::string WriteReconnect(std::string_view team_name, int unum) {
  std::string out = "(reconnect ";
  out.append(team_name);
  out.push_back(' ');
  out.append(std::to_string(unum));
  out.push_back(')');
  return out;
}

std::string WriteBye() { return "(bye)"; }

std::string WriteEarForOpponents(bool on) { return on ? "(ear (on opp))" : "(ear (off opp))"; }

}  // namespace ss2d::agent
