#include "service/world/perception/world_trace.h"

#include <cerrno>
#include <cstring>

#include "absl/strings/str_cat.h"

namespace ss2d {
namespace {

void Num(double v, std::string* out) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof(buf), "%.3f", v);
  out->append(buf, static_cast<size_t>(n));
}
void Int(int v, std::string* out) {
  char buf[16];
  const int n = std::snprintf(buf, sizeof(buf), "%d", v);
  out->append(buf, static_cast<size_t>(n));
}

// `x_key` (the opening of a member, e.g. `,"vx":`) and v.x, then `y_key` and v.y.
void XY(const char* x_key, const char* y_key, const Vector2D& v, std::string* out) {
  out->append(x_key);
  Num(v.x, out);
  out->append(y_key);
  Num(v.y, out);
}

const char* SideChar(Side s) { return s == Side::kRight ? "r" : "l"; }
Side Other(Side s) { return s == Side::kRight ? Side::kLeft : Side::kRight; }

void Player(const PlayerState& p, Side our_side, std::string* out) {
  const Side side = p.ours ? our_side : Other(our_side);
  const Vector2D g = ToGlobal(p.pos, our_side);
  out->append("{\"side\":\"");
  out->append(SideChar(side));
  out->append("\",\"unum\":");
  Int(p.unum, out);
  XY(",\"x\":", ",\"y\":", g, out);
  out->append(",\"pos_count\":");
  Int(p.pos_count, out);
  XY(",\"vx\":", ",\"vy\":", ToGlobal(p.vel, our_side), out);
  out->append(",\"vel_count\":");
  Int(p.vel_count, out);
  if (p.goalie) out->append(",\"goalie\":true");
  out->push_back('}');
}

// The "self", "ball" and "players" members of `s`.
void Members(const WorldState& s, std::string* out) {
  const Side side = s.our_side;
  XY("\"self\":{\"x\":", ",\"y\":", ToGlobal(s.self.pos, side), out);
  out->append(",\"body\":");
  Num(AngleToGlobal(s.self.body, side), out);
  out->append(",\"neck\":");
  Num(s.self.neck, out);
  XY("},\"ball\":{\"x\":", ",\"y\":", ToGlobal(s.ball.pos, side), out);
  XY(",\"vx\":", ",\"vy\":", ToGlobal(s.ball.vel, side), out);
  out->append(",\"pos_count\":");
  Int(s.ball.pos_count, out);
  out->append("},\"players\":[");
  bool first = true;
  for (const auto* list : {&s.teammates, &s.opponents}) {
    for (const PlayerState& p : *list) {
      if (!first) out->push_back(',');
      first = false;
      Player(p, side, out);
    }
  }
  out->push_back(']');
}

}  // namespace

WorldTraceWriter::~WorldTraceWriter() { Close(); }

absl::Status WorldTraceWriter::Open(std::string_view dir, std::string_view team, int unum) {
  Close();
  path_ = std::string(dir) + "/" + std::string(team) + "_" + std::to_string(unum) + ".jsonl";
  file_ = std::fopen(path_.c_str(), "w");
  if (file_ == nullptr) {
    return absl::UnavailableError(absl::StrCat("open ", path_, ": ", std::strerror(errno)));
  }
  return absl::OkStatus();
}

void WorldTraceWriter::Format(const WorldState& estimate, const WorldState* truth, std::string* out,
                              std::string_view decision) {
  out->clear();
  out->append("{\"cycle\":");
  Int(estimate.cycle, out);
  out->append(",\"side\":\"");
  out->append(SideChar(estimate.our_side));
  out->append("\",\"unum\":");
  Int(estimate.self.unum, out);
  out->push_back(',');
  Members(estimate, out);
  if (truth != nullptr) {
    out->append(",\"truth\":{");
    Members(*truth, out);
    out->push_back('}');
  }
  if (!decision.empty()) {
    out->append(",\"decision\":");
    out->append(decision);
  }
  out->push_back('}');
}

absl::Status WorldTraceWriter::Write(const WorldState& estimate, const WorldState* truth,
                                     std::string_view decision) {
  if (file_ == nullptr) return absl::FailedPreconditionError("trace not open");
  Format(estimate, truth, &buffer_, decision);
  buffer_.push_back('\n');
  if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
    return absl::DataLossError(absl::StrCat("write ", path_));
  }
  return absl::OkStatus();
}

absl::Status WorldTraceWriter::Flush() {
  if (file_ != nullptr && std::fflush(file_) != 0) {
    return absl::DataLossError(absl::StrCat("flush ", path_));
  }
  return absl::OkStatus();
}

void WorldTraceWriter::Close() {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
}

}  // namespace ss2d
