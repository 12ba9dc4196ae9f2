#include "service/world/perception/say_codec.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "absl/status/status.h"

namespace ss2d {
namespace {

constexpr std::string_view kDigits =
    "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz.+-*/?<>_";
constexpr uint64_t kBase = 71;
static_assert(kDigits.size() == kBase);
// Full server alphabet (player_command_tok.lpp, quoted say).
constexpr std::string_view kAllowed =
    "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz().+-*/?<>_ ";

constexpr double kMaxX = 57.5;  // outer flags: pitch half length + margin
constexpr double kMaxY = 39.0;
constexpr double kMaxV = 3.0;  // ball_speed_max
constexpr double kMaxSenderDist = 63.5;
constexpr uint64_t kSenderDistLevels = 128;
static_assert(static_cast<uint64_t>(kMaxSenderDist / kSaySenderDistStep) + 1 == kSenderDistLevels);

// Number of steps of `step` over [-max, max] (inclusive).
constexpr uint64_t Levels(double max, double step) {
  return static_cast<uint64_t>(2.0 * max / step + 0.5) + 1;
}

uint64_t Quant(double v, double max, double step) {
  const double c = std::clamp(v, -max, max);
  const double q = std::round((c + max) / step);
  return std::min(static_cast<uint64_t>(std::max(0.0, q)), Levels(max, step) - 1);
}
double Dequant(uint64_t q, double max, double step) { return static_cast<double>(q) * step - max; }

// Mixed-radix packer.
struct Packer {
  uint64_t value = 0;
  void Push(uint64_t q, uint64_t levels) { value = value * levels + q; }
};
struct Unpacker {
  uint64_t value = 0;
  // Fields are popped in reverse order of pushing.
  uint64_t Pop(uint64_t levels) {
    const uint64_t q = value % levels;
    value /= levels;
    return q;
  }
};

void AppendDigits(uint64_t value, int n, std::string* out) {
  char buf[16];
  for (int i = n - 1; i >= 0; --i) {
    buf[i] = kDigits[static_cast<size_t>(value % kBase)];
    value /= kBase;
  }
  out->append(buf, static_cast<size_t>(n));
}

bool ParseDigits(std::string_view s, uint64_t* value) {
  uint64_t v = 0;
  for (char c : s) {
    const size_t d = kDigits.find(c);
    if (d == std::string_view::npos) return false;
    v = v * kBase + d;
  }
  *value = v;
  return true;
}

constexpr int kBallDigits = 8;
constexpr int kPassDigits = 9;
constexpr int kOpponentDigits = 9;
constexpr int kSelfDigits = 9;
// Uniform numbers 1..11, 0 for an empty slot.
constexpr uint64_t kUnumLevels = 12;

// Pushes `n` opponent slots of `msg` (empty ones as number 0).
void PushOpponents(const SayMessage& msg, int slots, Packer* p) {
  const int n = std::clamp(msg.num_opponents, 0, slots);
  for (int i = 0; i < slots; ++i) {
    const SaidPlayer& o = msg.opponents[static_cast<size_t>(i)];
    const bool used = i < n && o.unum >= 1 && o.unum <= 11;
    p->Push(used ? static_cast<uint64_t>(o.unum) : 0, kUnumLevels);
    p->Push(used ? Quant(o.pos.x, kMaxX, kSayOpponentPosStep) : 0,
            Levels(kMaxX, kSayOpponentPosStep));
    p->Push(used ? Quant(o.pos.y, kMaxY, kSayOpponentPosStep) : 0,
            Levels(kMaxY, kSayOpponentPosStep));
  }
}

// Pops `slots` opponent slots into `m` (the used ones, in order).
void PopOpponents(int slots, Unpacker* u, SayMessage* m) {
  std::array<SaidPlayer, kSayMaxOpponents> popped{};
  for (int i = slots - 1; i >= 0; --i) {
    SaidPlayer& o = popped[static_cast<size_t>(i)];
    o.pos.y = Dequant(u->Pop(Levels(kMaxY, kSayOpponentPosStep)), kMaxY, kSayOpponentPosStep);
    o.pos.x = Dequant(u->Pop(Levels(kMaxX, kSayOpponentPosStep)), kMaxX, kSayOpponentPosStep);
    o.unum = static_cast<int>(u->Pop(kUnumLevels));
  }
  for (int i = 0; i < slots; ++i) {
    const SaidPlayer& o = popped[static_cast<size_t>(i)];
    if (o.unum != 0) m->opponents[static_cast<size_t>(m->num_opponents++)] = o;
  }
}

}  // namespace

std::string EncodeSay(const SayMessage& msg) {
  std::string out;
  Packer p;
  if (msg.kind == SayMessage::Kind::kBall) {
    p.Push(Quant(msg.ball_pos.x, kMaxX, kSayBallPosStep), Levels(kMaxX, kSayBallPosStep));
    p.Push(Quant(msg.ball_pos.y, kMaxY, kSayBallPosStep), Levels(kMaxY, kSayBallPosStep));
    p.Push(Quant(msg.ball_vel.x, kMaxV, kSayBallVelStep), Levels(kMaxV, kSayBallVelStep));
    p.Push(Quant(msg.ball_vel.y, kMaxV, kSayBallVelStep), Levels(kMaxV, kSayBallVelStep));
    const double sd = std::clamp(msg.sender_dist, 0.0, kMaxSenderDist);
    const uint64_t level =
        msg.kick ? 0
                 : std::clamp<uint64_t>(static_cast<uint64_t>(std::lround(sd / kSaySenderDistStep)),
                                        1, kSenderDistLevels - 1);
    p.Push(level, kSenderDistLevels);
    out.push_back('b');
    AppendDigits(p.value, kBallDigits, &out);
  } else if (msg.kind == SayMessage::Kind::kOpponents) {
    PushOpponents(msg, kSayMaxOpponents, &p);
    out.push_back('o');
    AppendDigits(p.value, kOpponentDigits, &out);
  } else if (msg.kind == SayMessage::Kind::kSelf) {
    p.Push(Quant(msg.sender_pos.x, kMaxX, kSaySelfPosStep), Levels(kMaxX, kSaySelfPosStep));
    p.Push(Quant(msg.sender_pos.y, kMaxY, kSaySelfPosStep), Levels(kMaxY, kSaySelfPosStep));
    PushOpponents(msg, kSaySelfMaxOpponents, &p);
    out.push_back('s');
    AppendDigits(p.value, kSelfDigits, &out);
  } else {
    p.Push(Quant(msg.ball_pos.x, kMaxX, kSayPassBallPosStep), Levels(kMaxX, kSayPassBallPosStep));
    p.Push(Quant(msg.ball_pos.y, kMaxY, kSayPassBallPosStep), Levels(kMaxY, kSayPassBallPosStep));
    p.Push(Quant(msg.ball_vel.x, kMaxV, kSayPassBallVelStep), Levels(kMaxV, kSayPassBallVelStep));
    p.Push(Quant(msg.ball_vel.y, kMaxV, kSayPassBallVelStep), Levels(kMaxV, kSayPassBallVelStep));
    p.Push(static_cast<uint64_t>(std::clamp(msg.receiver, 1, 11) - 1), 11);
    p.Push(Quant(msg.target.x, kMaxX, kSayPassTargetStep), Levels(kMaxX, kSayPassTargetStep));
    p.Push(Quant(msg.target.y, kMaxY, kSayPassTargetStep), Levels(kMaxY, kSayPassTargetStep));
    out.push_back('p');
    AppendDigits(p.value, kPassDigits, &out);
  }
  return out;
}

absl::StatusOr<SayMessage> DecodeSay(std::string_view text) {
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
    text = text.substr(1, text.size() - 2);
  }
  if (text.empty()) return absl::InvalidArgumentError("empty say message");
  SayMessage m;
  Unpacker u;
  if (text[0] == 'b' && text.size() == 1 + kBallDigits) {
    if (!ParseDigits(text.substr(1), &u.value)) {
      return absl::InvalidArgumentError("say: bad digit");
    }
    m.kind = SayMessage::Kind::kBall;
    const uint64_t level = u.Pop(kSenderDistLevels);
    m.kick = level == 0;
    m.sender_dist = static_cast<double>(level) * kSaySenderDistStep;
    m.ball_vel.y = Dequant(u.Pop(Levels(kMaxV, kSayBallVelStep)), kMaxV, kSayBallVelStep);
    m.ball_vel.x = Dequant(u.Pop(Levels(kMaxV, kSayBallVelStep)), kMaxV, kSayBallVelStep);
    m.ball_pos.y = Dequant(u.Pop(Levels(kMaxY, kSayBallPosStep)), kMaxY, kSayBallPosStep);
    const uint64_t xq = u.value;
    if (xq >= Levels(kMaxX, kSayBallPosStep)) return absl::InvalidArgumentError("say: range");
    m.ball_pos.x = Dequant(xq, kMaxX, kSayBallPosStep);
    return m;
  }
  if (text[0] == 'p' && text.size() == 1 + kPassDigits) {
    if (!ParseDigits(text.substr(1), &u.value)) {
      return absl::InvalidArgumentError("say: bad digit");
    }
    m.kind = SayMessage::Kind::kPass;
    m.kick = true;
    m.sender_dist = 1.0;
    m.target.y = Dequant(u.Pop(Levels(kMaxY, kSayPassTargetStep)), kMaxY, kSayPassTargetStep);
    m.target.x = Dequant(u.Pop(Levels(kMaxX, kSayPassTargetStep)), kMaxX, kSayPassTargetStep);
    m.receiver = static_cast<int>(u.Pop(11)) + 1;
    m.ball_vel.y = Dequant(u.Pop(Levels(kMaxV, kSayPassBallVelStep)), kMaxV, kSayPassBallVelStep);
    m.ball_vel.x = Dequant(u.Pop(Levels(kMaxV, kSayPassBallVelStep)), kMaxV, kSayPassBallVelStep);
    m.ball_pos.y = Dequant(u.Pop(Levels(kMaxY, kSayPassBallPosStep)), kMaxY, kSayPassBallPosStep);
    const uint64_t xq = u.value;
    if (xq >= Levels(kMaxX, kSayPassBallPosStep)) return absl::InvalidArgumentError("say: range");
    m.ball_pos.x = Dequant(xq, kMaxX, kSayPassBallPosStep);
    return m;
  }
  if (text[0] == 'o' && text.size() == 1 + kOpponentDigits) {
    if (!ParseDigits(text.substr(1), &u.value)) {
      return absl::InvalidArgumentError("say: bad digit");
    }
    m.kind = SayMessage::Kind::kOpponents;
    PopOpponents(kSayMaxOpponents, &u, &m);
    if (u.value != 0) return absl::InvalidArgumentError("say: range");
    return m;
  }
  if (text[0] == 's' && text.size() == 1 + kSelfDigits) {
    if (!ParseDigits(text.substr(1), &u.value)) {
      return absl::InvalidArgumentError("say: bad digit");
    }
    m.kind = SayMessage::Kind::kSelf;
    PopOpponents(kSaySelfMaxOpponents, &u, &m);
    m.sender_pos.y = Dequant(u.Pop(Levels(kMaxY, kSaySelfPosStep)), kMaxY, kSaySelfPosStep);
    const uint64_t xq = u.value;
    if (xq >= Levels(kMaxX, kSaySelfPosStep)) return absl::InvalidArgumentError("say: range");
    m.sender_pos.x = Dequant(xq, kMaxX, kSaySelfPosStep);
    return m;
  }
  return absl::InvalidArgumentError("say: not one of our messages");
}

bool IsValidSayText(std::string_view text) {
  if (text.empty() || text.size() > 10) return false;
  return std::all_of(text.begin(), text.end(),
                     [](char c) { return kAllowed.find(c) != std::string_view::npos; });
}

}  // namespace ss2d
