#include "service/behavior/skills/say_policy.h"

#include <algorithm>
#include <array>
#include <cstddef>

#include "service/physics/intercept_table.h"
#include "service/world/perception/say_codec.h"

namespace ss2d {

namespace {

// The numbered opponents seen this cycle within `max_dist` of self, the
// nearest to `key` first, into `out`; returns how many.
size_t SeenOpponentsNearest(const WorldState& w, double max_dist, const Vector2D& key,
                            std::array<const PlayerState*, 11>* out) {
  size_t n = 0;
  for (const PlayerState& o : w.opponents) {
    if (n == out->size()) break;
    if (o.pos_count == 0 && o.unum >= 1 && o.unum <= 11 && o.pos.Dist(w.self.pos) <= max_dist) {
      (*out)[n++] = &o;
    }
  }
  std::sort(out->begin(), out->begin() + static_cast<std::ptrdiff_t>(n),
            [&](const PlayerState* a, const PlayerState* b) {
              return a->pos.Dist(key) < b->pos.Dist(key);
            });
  return n;
}

std::optional<std::string> SayOpponents(const WorldState& w, const ServerParam& sp,
                                        double self_ball_dist, const SayOptions& options) {
  if (self_ball_dist < options.opponent_quiet_ball_dist) return std::nullopt;
  for (const PlayerState& t : w.teammates) {
    if (t.pos_count <= 2 && t.pos.Dist(w.ball.pos) < options.opponent_quiet_ball_dist) {
      return std::nullopt;
    }
  }
  // Seen this cycle, numbered, near self; the nearest to our goal first.
  std::array<const PlayerState*, 11> seen{};
  const size_t n = SeenOpponentsNearest(w, options.opponent_max_dist,
                                        Vector2D(-sp.pitch_length * 0.5, 0.0), &seen);
  if (n == 0) return std::nullopt;
  SayMessage msg;
  msg.kind = SayMessage::Kind::kOpponents;
  msg.num_opponents = static_cast<int>(std::min<size_t>(n, kSayMaxOpponents));
  for (int i = 0; i < msg.num_opponents; ++i) {
    msg.opponents[static_cast<size_t>(i)] = {seen[static_cast<size_t>(i)]->unum,
                                             seen[static_cast<size_t>(i)]->pos};
  }
  return EncodeSay(msg);
}

// The teammate (seen within `max_count` cycles) at the ball: within
// `dist` of it and the nearest of us; nullptr when none is.
const PlayerState* TeammateAtBall(const WorldState& w, double dist, int max_count) {
  const PlayerState* best = nullptr;
  double best_d = dist;
  for (const PlayerState& t : w.teammates) {
    if (t.unum <= 0 || t.pos_count > max_count) continue;
    const double d = t.pos.Dist(w.ball.pos);
    if (d < best_d) {
      best_d = d;
      best = &t;
    }
  }
  if (best != nullptr && w.self.pos.Dist(w.ball.pos) <= best_d) return nullptr;
  return best;
}

// Self says the ball this cycle when nothing else is said: it sees the
// ball now, within max_ball_dist (`mine` is its distance), on an interval
// cycle, and no teammate it knows is nearer the ball.
bool SaysBall(const WorldState& w, double mine, const SayOptions& options) {
  if (w.ball.pos_count > 0 || mine > options.max_ball_dist) return false;
  if (options.interval > 1 && w.cycle % options.interval != 0) return false;
  for (const PlayerState& t : w.teammates) {
    if (t.pos_count <= 2 && t.pos.Dist(w.ball.pos) < mine) return false;
  }
  return true;
}

// The point a self report is about: the ball, while a teammate has it at
// his feet; with self_report_near_ball also where a teammate (not self)
// receives a ball no opponent reaches before him. nullopt: no report.
std::optional<Vector2D> SelfReportFocus(const DecisionContext& ctx, double self_ball_dist,
                                        const SayOptions& options) {
  const WorldState& w = ctx.world();
  if (TeammateAtBall(w, options.opponent_quiet_ball_dist, 2) != nullptr) return w.ball.pos;
  if (!options.self_report_near_ball) return std::nullopt;
  const InterceptTable& it = ctx.intercept();
  const int idx = it.fastest_teammate();
  if (idx < 0 || it.teammate_cycles() >= it.opponent_cycles() ||
      it.teammate_cycles() >= it.self_cycles()) {
    return std::nullopt;
  }
  const PlayerState& receiver = w.teammates[static_cast<size_t>(idx)];
  if (receiver.unum <= 0 || receiver.pos_count > 2) return std::nullopt;
  // Self would say the ball: its message serves the receiver more.
  if (SaysBall(w, self_ball_dist, options)) return std::nullopt;
  return it.teammates()[static_cast<size_t>(idx)].ball_pos;
}

std::optional<std::string> SaySelf(const DecisionContext& ctx, double self_ball_dist,
                                   const SayOptions& options) {
  const WorldState& w = ctx.world();
  if (self_ball_dist < options.opponent_quiet_ball_dist) return std::nullopt;
  const std::optional<Vector2D> focus = SelfReportFocus(ctx, self_ball_dist, options);
  if (!focus || w.self.pos.Dist(*focus) > options.self_report_dist) return std::nullopt;
  SayMessage msg;
  msg.kind = SayMessage::Kind::kSelf;
  msg.sender_pos = w.self.pos;
  // The numbered opponents seen now, nearest to the focus (or self) first.
  std::array<const PlayerState*, 11> seen{};
  const size_t n = SeenOpponentsNearest(w, options.opponent_max_dist,
                                        options.self_report_near_ball ? *focus : w.self.pos, &seen);
  msg.num_opponents = static_cast<int>(std::min<size_t>(n, kSaySelfMaxOpponents));
  for (int i = 0; i < msg.num_opponents; ++i) {
    msg.opponents[static_cast<size_t>(i)] = {seen[static_cast<size_t>(i)]->unum,
                                             seen[static_cast<size_t>(i)]->pos};
  }
  return EncodeSay(msg);
}

}  // namespace

std::optional<int> DecideAttention(const DecisionContext& ctx, const SayOptions& options) {
  if (!options.attend_ball_holder) return std::nullopt;
  const PlayerState* holder = TeammateAtBall(ctx.world(), options.opponent_quiet_ball_dist, 3);
  return holder != nullptr ? holder->unum : 0;
}

std::optional<std::string> DecideSay(const DecisionContext& ctx,
                                     const std::optional<KickReport>& kick,
                                     const SayOptions& options) {
  const WorldState& w = ctx.world();
  SayMessage msg;
  msg.ball_pos = w.ball.pos;
  if (kick) {
    msg.ball_vel = kick->ball_vel_after;
    msg.kick = true;
    if (kick->receiver > 0) {
      msg.kind = SayMessage::Kind::kPass;
      msg.receiver = kick->receiver;
      msg.target = kick->target;
    }
    return EncodeSay(msg);
  }
  const double mine = w.self.pos.Dist(w.ball.pos);
  if (options.self_report_dist > 0.0) {
    if (std::optional<std::string> said = SaySelf(ctx, mine, options)) return said;
  }
  if (options.opponent_interval > 0 && w.cycle % options.opponent_interval == 0) {
    return SayOpponents(w, ctx.sp(), mine, options);
  }
  if (!SaysBall(w, mine, options)) return std::nullopt;
  msg.ball_vel = w.ball.vel;
  msg.sender_dist = mine;
  return EncodeSay(msg);
}

}  // namespace ss2d
