// Replays 120 play_on cycles of one of our own full matches against
// helios-base (rcssserver 19, SS2D 0-13 HELIOS at commit 489e897, cycles
// 4760-4880): the .rcg shows (every player's and the ball's true state,
// tests/data/rcg/ss2d_vs_helios_play_on_4760.rcg) and every body command
// the server received in those cycles (the .rcl's Recv lines reduced to
// "cycle<TAB>player<TAB>commands", ..._4760.rcl). From show t and the
// commands of cycle t, the noise-free models must predict show t+1 within
// the server's noise model (rcssserver.md section 3):
//   ball:   kick at the start of the step (KickModel, the kicker's
//           heterogeneous type; noise kick_rand, MaxKickNoise), then
//           pos += vel + noise, |noise_axis| <= ball_rand |vel|;
//   player: dash with power, direction and the show's effort (PlayerModel),
//           speed cap, then pos += vel + noise, |noise_axis| <= player_rand
//           |vel|; turns and no command only drift.
// Steps where a collision is possible (a player's or the ball's next
// position within reach of another object), tackles, several kickers on
// one ball, or a ball near the goal posts are left out, and counted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "service/physics/ball_model.h"
#include "service/physics/kick_model.h"
#include "service/physics/player_model.h"
#include "tools/intercept_eval.h"
#include "tools/rcg_reader.h"

namespace ss2d {
namespace {

constexpr char kRcg[] = "/rcg/ss2d_vs_helios_play_on_4760.rcg";
constexpr char kRcl[] = "/rcg/ss2d_vs_helios_play_on_4760.rcl";
constexpr double kSqrt2 = 1.41421356237;
// The .rcg prints 4 decimals.
constexpr double kPrint = 2e-4;

struct Command {
  std::string name;  // dash, kick, turn, tackle, catch, move
  double a = 0.0;
  double b = 0.0;
  bool has_b = false;
};

// (cycle, "l"/"r" + unum) -> the body command of that cycle.
using Commands = std::map<std::pair<int, std::string>, Command>;

Commands ReadCommands(const std::string& path, const std::string& left, const std::string& right) {
  Commands out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    int cycle = 0;
    std::string who, cmds;
    if (!(ls >> cycle >> who) || !std::getline(ls >> std::ws, cmds)) continue;
    const size_t us = who.rfind('_');
    if (us == std::string::npos) continue;
    const std::string team = who.substr(0, us);
    const char side = team == left ? 'l' : team == right ? 'r' : '?';
    if (side == '?') continue;
    const std::string key = std::string(1, side) + who.substr(us + 1);
    // The first body command of the cycle (the server takes one).
    if (cmds.size() < 3 || cmds[0] != '(') continue;
    std::istringstream cs(cmds.substr(1, cmds.find(')') - 1));
    Command c;
    cs >> c.name >> c.a;
    c.has_b = static_cast<bool>(cs >> c.b);
    out.emplace(std::make_pair(cycle, key), c);
  }
  return out;
}

std::string Key(const rcg::Player& p) { return std::string(1, p.side) + std::to_string(p.unum); }

class MatchReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string dir = SS2D_TEST_DATA_DIR;
    absl::StatusOr<rcg::Log> log = rcg::ReadRcgFile(dir + kRcg);
    ASSERT_TRUE(log.ok()) << log.status();
    log_ = *std::move(log);
    params_ = intercept_eval::ParamsFromLog(log_);
    commands_ = ReadCommands(dir + kRcl, "SS2D", "HELIOS");
  }

  // Whether anything else is within `reach` of `pos` at show `s`.
  static bool Crowded(const rcg::Show& s, const rcg::Player* self, const Vector2D& pos,
                      double reach, bool with_ball) {
    if (with_ball && pos.Dist(Vector2D(s.ball.x, s.ball.y)) < reach) return true;
    for (const rcg::Player& q : s.players) {
      if (&q == self || !q.on_field()) continue;
      if (pos.Dist(Vector2D(q.x, q.y)) < reach) return true;
    }
    return false;
  }

  rcg::Log log_;
  MatchParams params_;
  Commands commands_;
};

TEST_F(MatchReplayTest, DataCoversTheWindow) {
  ASSERT_EQ(log_.shows.size(), 121u);
  EXPECT_EQ(log_.shows.front().cycle, 4760);
  EXPECT_EQ(log_.shows.back().cycle, 4880);
  EXPECT_EQ(log_.player_types.size(), 18u);
  EXPECT_GT(commands_.size(), 2000u);
}

TEST_F(MatchReplayTest, BallNextCycleWithinNoise) {
  const ServerParam& sp = params_.server;
  const BallModel ball(sp);
  int free_steps = 0, kicks = 0, skipped = 0;
  for (size_t i = 0; i + 1 < log_.shows.size(); ++i) {
    const rcg::Show& s = log_.shows[i];
    const rcg::Show& n = log_.shows[i + 1];
    ASSERT_EQ(n.cycle, s.cycle + 1);
    const Vector2D bpos(s.ball.x, s.ball.y), bvel(s.ball.vx, s.ball.vy);
    // Who kicked (kickable at t) or tackled/caught this cycle.
    int kickers = 0, others = 0;
    const rcg::Player* kicker = nullptr;
    Command kick;
    for (const rcg::Player& p : s.players) {
      auto it = commands_.find({s.cycle, Key(p)});
      if (it == commands_.end()) continue;
      const Command& c = it->second;
      const KickModel km(sp, params_.Type(p.type));
      if (c.name == "kick" && km.Kickable(Vector2D(p.x, p.y), bpos)) {
        ++kickers;
        kicker = &p;
        kick = c;
      } else if (c.name == "tackle" || c.name == "catch") {
        ++others;
      }
    }
    Vector2D accel;
    double noise = 0.0;
    if (kickers == 1) {
      const KickModel km(sp, params_.Type(kicker->type));
      const KickGeometry g{Vector2D(kicker->x, kicker->y), kicker->body, bpos, bvel};
      const KickCommand cmd{kick.a, kick.b};
      accel = km.KickAccel(g, cmd);
      noise = km.MaxKickNoise(g, cmd);
    }
    const Vector2D v = ball.ApplyAccel(bvel, accel);
    const Vector2D predicted = bpos + v;
    // A collision with a player at t+1 (the ball bounces back), or posts.
    const bool crowded = Crowded(n, nullptr, Vector2D(n.ball.x, n.ball.y), 1.0, false) ||
                         Crowded(n, nullptr, predicted, 1.0, false);
    const bool posts = std::fabs(predicted.x) > 50.0 && std::fabs(predicted.y) < 10.0;
    if (kickers > 1 || others > 0 || posts || (crowded && kickers == 0)) {
      ++skipped;
      continue;
    }
    if (crowded) {
      ++skipped;
      continue;
    }
    SCOPED_TRACE("cycle " + std::to_string(s.cycle) + (kickers ? " kick" : " free"));
    const double tol = noise + kSqrt2 * sp.ball_rand * (v.Length() + noise) + kPrint;
    const Vector2D npos(n.ball.x, n.ball.y), nvel(n.ball.vx, n.ball.vy);
    EXPECT_LE(npos.Dist(predicted), tol);
    EXPECT_LE(nvel.Dist(v * sp.ball_decay), sp.ball_decay * tol + kPrint);
    (kickers ? kicks : free_steps) += 1;
  }
  // Enough of both kinds are compared, and the window is mostly usable.
  EXPECT_GE(free_steps, 40);
  EXPECT_GE(kicks, 10);  // 12 in this window (kicks next to another player are left out)
  EXPECT_LE(skipped, 60);
}

// The kick noise bound is tight enough to matter: a kick with 15 more
// power or a 20 degree different direction is outside it for most kicks.
TEST_F(MatchReplayTest, KicksAreDistinguishable) {
  const ServerParam& sp = params_.server;
  const BallModel ball(sp);
  int kicks = 0, power_off = 0, dir_off = 0;
  for (size_t i = 0; i + 1 < log_.shows.size(); ++i) {
    const rcg::Show& s = log_.shows[i];
    const rcg::Show& n = log_.shows[i + 1];
    const Vector2D bpos(s.ball.x, s.ball.y), bvel(s.ball.vx, s.ball.vy);
    for (const rcg::Player& p : s.players) {
      auto it = commands_.find({s.cycle, Key(p)});
      if (it == commands_.end() || it->second.name != "kick") continue;
      const KickModel km(sp, params_.Type(p.type));
      if (!km.Kickable(Vector2D(p.x, p.y), bpos)) continue;
      if (Crowded(n, nullptr, Vector2D(n.ball.x, n.ball.y), 1.0, false)) continue;
      const KickGeometry g{Vector2D(p.x, p.y), p.body, bpos, bvel};
      const KickCommand cmd{it->second.a, it->second.b};
      const Vector2D v = ball.ApplyAccel(bvel, km.KickAccel(g, cmd));
      if (km.KickAccel(g, cmd).Length() < 0.3) continue;  // too weak to tell
      const double noise = km.MaxKickNoise(g, cmd);
      const double tol = noise + kSqrt2 * sp.ball_rand * (v.Length() + noise) + kPrint;
      const Vector2D npos(n.ball.x, n.ball.y);
      ++kicks;
      const KickCommand stronger{std::min(100.0, cmd.power + 15.0), cmd.dir};
      const KickCommand weaker{std::max(0.0, cmd.power - 15.0), cmd.dir};
      const KickCommand& other = cmd.power > 85.0 ? weaker : stronger;
      if (npos.Dist(bpos + ball.ApplyAccel(bvel, km.KickAccel(g, other))) > tol) ++power_off;
      const KickCommand turned{cmd.power, cmd.dir + 20.0};
      if (npos.Dist(bpos + ball.ApplyAccel(bvel, km.KickAccel(g, turned))) > tol) ++dir_off;
    }
  }
  ASSERT_GE(kicks, 10);
  EXPECT_GE(power_off, kicks * 6 / 10);
  EXPECT_GE(dir_off, kicks * 8 / 10);
}

TEST_F(MatchReplayTest, PlayersNextCycleWithinNoise) {
  const ServerParam& sp = params_.server;
  int dashes = 0, side_dashes = 0, back_dashes = 0, drifts = 0, skipped = 0;
  for (size_t i = 0; i + 1 < log_.shows.size(); ++i) {
    const rcg::Show& s = log_.shows[i];
    const rcg::Show& n = log_.shows[i + 1];
    for (const rcg::Player& p : s.players) {
      const rcg::Player* q = n.Find(p.side, p.unum);
      if (q == nullptr || !p.on_field()) continue;
      const PlayerType& type = params_.Type(p.type);
      const PlayerModel model(sp, type);
      auto it = commands_.find({s.cycle, Key(p)});
      const Command* c = it == commands_.end() ? nullptr : &it->second;
      const bool frozen = (p.state & (rcg::kStateTackle | rcg::kStateFoulCharged)) != 0;
      Vector2D accel;
      if (c != nullptr && c->name == "dash" && !frozen) {
        StaminaState st{p.stamina, p.effort, p.recovery, p.capacity};
        accel = model.Dash(p.body, c->a, c->has_b ? c->b : 0.0, st).accel;
      } else if (c != nullptr && c->name != "turn") {
        ++skipped;  // kick / tackle / catch / move: no dash this cycle
        continue;
      }
      const Vector2D v = model.ApplyAccel(Vector2D(p.vx, p.vy), accel);
      const Vector2D predicted = Vector2D(p.x, p.y) + v;
      const double reach = type.player_size * 2.0 + 0.5;
      if (Crowded(n, q, Vector2D(q->x, q->y), reach, true) ||
          Crowded(n, q, predicted, reach, true)) {
        ++skipped;
        continue;
      }
      SCOPED_TRACE("cycle " + std::to_string(s.cycle) + " " + Key(p) +
                   (c != nullptr ? " " + c->name : " none"));
      const double tol = kSqrt2 * sp.player_rand * v.Length() + kPrint;
      EXPECT_LE(Vector2D(q->x, q->y).Dist(predicted), tol);
      EXPECT_LE(Vector2D(q->vx, q->vy).Dist(v * type.player_decay),
                type.player_decay * tol + kPrint);
      if (c != nullptr && c->name == "dash") {
        ++dashes;
        const double dir = c->has_b ? std::fabs(c->b) : 0.0;
        if (dir > 30.0 && dir < 150.0) ++side_dashes;
        if (c->a < 0.0 || dir >= 150.0) ++back_dashes;
      } else {
        ++drifts;
      }
    }
  }
  EXPECT_GE(dashes, 1000);
  EXPECT_GE(side_dashes, 20);
  EXPECT_GE(drifts, 200);
  EXPECT_LE(skipped, dashes);
  RecordProperty("back_dashes", back_dashes);
}

}  // namespace
}  // namespace ss2d
