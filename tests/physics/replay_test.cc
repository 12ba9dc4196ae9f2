// Replays a real rcssserver 19 recording (tests/data/player_v18_fullstate*)
// against the noise-free models: for every cycle, the state at t plus the
// command the player sent must predict the observed state at t+1 within
// the server's noise (player_rand 0.1 |v|, ball_rand 0.05 |v|, kick_rand).
//
// The recording is one left-side player (type 0) that moves to (-0.5, 0)
// before kick-off, then alternates (dash 80) and (kick 40 0). The reader
// below is deliberately tiny and independent of the proxy's parser.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "service/physics/ball_model.h"
#include "service/physics/collision.h"
#include "service/physics/kick_model.h"
#include "service/physics/player_model.h"

namespace ss2d {
namespace {

struct Snapshot {
  int time = 0;
  std::string pmode;
  Vector2D ball_pos, ball_vel;
  Vector2D pos, vel;
  double body = 0.0;
  StaminaState stamina;
  std::string line;
  // The command the player sent after seeing this state (may be empty).
  std::string command;
  double arg1 = 0.0, arg2 = 0.0;
};

// Reads `n` numbers after `key` in `s`; false if `key` is missing.
bool NumbersAfter(const std::string& s, const std::string& key, int n, double* out) {
  const size_t at = s.find(key);
  if (at == std::string::npos) return false;
  const char* p = s.c_str() + at + key.size();
  for (int i = 0; i < n; ++i) {
    char* end = nullptr;
    out[i] = std::strtod(p, &end);
    if (end == p) return false;
    p = end;
  }
  return true;
}

bool ParseFullstate(const std::string& line, Snapshot* s) {
  const size_t at = line.find("(fullstate ");
  if (at == std::string::npos) return false;
  s->line = line.substr(at);
  double t = 0;
  if (!NumbersAfter(s->line, "(fullstate ", 1, &t)) return false;
  s->time = static_cast<int>(t);
  const size_t pm = s->line.find("(pmode ");
  if (pm == std::string::npos) return false;
  s->pmode = s->line.substr(pm + 7, s->line.find(')', pm) - pm - 7);
  double b[4], p[6], st[4];
  if (!NumbersAfter(s->line, "((b) ", 4, b)) return false;
  if (!NumbersAfter(s->line, "((p l 1 0) ", 6, p)) return false;
  if (!NumbersAfter(s->line, "(stamina ", 4, st)) return false;
  s->ball_pos = Vector2D(b[0], b[1]);
  s->ball_vel = Vector2D(b[2], b[3]);
  s->pos = Vector2D(p[0], p[1]);
  s->vel = Vector2D(p[2], p[3]);
  s->body = p[4];
  s->stamina = {st[0], st[1], st[2], st[3]};
  return true;
}

// The body command (dash/kick/turn/move) of a `player  >> ...` line.
void ParseCommand(const std::string& line, Snapshot* s) {
  for (const char* name : {"(dash ", "(kick ", "(turn ", "(move "}) {
    const size_t at = line.find(name);
    if (at == std::string::npos) continue;
    s->command = std::string(name + 1, std::string(name).size() - 2);
    double a[2] = {0, 0};
    NumbersAfter(line, name, 1, a);
    NumbersAfter(line.substr(at), name, 2, a);
    s->arg1 = a[0];
    s->arg2 = a[1];
    return;
  }
}

std::vector<Snapshot> ReadRecording() {
  std::vector<Snapshot> out;
  std::ifstream in(std::string(SS2D_TEST_DATA_DIR) + "/player_v18_fullstate.annotated.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.find(" player  << (fullstate ") != std::string::npos) {
      Snapshot s;
      if (ParseFullstate(line, &s)) out.push_back(s);
    } else if (line.find(" player  >> ") != std::string::npos && !out.empty() &&
               out.back().command.empty()) {
      ParseCommand(line, &out.back());
    }
  }
  return out;
}

bool Moves(const std::string& pmode) { return pmode == "play_on" || pmode == "kick_off_l"; }

class ReplayTest : public ::testing::Test {
 protected:
  ReplayTest()
      : type_(PlayerType{}.Derive(sp_)),
        ball_(sp_),
        body_(sp_, type_),
        kick_(sp_, type_),
        snaps_(ReadRecording()) {}

  ServerParam sp_;
  PlayerType type_;
  BallModel ball_;
  PlayerModel body_;
  KickModel kick_;
  std::vector<Snapshot> snaps_;
};

TEST_F(ReplayTest, ReaderMatchesPlainRecording) {
  std::ifstream in(std::string(SS2D_TEST_DATA_DIR) + "/player_v18_fullstate.txt");
  std::vector<std::string> plain;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("(fullstate ", 0) == 0) plain.push_back(line);
  }
  ASSERT_EQ(plain.size(), snaps_.size());
  for (size_t i = 0; i < plain.size(); ++i) EXPECT_EQ(plain[i], snaps_[i].line);
  ASSERT_GT(snaps_.size(), 40u);
}

TEST_F(ReplayTest, NextCycleMatchesWithinNoise) {
  int compared = 0, dashes = 0, kicks = 0, collisions = 0;
  for (size_t i = 0; i + 1 < snaps_.size(); ++i) {
    const Snapshot& s = snaps_[i];
    const Snapshot& n = snaps_[i + 1];
    if (!Moves(s.pmode) || !Moves(n.pmode)) continue;
    SCOPED_TRACE("cycle " + std::to_string(s.time) + " " + s.command);
    ++compared;

    // Player: dash (at the start of the step) or drift.
    Vector2D p_accel;
    if (s.command == "dash") {
      p_accel = body_.Dash(s.body, s.arg1, 0.0, s.stamina).accel;
      ++dashes;
    }
    const Vector2D pv = body_.ApplyAccel(s.vel, p_accel);
    Vector2D p_pos = s.pos + pv;
    Vector2D p_vel = pv * type_.player_decay;
    const double p_noise = sp_.player_rand * pv.Length() + 1e-4;

    // Ball: a kick (at receipt, from the state at t) or free motion.
    const KickGeometry g{s.pos, s.body, s.ball_pos, s.ball_vel};
    Vector2D b_accel;
    double k_noise = 0.0;
    if (s.command == "kick" && kick_.Kickable(s.pos, s.ball_pos)) {
      const KickCommand cmd{s.arg1, s.arg2};
      b_accel = kick_.KickAccel(g, cmd);
      k_noise = kick_.MaxKickNoise(g, cmd);
      ++kicks;
    }
    const Vector2D bv = ball_.ApplyAccel(s.ball_vel, b_accel);
    const Vector2D b_pos = s.ball_pos + bv;
    const Vector2D b_vel = bv * sp_.ball_decay;
    const double b_noise = k_noise + sp_.ball_rand * (bv.Length() + k_noise) + 1e-4;

    // Collision (kick-off: only the player is pushed off the ball).
    std::vector<CollisionObject> objs(2);
    objs[0] = {b_pos, b_vel, sp_.ball_size, true, false};
    objs[1] = {p_pos, p_vel, type_.player_size, false, false};
    const bool play_on = s.pmode == "play_on";
    if (ResolveCollisions(objs, play_on)) {
      ++collisions;
      ASSERT_FALSE(play_on) << "unexpected play_on collision in this recording";
      // The pushed player sits exactly on the ball's circle; the direction
      // depends on the noise, so only the distance and speed are exact.
      EXPECT_NEAR(n.pos.Dist(n.ball_pos), sp_.ball_size + type_.player_size, 1e-5);
      EXPECT_NEAR(n.vel.Length(), objs[1].vel.Length(), 0.1 * type_.player_decay * p_noise + 1e-5);
      EXPECT_LT(n.vel.Dot(pv), 0.0);  // bounced back
    } else {
      EXPECT_LE(n.pos.Dist(p_pos), p_noise) << n.line;
      EXPECT_LE(n.vel.Dist(p_vel), type_.player_decay * p_noise) << n.line;
    }
    EXPECT_LE(n.ball_pos.Dist(b_pos), b_noise) << n.line;
    EXPECT_LE(n.ball_vel.Dist(b_vel), sp_.ball_decay * b_noise) << n.line;

    // Stamina: the dash cost then the end-of-step recovery, exactly.
    StaminaState st = s.stamina;
    if (s.command == "dash")
      st = body_.StepStaminaDash(st, s.arg1);
    else
      st = body_.UpdateStamina(st);
    EXPECT_NEAR(n.stamina.stamina, st.stamina, 1e-3);
    EXPECT_NEAR(n.stamina.effort, st.effort, 1e-9);
    EXPECT_NEAR(n.stamina.recovery, st.recovery, 1e-9);
    EXPECT_NEAR(n.stamina.capacity, st.capacity, 1.0);  // printed with 6 digits
  }
  EXPECT_GE(compared, 30);
  EXPECT_GE(dashes, 15);
  EXPECT_GE(kicks, 1);  // the kick-off kick (the double touch ends play_on)
  EXPECT_EQ(collisions, 1);
}

// The noise bound is tight enough to matter: the kick at kick-off is
// reproduced far more closely than a kick of a different power would be.
TEST_F(ReplayTest, KickOffKickIsReproduced) {
  for (size_t i = 0; i + 1 < snaps_.size(); ++i) {
    const Snapshot& s = snaps_[i];
    if (s.command != "kick" || !kick_.Kickable(s.pos, s.ball_pos)) continue;
    const Snapshot& n = snaps_[i + 1];
    const KickGeometry g{s.pos, s.body, s.ball_pos, s.ball_vel};
    const Vector2D v = kick_.BallVelAfterKick(g, {s.arg1, s.arg2});
    const double tol = kick_.MaxKickNoise(g, {s.arg1, s.arg2}) + sp_.ball_rand * v.Length();
    EXPECT_LE(n.ball_pos.Dist(s.ball_pos + v), tol);
    const Vector2D wrong = kick_.BallVelAfterKick(g, {s.arg1 + 10.0, s.arg2});
    EXPECT_GT(n.ball_pos.Dist(s.ball_pos + wrong), tol);
    return;
  }
  FAIL() << "no kickable kick in the recording";
}

}  // namespace
}  // namespace ss2d
