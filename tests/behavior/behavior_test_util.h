// Helpers for the behavior tests: default match parameters, constructed
// world states, the server's validity rules for a body command, and a
// noise-free one-player simulator built on the physics models.
#ifndef SS2D_TESTS_BEHAVIOR_BEHAVIOR_TEST_UTIL_H_
#define SS2D_TESTS_BEHAVIOR_BEHAVIOR_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <variant>

#include "service/action/player_commands.h"
#include "service/params/match_params.h"
#include "service/physics/ball_model.h"
#include "service/physics/kick_model.h"
#include "service/physics/player_model.h"
#include "service/world/world_state.h"

namespace ss2d::testing_util {

inline MatchParams DefaultParams() {
  MatchParams mp;
  mp.types.push_back(PlayerType{}.Derive(mp.server));
  return mp;
}

inline WorldState PlayOn(int unum, Vector2D self_pos, double body, Vector2D ball,
                         Vector2D ball_vel = Vector2D()) {
  WorldState w;
  w.cycle = 100;
  w.our_side = Side::kLeft;
  w.play_mode = PlayMode{GameMode::kPlayOn, ModeSide::kNone};
  w.self.unum = unum;
  w.self.goalie = unum == 1;
  w.self.pos = self_pos;
  w.self.body = body;
  w.self.localized = true;
  w.self.pos_count = 0;
  w.ball.pos = ball;
  w.ball.vel = ball_vel;
  w.ball.pos_count = 0;
  w.ball.vel_count = 0;
  w.offside_line_x = 52.5;
  w.our_defense_line_x = -40.0;
  w.from_fullstate = true;
  return w;
}

inline PlayerState Player(bool ours, int unum, Vector2D pos, double body = 0.0) {
  PlayerState p;
  p.ours = ours;
  p.unum = unum;
  p.goalie = unum == 1;
  p.pos = pos;
  p.body = body;
  p.pos_count = p.vel_count = p.body_count = 0;
  return p;
}

// The server's rules for the body command in the world's mode.
inline void ExpectValidBody(const PlayerCommands& c, const WorldState& w, const MatchParams& mp) {
  ASSERT_FALSE(std::holds_alternative<std::monostate>(c.body));
  if (std::holds_alternative<MoveCmd>(c.body)) {
    const bool goalie_after_catch =
        w.self.goalie && w.play_mode.side == ModeSide::kOurs &&
        (w.play_mode.mode == GameMode::kFreeKick || w.play_mode.mode == GameMode::kGoalieCatch);
    EXPECT_TRUE(w.play_mode.AllowsMove() || goalie_after_catch);
  }
  if (std::holds_alternative<CatchCmd>(c.body)) {
    EXPECT_TRUE(w.self.goalie);
    EXPECT_TRUE(w.play_mode.CatchAllowed());
  }
  if (const KickCmd* k = std::get_if<KickCmd>(&c.body)) {
    EXPECT_TRUE(w.play_mode.KickAllowed());
    EXPECT_FALSE(w.play_mode.IsTheirSetPlay());
    EXPECT_LE(w.self.pos.Dist(w.ball.pos), mp.Type(w.self.type_id).kickable_area + 1e-9);
    EXPECT_LE(std::abs(k->power), mp.server.max_power + 1e-9);
  }
  if (const DashCmd* d = std::get_if<DashCmd>(&c.body)) {
    EXPECT_GE(d->power, mp.server.min_dash_power);
    EXPECT_LE(d->power, mp.server.max_dash_power);
    EXPECT_LE(std::abs(d->direction), 180.0);
  }
  if (const TurnCmd* t = std::get_if<TurnCmd>(&c.body)) {
    EXPECT_LE(std::abs(t->moment), mp.server.max_moment + 1e-9);
  }
  if (const TackleCmd* t = std::get_if<TackleCmd>(&c.body)) {
    EXPECT_TRUE(w.play_mode.IsPlayOn());
    EXPECT_LE(std::abs(t->direction), 180.0);
  }
  if (c.turn_neck) {
    EXPECT_LE(std::abs(*c.turn_neck), 180.0);
  }
}

// Applies a body command to self and the ball for one noise-free step
// (turns, dashes, kicks; other commands leave the player drifting).
inline void Step(const MatchParams& mp, const BodyCmd& cmd, WorldState* w) {
  const PlayerType& type = mp.Type(w->self.type_id);
  const PlayerModel body(mp.server, type);
  const KickModel kick(mp.server, type);
  const BallModel ball(mp.server);
  BodyKinematics b{w->self.pos, w->self.vel, w->self.body};
  Vector2D accel;
  Vector2D ball_accel;
  if (const TurnCmd* t = std::get_if<TurnCmd>(&cmd)) {
    b = body.StepTurn(b, t->moment);
  } else {
    if (const DashCmd* d = std::get_if<DashCmd>(&cmd)) {
      accel = body.DashAccel(b.body, d->power, d->direction, w->self.effort);
    }
    if (const KickCmd* k = std::get_if<KickCmd>(&cmd)) {
      ball_accel = kick.KickAccel({w->self.pos, w->self.body, w->ball.pos, w->ball.vel},
                                  KickCommand{k->power, k->direction});
    }
    b = body.Step(b, accel);
  }
  const BallKinematics nb = ball.Step({w->ball.pos, w->ball.vel}, ball_accel);
  w->self.pos = b.pos;
  w->self.vel = b.vel;
  w->self.body = b.body;
  w->ball.pos = nb.pos;
  w->ball.vel = nb.vel;
  ++w->cycle;
}

}  // namespace ss2d::testing_util

#endif  // SS2D_TESTS_BEHAVIOR_BEHAVIOR_TEST_UTIL_H_
