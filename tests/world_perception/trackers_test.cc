#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "service/world/perception/ball_tracker.h"
#include "service/world/perception/perception_world_model.h"
#include "service/world/perception/player_tracker.h"
#include "service/world/perception/say_codec.h"
#include "service/world/perception/self_localizer.h"
#include "service/world/perception/world_trace.h"
#include "tests/world_perception/see_synth.h"

namespace ss2d {
namespace {

using testing::Mover;
using testing::Pose;
using testing::SeeSynth;

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1))];
}

TEST(BallTrackerTest, PositionAndVelocityFromRandomSees) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> ux(-50, 50), uy(-32, 32), ua(-180, 180), ur(0.5, 35),
      uv(-2.5, 2.5), usv(-0.6, 0.6);
  SeeSynth synth;
  SelfLocalizer loc;
  ServerParam sp;
  std::vector<double> pos_rel_err, vel_err;
  double worst_bound_ratio = 0.0, worst_vel_ratio = 0.0;
  for (int i = 0; i < 2000; ++i) {
    Pose p;
    p.pos = {ux(rng), uy(rng)};
    p.body = ua(rng);
    p.vel = {usv(rng), usv(rng)};
    Mover ball;
    const double d = ur(rng);
    ball.pos =
        p.pos + Vector2D::Polar(d, p.face() + std::uniform_real_distribution<double>(-55, 55)(rng));
    ball.vel = {uv(rng), uv(rng)};
    brain::v1::See see = synth.Make(p);
    ASSERT_TRUE(synth.AddBall(p, ball, &see));
    absl::StatusOr<SelfPose> pose = loc.Localize(see);
    ASSERT_TRUE(pose.ok());
    BallTracker bt;
    // The self velocity comes from sense_body (0.01 rounding, truncated dir).
    bt.OnSee(see.ball(), pose->pos, pose->face, p.vel, sp);
    const double err = bt.state().pos.Dist(ball.pos);
    pos_rel_err.push_back(err / d);
    // Quantization bound: 5% in log space for the ball (q = 0.1), 0.05 m
    // rounding, 0.5 deg direction, plus the self error (~0.5 m).
    worst_bound_ratio = std::max(worst_bound_ratio, err / (0.052 * d + 0.009 * d + 0.6));
    if (d < 20.0) {
      const double ve = bt.state().vel.Dist(ball.vel);
      vel_err.push_back(ve);
      // DistChg = noisy_dist * Quantize(v_r / d, 0.02): +-0.01 d, plus the
      // distance error (5% + 0.05 m rounding) scaling v_rel; DirChg: 0.1 deg
      // steps (~0.001 d);
      // plus the face error rotating the whole relative velocity.
      const double v_rel = (ball.vel - p.vel).Length();
      const double ratio = ve / (0.012 * d + (0.06 + 0.05 / d) * v_rel + 0.05);
      if (ratio > 1.0 && std::getenv("SS2D_DEBUG") != nullptr) {
        std::printf(
            "vel err %.3f d %.2f v_rel %.2f est (%.3f %.3f) true (%.3f %.3f) dc %.3f ac %.2f\n", ve,
            d, v_rel, bt.state().vel.x, bt.state().vel.y, ball.vel.x, ball.vel.y,
            see.ball().dist_change(), see.ball().dir_change());
      }
      worst_vel_ratio = std::max(worst_vel_ratio, ratio);
    }
  }
  std::printf("ball: rel pos err p50 %.4f p95 %.4f; vel err p95 %.3f max %.3f\n",
              Percentile(pos_rel_err, 0.5), Percentile(pos_rel_err, 0.95),
              Percentile(vel_err, 0.95), Percentile(vel_err, 1.0));
  EXPECT_LT(worst_bound_ratio, 1.0);
  EXPECT_LT(Percentile(pos_rel_err, 0.95), 0.055);
  EXPECT_LT(worst_vel_ratio, 1.0);
  EXPECT_LT(Percentile(vel_err, 0.95), 0.25);
}

TEST(BallTrackerTest, OwnKickIsPredictedAndACloseSeeWithoutVelocityKeepsIt) {
  ServerParam sp;
  const PlayerType type;
  const KickModel model(sp, type);
  BallTracker bt;
  brain::v1::SeenBall b;
  b.set_in_view(true);
  b.set_distance(0.6);
  b.set_direction(0.0);
  b.set_dist_change(0.0);
  b.set_dir_change(0.0);
  bt.OnSee(b, {0, 0}, 0.0, {}, sp);
  ASSERT_NEAR(bt.state().vel.Length(), 0.0, 1e-6);
  // Kick straight ahead at full power: the expected velocity, then the move.
  const KickCommand cmd{100.0, 0.0};
  const KickGeometry g{{0, 0}, 0.0, bt.state().pos, bt.state().vel};
  const Vector2D expected = model.BallVelAfterKick(g, cmd);
  ASSERT_GT(expected.x, 1.0);
  bt.OnOwnKick(model, {0, 0}, 0.0, cmd);
  bt.Predict(sp, true);
  EXPECT_NEAR(bt.state().vel.x, expected.x * sp.ball_decay, 0.02);
  EXPECT_NEAR(bt.state().pos.x, 0.6 + expected.x, 0.02);
  // A close see outside the view cone gives the position only: the kicked
  // velocity stays.
  brain::v1::SeenBall close;
  close.set_in_view(false);
  close.set_distance(0.6 + expected.x);
  close.set_direction(0.0);
  bt.OnSee(close, {0, 0}, 0.0, {}, sp);
  EXPECT_NEAR(bt.state().vel.x, expected.x * sp.ball_decay, 0.1);
  // A ball out of reach is not kicked.
  BallTracker far;
  b.set_distance(5.0);
  far.OnSee(b, {0, 0}, 0.0, {}, sp);
  far.OnOwnKick(model, {0, 0}, 0.0, cmd);
  EXPECT_NEAR(far.state().vel.Length(), 0.0, 1e-6);
}

TEST(BallTrackerTest, CollisionWithUsPushesTheBallOutAndReversesIt) {
  ServerParam sp;
  BallTracker bt;
  brain::v1::SeenBall b;
  b.set_in_view(true);
  b.set_distance(2.0);
  b.set_direction(0.0);
  b.set_dist_change(-1.5);
  b.set_dir_change(0.0);
  bt.OnSee(b, {0, 0}, 0.0, {}, sp);
  bt.Predict(sp, true);  // predicted through us: x 0.5, vel -1.41
  ASSERT_LT(bt.state().pos.x, 0.6);
  bt.OnCollision({0, 0}, 0.385);
  EXPECT_NEAR(bt.state().pos.x, 0.385, 1e-6);
  EXPECT_NEAR(bt.state().vel.x, 0.141, 1e-3);
}

TEST(BallTrackerTest, PredictsWithDecayAndAges) {
  ServerParam sp;
  BallTracker bt;
  brain::v1::SeenBall b;
  b.set_in_view(true);
  b.set_distance(10.0);
  b.set_direction(0.0);
  b.set_dist_change(1.0);
  b.set_dir_change(0.0);
  bt.OnSee(b, {0, 0}, 0.0, {}, sp);
  EXPECT_NEAR(bt.state().pos.x, 10.0, 1e-9);
  EXPECT_NEAR(bt.state().vel.x, 1.0, 1e-9);
  bt.Predict(sp, true);
  EXPECT_NEAR(bt.state().pos.x, 11.0, 1e-9);
  EXPECT_NEAR(bt.state().vel.x, 0.94, 1e-9);
  EXPECT_EQ(bt.state().pos_count, 1);
  // A heard report is older than our 1-cycle-old estimate: ignored.
  bt.OnHeard({0, 0}, {0, 0}, 1, sp);
  EXPECT_NEAR(bt.state().pos.x, 11.0, 1e-9);
  // A kick report is not: our estimate predates the kick.
  {
    BallTracker kicked = bt;
    kicked.OnHeard({10.5, 0}, {-2.0, 1.0}, 1, sp, 0.0, /*kick=*/true);
    EXPECT_NEAR(kicked.state().pos.x, 8.5, 1e-9);
    EXPECT_NEAR(kicked.state().pos.y, 1.0, 1e-9);
    EXPECT_NEAR(kicked.state().vel.x, -2.0 * 0.94, 1e-9);
    EXPECT_EQ(kicked.state().pos_count, 1);
  }
  for (int i = 0; i < 5; ++i) bt.Predict(sp, true);
  bt.OnHeard({5, 5}, {1, 0}, 1, sp);
  EXPECT_NEAR(bt.state().pos.x, 6.0, 1e-9);
  EXPECT_EQ(bt.state().pos_count, 2);
  // Close-by (B): position only, velocity re-estimated from the last sees.
  brain::v1::SeenBall close;
  close.set_in_view(false);
  close.set_distance(0.7);
  close.set_direction(-90.0);
  bt.OnSee(close, {0, 0}, 0.0, {}, sp);
  EXPECT_NEAR(bt.state().pos.y, -0.7, 1e-9);
  EXPECT_EQ(bt.state().pos_count, 0);
}

class PlayerTrackerTest : public ::testing::Test {
 protected:
  SeeSynth synth_;
  ServerParam sp_;
  PlayerTracker tracker_;
  Pose me_;
  void SetUp() override {
    tracker_.Reset("Us", 4);
    me_.pos = {0, 0};
    me_.body = 0;
  }
  const PlayerState* Find(const std::vector<PlayerState>& ps, int unum) {
    for (const PlayerState& p : ps) {
      if (p.unum == unum) return &p;
    }
    return nullptr;
  }
};

TEST_F(PlayerTrackerTest, UnnamedPlayersMatchPredictedTracks) {
  brain::v1::See s1;
  synth_.AddPlayer(me_, {{10, 0}, {0.3, 0}}, "\"Them\"", 5, true, 0, &s1);
  synth_.AddPlayer(me_, {{12, 8}, {}}, "\"Them\"", 7, true, 90, &s1);
  synth_.AddPlayer(me_, {{8, -5}, {}}, "\"Us\"", 9, true, 180, &s1);
  tracker_.OnSee(s1, me_.pos, 0.0, {}, 120.0, sp_);
  ASSERT_EQ(tracker_.opponents().size(), 2u);
  ASSERT_EQ(tracker_.teammates().size(), 1u);
  EXPECT_NEAR(Find(tracker_.opponents(), 7)->body, 90.0, 1.0);

  // Two steps later they moved a little; now seen from far without unum.
  tracker_.Predict(sp_, true);
  tracker_.Predict(sp_, true);
  brain::v1::See s2;
  synth_.AddPlayer(me_, {{10.6, 0.4}, {}}, "\"Them\"", 5, false, 0, &s2);
  synth_.AddPlayer(me_, {{12.5, 7.0}, {}}, "\"Them\"", 7, false, 0, &s2);
  synth_.AddPlayer(me_, {{40, 20}, {}}, "\"Them\"", 0, false, 0, &s2);
  synth_.AddPlayer(me_, {{8.4, -5.5}, {}}, "\"Us\"", 9, false, 0, &s2);
  tracker_.OnSee(s2, me_.pos, 0.0, {}, 120.0, sp_);
  ASSERT_EQ(tracker_.opponents().size(), 3u);
  const PlayerState* five = Find(tracker_.opponents(), 5);
  const PlayerState* seven = Find(tracker_.opponents(), 7);
  const PlayerState* anon = Find(tracker_.opponents(), 0);
  ASSERT_NE(five, nullptr);
  ASSERT_NE(seven, nullptr);
  ASSERT_NE(anon, nullptr);
  EXPECT_LT(five->pos.Dist({10.6, 0.4}), 0.8);
  EXPECT_LT(seven->pos.Dist({12.5, 7.0}), 0.8);
  EXPECT_EQ(five->pos_count, 0);
  EXPECT_LT(anon->pos.Dist({40, 20}), 3.0);
  EXPECT_FALSE(anon->ours);
  ASSERT_EQ(tracker_.teammates().size(), 1u);
  EXPECT_EQ(tracker_.teammates()[0].unum, 9);
  EXPECT_TRUE(tracker_.teammates()[0].ours);
}

TEST_F(PlayerTrackerTest, NamedSightingAdoptsAnonymousTrack) {
  brain::v1::See s1;
  synth_.AddPlayer(me_, {{30, 0}, {}}, "Them", 0, false, 0, &s1);
  tracker_.OnSee(s1, me_.pos, 0.0, {}, 120.0, sp_);
  ASSERT_EQ(tracker_.opponents().size(), 1u);
  EXPECT_EQ(tracker_.opponents()[0].unum, 0);
  tracker_.Predict(sp_, true);
  brain::v1::See s2;
  synth_.AddPlayer(me_, {{29, 0.5}, {}}, "Them", 3, true, 0, &s2);
  tracker_.OnSee(s2, me_.pos, 0.0, {}, 120.0, sp_);
  ASSERT_EQ(tracker_.opponents().size(), 1u);
  EXPECT_EQ(tracker_.opponents()[0].unum, 3);
}

TEST_F(PlayerTrackerTest, LookedAtAndNotThereIsDropped) {
  brain::v1::See s1;
  synth_.AddPlayer(me_, {{10, 0}, {}}, "Them", 5, true, 0, &s1);
  synth_.AddPlayer(me_, {{-10, 0}, {}}, "Them", 6, true, 0, &s1);  // behind
  tracker_.OnSee(s1, me_.pos, 0.0, {}, 360.0, sp_);
  ASSERT_EQ(tracker_.opponents().size(), 2u);
  tracker_.Predict(sp_, true);
  // Facing +x with a 120-degree cone: #5 should be visible and is not;
  // #6 is behind us and is kept.
  brain::v1::See empty;
  tracker_.OnSee(empty, me_.pos, 0.0, {}, 120.0, sp_);
  ASSERT_EQ(tracker_.opponents().size(), 1u);
  EXPECT_EQ(tracker_.opponents()[0].unum, 6);
  // Stale tracks expire.
  for (int i = 0; i < 60; ++i) tracker_.Predict(sp_, true);
  tracker_.OnSee(empty, me_.pos, 0.0, {}, 120.0, sp_);
  EXPECT_TRUE(tracker_.opponents().empty());
}

TEST_F(PlayerTrackerTest, UnseenRunnerDashesOnForTheSustainCycles) {
  // An opponent running along +x at 1 m a step: the see reports the decayed
  // velocity, 1.0 * player_decay.
  const double step = 1.0;
  brain::v1::See s1;
  synth_.AddPlayer(me_, {{10, 0}, {step * sp_.player_decay, 0}}, "Them", 5, true, 0, &s1);
  PlayerTracker::Options options;
  options.sustain_vel_cycles = 3;
  PlayerTracker sustained(options);
  options.sustain_vel_cycles = 0;
  PlayerTracker decaying(options);
  for (PlayerTracker* t : {&sustained, &decaying}) {
    t->Reset("Us", 4);
    t->OnSee(s1, me_.pos, 0.0, {}, 120.0, sp_);
    ASSERT_EQ(t->opponents().size(), 1u);
    for (int i = 0; i < 3; ++i) t->Predict(sp_, true);
  }
  // Three steps of a dasher: 13 m; the decaying track stops short of 11 m.
  EXPECT_NEAR(sustained.opponents()[0].pos.x, 10.0 + 3 * step, 0.3);
  EXPECT_LT(decaying.opponents()[0].pos.x, 11.0);
  // After the sustain cycles the velocity decays: less than one more step
  // in all.
  for (int i = 0; i < 20; ++i) sustained.Predict(sp_, true);
  EXPECT_GT(sustained.opponents()[0].pos.x, 13.0);
  EXPECT_LT(sustained.opponents()[0].pos.x, 10.0 + 3 * step + 0.8);
  // A stopped clock (not moving) freezes it.
  const double x = sustained.opponents()[0].pos.x;
  sustained.Predict(sp_, false);
  EXPECT_DOUBLE_EQ(sustained.opponents()[0].pos.x, x);
}

TEST_F(PlayerTrackerTest, AnUnnumberedPlayerTakesTheNumberOfTheRoleHeStandsIn) {
  // Opponents 5 and 8 are learned at (12 + 0.15 ball.x, -+6); then, with
  // both out of the picture, a player seen without a number near #5's
  // role is named 5 -- unless the next role is too close to tell apart.
  auto learned = [&](double margin) {
    PlayerTracker::Options options;
    options.role_name_gate = 4.0;
    options.role_name_margin = margin;
    PlayerTracker tracker(options);
    tracker.Reset("Us", 4);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> bx(-40.0, 40.0);
    for (int i = 0; i < 150; ++i) {
      const Vector2D ball(bx(rng), 0.0);
      brain::v1::See see;
      synth_.AddPlayer(me_, {{12.0 + 0.15 * ball.x, -6.0}, {}}, "Them", 5, true, 0, &see);
      synth_.AddPlayer(me_, {{12.0 + 0.15 * ball.x, 6.0}, {}}, "Them", 8, true, 0, &see);
      tracker.OnSee(see, me_.pos, 0.0, {}, 120.0, sp_);
      tracker.LearnRoles(ball);
    }
    // An empty see: both tracks are dropped (in the cone, not there).
    tracker.OnSee(brain::v1::See(), me_.pos, 0.0, {}, 120.0, sp_);
    EXPECT_TRUE(tracker.opponents().empty());
    return tracker;
  };
  const Vector2D ball(0.0, 0.0);
  brain::v1::See anon;
  synth_.AddPlayer(me_, {{13.0, -5.0}, {}}, "Them", 0, false, 0, &anon);

  PlayerTracker named = learned(3.0);
  PlayerTracker no_ball = named;
  named.OnSee(anon, me_.pos, 0.0, {}, 120.0, sp_, &ball);
  const PlayerState* five = Find(named.opponents(), 5);
  ASSERT_NE(five, nullptr);
  EXPECT_NEAR(five->pos.y, -5.0, 0.5);
  // Without the ball (outside play) he stays anonymous.
  no_ball.OnSee(anon, me_.pos, 0.0, {}, 120.0, sp_, nullptr);
  EXPECT_EQ(Find(no_ball.opponents(), 5), nullptr);
  EXPECT_NE(Find(no_ball.opponents(), 0), nullptr);
  // #8's role is 11 m from him, #5's 1.4 m: not 15 m farther.
  PlayerTracker strict = learned(15.0);
  strict.OnSee(anon, me_.pos, 0.0, {}, 120.0, sp_, &ball);
  EXPECT_EQ(Find(strict.opponents(), 5), nullptr);
  EXPECT_NE(Find(strict.opponents(), 0), nullptr);
}

TEST_F(PlayerTrackerTest, LongUnseenPlayerIsDrawnTowardHisLearnedRole) {
  // Opponent 5 stands at (12 + 0.15 ball.x, 0.05 ball.y): seen 200 times with
  // the ball here and there, his role is learned.
  PlayerTracker::Options options;
  options.role_pull = 0.1;
  options.role_pull_after = 5;
  PlayerTracker pulled(options);
  options.role_pull = 0.0;
  PlayerTracker plain(options);
  auto role = [](const Vector2D& ball) { return Vector2D(12.0 + 0.15 * ball.x, 0.05 * ball.y); };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> bx(-40.0, 40.0), by(-30.0, 30.0);
  for (PlayerTracker* t : {&pulled, &plain}) {
    t->Reset("Us", 4);
    for (int i = 0; i < 200; ++i) {
      const Vector2D ball = i + 1 < 200 ? Vector2D(bx(rng), by(rng)) : Vector2D(0.0, 0.0);
      brain::v1::See see;
      synth_.AddPlayer(me_, {role(ball), {}}, "Them", 5, true, 0, &see);
      t->OnSee(see, me_.pos, 0.0, {}, 120.0, sp_);
      t->LearnRoles(ball);
      t->Predict(sp_, true, &ball);
    }
    ASSERT_EQ(t->opponents().size(), 1u);
    EXPECT_EQ(t->roles(1).samples(5), 200);
    EXPECT_EQ(t->roles(0).samples(5), 0);
  }
  // Last seen with the ball at the centre, near (12, 0); the ball goes to
  // (40, 0) and he is not seen again: the pulled track goes toward (18, 0)
  // after role_pull_after cycles, the plain one stays.
  const Vector2D ball(40.0, 0.0);
  for (int i = 0; i < 40; ++i) {
    pulled.Predict(sp_, true, &ball);
    plain.Predict(sp_, true, &ball);
  }
  EXPECT_LT(pulled.opponents()[0].pos.Dist(role(ball)), 1.0);
  EXPECT_LT(plain.opponents()[0].pos.Dist(role(Vector2D(0.0, 0.0))), 1.0);
  EXPECT_GT(pulled.opponents()[0].pos_count, 30);
  // Without a ball (outside play) nobody is pulled.
  const Vector2D before = plain.opponents()[0].pos;
  options.role_pull = 0.1;
  PlayerTracker no_ball(options);
  no_ball.Reset("Us", 4);
  brain::v1::See see;
  synth_.AddPlayer(me_, {before, {}}, "Them", 5, true, 0, &see);
  no_ball.OnSee(see, me_.pos, 0.0, {}, 120.0, sp_);
  no_ball.LearnRoles(Vector2D(0.0, 0.0));
  for (int i = 0; i < 40; ++i) no_ball.Predict(sp_, true, nullptr);
  EXPECT_LT(no_ball.opponents()[0].pos.Dist(before), 0.5);
}

TEST_F(PlayerTrackerTest, PlayersWithNoTrackAreFilledInAtTheirLearnedRoles) {
  // Opponents 5 and 6 are seen 200 times with the ball here and there, then
  // not for 60 cycles: their tracks are gone, their roles stay.
  PlayerTracker::Options options;
  options.role_fill_count = 30;
  PlayerTracker tracker(options);
  tracker.Reset("Us", 4);
  auto role5 = [](const Vector2D& ball) { return Vector2D(12.0 + 0.15 * ball.x, 0.05 * ball.y); };
  auto role6 = [](const Vector2D& ball) { return Vector2D(20.0 + 0.2 * ball.x, -15.0); };
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> bx(-40.0, 40.0), by(-30.0, 30.0);
  for (int i = 0; i < 200; ++i) {
    const Vector2D ball(bx(rng), by(rng));
    brain::v1::See see;
    synth_.AddPlayer(me_, {role5(ball), {}}, "Them", 5, true, 0, &see);
    synth_.AddPlayer(me_, {role6(ball), {}}, "Them", 6, true, 0, &see);
    tracker.OnSee(see, me_.pos, 0.0, {}, 120.0, sp_);
    tracker.LearnRoles(ball);
    tracker.Predict(sp_, true);
  }
  ASSERT_EQ(tracker.opponents().size(), 2u);
  const Vector2D ball(30.0, 10.0);
  std::vector<PlayerState> picture = tracker.opponents();
  tracker.FillFromRoles(1, ball, picture);
  EXPECT_EQ(picture.size(), 2u);  // both tracked: nobody to fill in
  for (int i = 0; i < 60; ++i) tracker.Predict(sp_, true);
  tracker.OnSee(brain::v1::See(), me_.pos, 180.0, {}, 60.0, sp_);
  ASSERT_TRUE(tracker.opponents().empty());

  picture.clear();
  tracker.FillFromRoles(1, ball, picture);
  ASSERT_EQ(picture.size(), 2u);
  EXPECT_EQ(picture[0].unum, 5);
  EXPECT_LT(picture[0].pos.Dist(role5(ball)), 0.5);
  EXPECT_EQ(picture[0].pos_count, 30);
  EXPECT_FALSE(picture[0].ours);
  EXPECT_EQ(picture[1].unum, 6);
  EXPECT_LT(picture[1].pos.Dist(role6(ball)), 0.5);
  // No roles learned for our team: nothing is filled in.
  std::vector<PlayerState> mates;
  tracker.FillFromRoles(0, ball, mates);
  EXPECT_TRUE(mates.empty());

  // An unnumbered opponent seen near 6's role stands for him: only 5 is
  // filled in.
  brain::v1::See see;
  synth_.AddPlayer(me_, {role6(ball) + Vector2D(2.0, 1.0), {}}, "Them", 6, false, 0, &see);
  tracker.OnSee(see, me_.pos, 0.0, {}, 120.0, sp_);
  ASSERT_EQ(tracker.opponents().size(), 1u);
  picture = tracker.opponents();
  tracker.FillFromRoles(1, ball, picture);
  ASSERT_EQ(picture.size(), 2u);
  EXPECT_EQ(picture[1].unum, 5);

  // Off (the default): nothing.
  PlayerTracker::Options off;
  EXPECT_EQ(off.role_fill_count, 0);
}

TEST_F(PlayerTrackerTest, HeardTeammatesUpdateTheirTrackButNeverSelf) {
  brain::v1::See s1;
  synth_.AddPlayer(me_, {{10, 0}, {}}, "Us", 7, true, 0, &s1);
  tracker_.OnSee(s1, me_.pos, 0.0, {}, 120.0, sp_);
  ASSERT_EQ(tracker_.teammates().size(), 1u);
  for (int i = 0; i < 3; ++i) tracker_.Predict(sp_, true);
  // Three cycles unseen: #7's report of itself wins.
  tracker_.OnHeardTeammate(7, {14.0, 2.0}, 1);
  const PlayerState* seven = Find(tracker_.teammates(), 7);
  ASSERT_NE(seven, nullptr);
  EXPECT_NEAR(seven->pos.x, 14.0, 1e-9);
  EXPECT_EQ(seven->pos_count, 1);
  EXPECT_TRUE(seven->ours);
  // A teammate we have no track of starts one; self is never tracked.
  tracker_.OnHeardTeammate(9, {30.0, -10.0}, 1);
  tracker_.OnHeardTeammate(4, {0.0, 0.0}, 1);  // self (Reset("Us", 4))
  ASSERT_EQ(tracker_.teammates().size(), 2u);
  const PlayerState* nine = Find(tracker_.teammates(), 9);
  ASSERT_NE(nine, nullptr);
  EXPECT_TRUE(nine->ours);
  EXPECT_TRUE(tracker_.opponents().empty());
}

TEST_F(PlayerTrackerTest, HeardOpponentsUpdateOnlyStalerTracks) {
  brain::v1::See s1;
  synth_.AddPlayer(me_, {{10, 0}, {}}, "Them", 5, true, 0, &s1);
  synth_.AddPlayer(me_, {{20, 5}, {}}, "Them", 0, false, 0, &s1);  // anonymous
  tracker_.OnSee(s1, me_.pos, 0.0, {}, 120.0, sp_);
  ASSERT_EQ(tracker_.opponents().size(), 2u);
  // Seen this cycle: a one-cycle-old report does not move #5.
  tracker_.OnHeardOpponent(5, {11.0, 1.0}, 1);
  const PlayerState* seen = Find(tracker_.opponents(), 5);
  ASSERT_NE(seen, nullptr);
  EXPECT_LT(seen->pos.Dist({10, 0}), 0.6);
  for (int i = 0; i < 4; ++i) tracker_.Predict(sp_, true);
  // Four cycles unseen: the report wins.
  tracker_.OnHeardOpponent(5, {12.0, 1.0}, 1);
  const PlayerState* five = Find(tracker_.opponents(), 5);
  ASSERT_NE(five, nullptr);
  EXPECT_NEAR(five->pos.x, 12.0, 1e-9);
  EXPECT_EQ(five->pos_count, 1);
  // A number we have no track of adopts the nearby anonymous track...
  tracker_.OnHeardOpponent(8, {21.0, 5.0}, 1);
  ASSERT_EQ(tracker_.opponents().size(), 2u);
  EXPECT_NE(Find(tracker_.opponents(), 8), nullptr);
  EXPECT_EQ(Find(tracker_.opponents(), 0), nullptr);
  // ... or starts one; bad numbers are ignored.
  tracker_.OnHeardOpponent(9, {-30.0, 10.0}, 1);
  tracker_.OnHeardOpponent(12, {0.0, 0.0}, 1);
  ASSERT_EQ(tracker_.opponents().size(), 3u);
  const PlayerState* nine = Find(tracker_.opponents(), 9);
  ASSERT_NE(nine, nullptr);
  EXPECT_FALSE(nine->ours);
  EXPECT_EQ(nine->pos_count, 1);
}

// Options::heard_motion: a heard report of a moving player keeps his seen
// velocity and is advanced by it for the report's age; without it his
// velocity is lost and his track stands still.
TEST_F(PlayerTrackerTest, HeardReportsOfAMovingPlayerKeepHisMotionWhenAsked) {
  for (const bool keep : {false, true}) {
    PlayerTracker::Options options;
    options.heard_motion = keep;
    PlayerTracker tracker(options);
    tracker.Reset("Us", 4);
    brain::v1::See s1;
    // #5 runs along x at 0.4 m a cycle (the decayed velocity the see tells).
    synth_.AddPlayer(me_, {{10, 0}, {0.4, 0.0}}, "Them", 5, true, 0, &s1);
    tracker.OnSee(s1, me_.pos, 0.0, {}, 120.0, sp_);
    ASSERT_EQ(tracker.opponents().size(), 1u);
    ASSERT_EQ(tracker.opponents()[0].vel_count, 0);
    const double step = tracker.opponents()[0].vel.x / sp_.player_decay;  // ~1 m a cycle
    ASSERT_GT(step, 0.8);
    for (int i = 0; i < 3; ++i) tracker.Predict(sp_, true);
    // A teammate saw him one cycle ago at x = 12.5 (the truth then: 12.0).
    tracker.OnHeardOpponent(5, {12.5, 0.0}, 1);
    const PlayerState* five = Find(tracker.opponents(), 5);
    ASSERT_NE(five, nullptr);
    EXPECT_EQ(five->pos_count, 1);
    if (keep) {
      EXPECT_NEAR(five->pos.x, 12.5 + step, 1e-9);
      EXPECT_EQ(five->vel_count, 3);
    } else {
      EXPECT_NEAR(five->pos.x, 12.5, 1e-9);
      EXPECT_EQ(five->vel.x, 0.0);
    }
    tracker.Predict(sp_, true);
    EXPECT_NEAR(Find(tracker.opponents(), 5)->pos.x, keep ? 12.5 + 2 * step : 12.5, 1e-9);
    // A report far off what his motion says (another player, or a turn):
    // taken as is, the velocity dropped.
    if (keep) {
      for (int i = 0; i < 2; ++i) tracker.Predict(sp_, true);
      tracker.OnHeardOpponent(5, {5.0, 8.0}, 1);
      EXPECT_NEAR(Find(tracker.opponents(), 5)->pos.x, 5.0, 1e-9);
      EXPECT_EQ(Find(tracker.opponents(), 5)->vel.x, 0.0);
    }
  }
}

// Options::learned_motion: an opponent running at the ball, seen every few
// cycles from afar (no velocity in the see), is put where his run has taken
// him once the fit has learned from his re-sightings; without it his track
// stands where he was seen.
TEST_F(PlayerTrackerTest, LearnedMotionPutsAnUnseenPlayerWhereHisRunTookHim) {
  for (const bool learned : {false, true}) {
    PlayerTracker::Options options;
    options.learned_motion = learned;
    options.motion.min_samples = 20;
    options.motion.refit_interval = 5;
    options.role_pull = 0.0;
    PlayerTracker tracker(options);
    tracker.Reset("Us", 4);
    const Vector2D ball(30.0, 0.0);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> y(-20.0, 20.0);
    std::uniform_int_distribution<int> gap(3, 8);
    double err = 0.0;
    int runs = 0;
    // Each run: #5 starts 25 m from the ball and closes at 0.5 m a cycle,
    // seen at the start and `gap` cycles later, when the error is taken
    // (before that see) once the fit has 20 runs to learn from.
    for (int r = 0; r < 40; ++r) {
      const Vector2D start(5.0, y(rng));
      const Vector2D dir = (ball - start).WithLength(1.0);
      const int cycles = gap(rng);
      Vector2D pos = start;
      for (int c = 0; c <= cycles; ++c) {
        if (c == 0 || c == cycles) {
          if (c == cycles && r >= 25) {
            const PlayerState* five = Find(tracker.opponents(), 5);
            ASSERT_NE(five, nullptr);
            EXPECT_EQ(five->pos_count, cycles);
            err += five->pos.Dist(pos);
            ++runs;
          }
          brain::v1::See see;
          synth_.AddPlayer(me_, {pos, {}}, "Them", 5, true, 0, &see);
          see.mutable_players(0)->clear_dist_change();  // too far for a velocity
          see.mutable_players(0)->clear_dir_change();
          tracker.OnSee(see, me_.pos, 0.0, {}, 360.0, sp_, &ball);
        }
        if (c < cycles) {
          tracker.Predict(sp_, true, &ball);
          pos += dir * 0.5;
        }
      }
      // Back to the start before the next run (a kick-off, say).
      tracker.Predict(sp_, true, &ball);
    }
    err /= runs;
    if (learned) {
      EXPECT_GE(tracker.motion(1).samples(), 39);
      EXPECT_LT(err, 0.6);
    } else {
      EXPECT_EQ(tracker.motion(1).samples(), 0);
      EXPECT_GT(err, 2.0);  // 1.5-4 m runs, standing still
    }
  }
}

// --- the whole model ------------------------------------------------------

brain::v1::Hello MakeHello(brain::v1::Side side, int unum) {
  brain::v1::Hello h;
  h.set_team_name("Us");
  h.set_side(side);
  h.set_unum(unum);
  h.set_protocol_version(18);
  h.mutable_init()->mutable_init()->set_side(side);
  h.mutable_init()->mutable_init()->set_unum(unum);
  h.mutable_init()->mutable_init()->set_play_mode("play_on");
  return h;
}

brain::v1::ServerMessage SenseBody(int t, double head_angle, double speed = 0,
                                   double speed_dir = 0) {
  brain::v1::ServerMessage m;
  auto* sb = m.mutable_sense_body();
  sb->set_time(t);
  sb->set_view_width(brain::v1::VIEW_WIDTH_NORMAL);
  sb->set_head_angle(head_angle);
  sb->set_speed(speed);
  sb->set_speed_direction(speed_dir);
  sb->set_stamina(8000);
  return m;
}

TEST(PerceptionWorldModelTest, RightSideStateIsInOurFrame) {
  PerceptionWorldModel wm;
  ASSERT_TRUE(wm.Init(MakeHello(brain::v1::SIDE_RIGHT, 7)).ok());
  SeeSynth synth;
  Pose p;  // global
  p.pos = {10.0, 5.0};
  p.body = 170.0;
  p.neck = 20.0;
  Mover ball{{0.0, 0.0}, {0.0, 0.0}};
  brain::v1::DecisionRequest req;
  *req.add_messages() = SenseBody(100, 20.0);
  brain::v1::ServerMessage see;
  *see.mutable_see() = synth.Make(p, 100);
  ASSERT_TRUE(synth.AddBall(p, ball, see.mutable_see()));
  synth.AddPlayer(p, {{-5, 5}, {}}, "\"Them\"", 9, true, 0, see.mutable_see());
  *req.add_messages() = see;
  wm.Update(req);
  const WorldState& s = wm.state();
  EXPECT_EQ(s.our_side, Side::kRight);
  EXPECT_TRUE(s.self.localized);
  EXPECT_NEAR(s.self.pos.x, -10.0, 0.3);
  EXPECT_NEAR(s.self.pos.y, -5.0, 0.3);
  EXPECT_NEAR(AngleDiff(s.self.body, -10.0), 0.0, 1.0);  // 170 + 180
  EXPECT_EQ(s.self.neck, 20.0);
  EXPECT_LT(s.ball.pos.Length(), 0.7);
  ASSERT_EQ(s.opponents.size(), 1u);
  EXPECT_NEAR(s.opponents[0].pos.x, 5.0, 1.0);
  EXPECT_NEAR(s.opponents[0].pos.y, -5.0, 1.0);
  EXPECT_NEAR(AngleDiff(s.opponents[0].body, 180.0), 0.0, 1.5);

  // Referee and score.
  brain::v1::DecisionRequest r2;
  *r2.add_messages() = SenseBody(101, 20.0);
  brain::v1::ServerMessage hear;
  hear.mutable_hear()->set_time(101);
  hear.mutable_hear()->set_referee("goal_r_1");
  *r2.add_messages() = hear;
  wm.Update(r2);
  EXPECT_EQ(wm.state().our_score, 1);
  EXPECT_EQ(wm.state().play_mode.mode, GameMode::kGoal);
  EXPECT_EQ(wm.state().play_mode.side, ModeSide::kOurs);
  EXPECT_EQ(wm.ground_truth(), nullptr);

  // The trace is in global coordinates.
  std::string line;
  WorldTraceWriter::Format(wm.state(), nullptr, &line);
  EXPECT_NE(line.find("\"side\":\"r\""), std::string::npos);
  const size_t at = line.find("\"self\":{\"x\":");
  ASSERT_NE(at, std::string::npos) << line;
  EXPECT_NEAR(std::strtod(line.c_str() + at + 12, nullptr), 10.0, 0.3) << line;
  EXPECT_NE(line.find("{\"side\":\"l\",\"unum\":9"), std::string::npos) << line;
}

TEST(PerceptionWorldModelTest, DeadReckoningBetweenSees) {
  PerceptionWorldModel wm;
  ASSERT_TRUE(wm.Init(MakeHello(brain::v1::SIDE_LEFT, 2)).ok());
  SeeSynth synth;
  Pose p;
  p.pos = {-20.0, 0.0};
  p.body = 0.0;
  brain::v1::DecisionRequest req;
  *req.add_messages() = SenseBody(10, 0.0);
  brain::v1::ServerMessage see;
  *see.mutable_see() = synth.Make(p, 10);
  *req.add_messages() = see;
  wm.Update(req);
  const double x0 = wm.state().self.pos.x;
  // Turn 60 at rest (inertia 5, speed 0): body + 60.
  PlayerCommands turn;
  turn.body = TurnCmd{60.0};
  wm.OnCommandsSent(turn);
  brain::v1::DecisionRequest r2;
  auto sb = SenseBody(11, 0.0, 0.4, -60.0);  // moving along +x, face now 60
  sb.mutable_sense_body()->set_turn_count(1);
  *r2.add_messages() = sb;
  wm.Update(r2);
  EXPECT_NEAR(wm.state().self.body, 60.0, 1.0);
  EXPECT_NEAR(wm.state().self.vel.x, 0.4, 1e-6);
  EXPECT_NEAR(wm.state().self.pos.x, x0 + 0.4 / 0.4, 1e-6);  // v / decay
  EXPECT_EQ(wm.state().self.pos_count, 1);
}

// A request at `time`: a sense_body and teammate `unum` saying `msg`.
brain::v1::DecisionRequest HearTeammate(int time, int unum, const SayMessage& msg) {
  brain::v1::DecisionRequest req;
  *req.add_messages() = SenseBody(time, 0.0);
  brain::v1::ServerMessage hear;
  hear.mutable_hear()->set_time(time);
  auto* tm = hear.mutable_hear()->mutable_teammate();
  tm->set_unum(unum);
  tm->set_message(EncodeSay(msg));
  *req.add_messages() = hear;
  return req;
}

TEST(PerceptionWorldModelTest, HearsTeammateBall) {
  PerceptionWorldModel wm;
  ASSERT_TRUE(wm.Init(MakeHello(brain::v1::SIDE_LEFT, 2)).ok());
  SayMessage msg;
  msg.ball_pos = {10.0, -3.0};
  msg.ball_vel = {1.0, 0.0};
  wm.Update(HearTeammate(10, 5, msg));
  EXPECT_NEAR(wm.state().ball.pos.x, 11.0, 0.1);  // one step old
  EXPECT_NEAR(wm.state().ball.vel.x, 0.94, 0.02);
  EXPECT_EQ(wm.state().ball.pos_count, 2);
}

// A teammate's self report ('s') places that teammate (by the hear's unum)
// and the opponents it names; the ball is not touched.
TEST(PerceptionWorldModelTest, HearsWhereATeammateIs) {
  PerceptionWorldModel wm;
  ASSERT_TRUE(wm.Init(MakeHello(brain::v1::SIDE_LEFT, 2)).ok());
  SayMessage msg;
  msg.kind = SayMessage::Kind::kSelf;
  msg.sender_pos = {20.0, -8.0};
  msg.num_opponents = 1;
  msg.opponents[0] = {4, {22.0, -6.0}};
  wm.Update(HearTeammate(10, 9, msg));
  const PlayerState* nine = nullptr;
  for (const PlayerState& t : wm.state().teammates) {
    if (t.unum == 9) nine = &t;
  }
  ASSERT_NE(nine, nullptr);
  EXPECT_NEAR(nine->pos.x, 20.0, kSaySelfPosStep);
  EXPECT_NEAR(nine->pos.y, -8.0, kSaySelfPosStep);
  EXPECT_LE(nine->pos_count, 2);
  ASSERT_EQ(wm.state().opponents.size(), 1u);
  EXPECT_EQ(wm.state().opponents[0].unum, 4);
  EXPECT_GT(wm.state().ball.pos_count, 100);  // still unknown
}

// Our coach's substitutions before the kick-off reach the player as
// (change_player_type UNUM TYPE); its own type is then the new one.
TEST(PerceptionWorldModelTest, SubstitutionChangesOwnType) {
  PerceptionWorldModel wm;
  ASSERT_TRUE(wm.Init(MakeHello(brain::v1::SIDE_LEFT, 2)).ok());
  EXPECT_EQ(wm.state().self.type_id, 0);
  brain::v1::DecisionRequest req;
  *req.add_messages() = SenseBody(0, 0.0);
  brain::v1::ServerMessage other;
  other.mutable_change_player_type()->set_unum(5);
  other.mutable_change_player_type()->set_type(3);
  *req.add_messages() = other;
  brain::v1::ServerMessage mine;
  mine.mutable_change_player_type()->set_unum(2);
  mine.mutable_change_player_type()->set_type(7);
  *req.add_messages() = mine;
  brain::v1::ServerMessage theirs;  // an opponent's: no type
  theirs.mutable_change_player_type()->set_unum(2);
  *req.add_messages() = theirs;
  wm.Update(req);
  EXPECT_EQ(wm.state().self.type_id, 7);
}

// Our online coach tells the opponents' types by unum; the other team's
// coach is not listened to.
TEST(PerceptionWorldModelTest, CoachToldOpponentTypesReachTheTrackedOpponents) {
  PerceptionWorldModel wm;
  brain::v1::Hello hello = MakeHello(brain::v1::SIDE_LEFT, 7);
  for (int id = 0; id < 18; ++id) hello.mutable_init()->add_player_types()->set_id(id);
  hello.mutable_init()->mutable_player_param()->set_player_types(18);
  ASSERT_TRUE(wm.Init(hello).ok());
  SeeSynth synth;
  Pose p;
  p.pos = {0.0, 0.0};
  auto see_at = [&](int t) {
    brain::v1::ServerMessage see;
    *see.mutable_see() = synth.Make(p, t);
    synth.AddPlayer(p, {{5, 2}, {}}, "\"Them\"", 9, true, 0, see.mutable_see());
    return see;
  };
  auto coach = [](const std::string& who, const std::string& text) {
    brain::v1::ServerMessage m;
    m.mutable_hear()->set_time(10);
    m.mutable_hear()->mutable_coach()->set_who(who);
    m.mutable_hear()->mutable_coach()->set_message("(freeform \"" + text + "\")");
    return m;
  };
  brain::v1::DecisionRequest r1;
  *r1.add_messages() = SenseBody(10, 0.0);
  *r1.add_messages() = see_at(10);
  *r1.add_messages() = coach("online_coach_right", "ot --------c--");
  wm.Update(r1);
  ASSERT_EQ(wm.state().opponents.size(), 1u);
  EXPECT_EQ(wm.state().opponents[0].unum, 9);
  EXPECT_EQ(wm.state().opponents[0].type_id, 0);  // theirs: ignored

  brain::v1::DecisionRequest r2;
  *r2.add_messages() = SenseBody(11, 0.0);
  *r2.add_messages() = see_at(11);
  *r2.add_messages() = coach("online_coach_left", "ot --------c--");
  wm.Update(r2);
  ASSERT_EQ(wm.state().opponents.size(), 1u);
  EXPECT_EQ(wm.state().opponents[0].type_id, 12);

  // A later message without unum 9 (substituted, not yet known): default.
  brain::v1::DecisionRequest r3;
  *r3.add_messages() = SenseBody(12, 0.0);
  *r3.add_messages() = coach("online_coach_left", "ot -----------");
  wm.Update(r3);
  ASSERT_EQ(wm.state().opponents.size(), 1u);
  EXPECT_EQ(wm.state().opponents[0].type_id, 0);
}

TEST(WorldTraceTest, WritesOneLinePerDecision) {
  WorldState est;
  est.cycle = 12;
  est.our_side = Side::kLeft;
  est.self.unum = 3;
  est.self.pos = {1.5, -2.0};
  WorldState truth = est;
  truth.from_fullstate = true;
  WorldTraceWriter w;
  ASSERT_TRUE(w.Open(::testing::TempDir(), "Us", 3).ok());
  ASSERT_TRUE(w.Write(est, nullptr).ok());
  ASSERT_TRUE(w.Write(est, &truth).ok());
  ASSERT_TRUE(w.Write(est, nullptr, "{\"intent\":\"position\"}").ok());
  std::string with_decision;
  WorldTraceWriter::Format(est, nullptr, &with_decision, "{\"intent\":\"position\"}");
  EXPECT_NE(with_decision.find("],\"decision\":{\"intent\":\"position\"}}"), std::string::npos)
      << with_decision;
  const std::string path = w.path();
  w.Close();
  EXPECT_NE(path.find("Us_3.jsonl"), std::string::npos);
  std::FILE* f = std::fopen(path.c_str(), "r");
  ASSERT_NE(f, nullptr);
  char buf[4096];
  int lines = 0;
  bool truth_seen = false;
  while (std::fgets(buf, sizeof(buf), f) != nullptr) {
    ++lines;
    const std::string line(buf);
    EXPECT_EQ(line.rfind("{\"cycle\":12,\"side\":\"l\",\"unum\":3,\"self\":{\"x\":1.500", 0), 0u)
        << line;
    truth_seen = truth_seen || line.find("\"truth\":{\"self\"") != std::string::npos;
  }
  std::fclose(f);
  EXPECT_EQ(lines, 3);
  EXPECT_TRUE(truth_seen);
  EXPECT_FALSE(WorldTraceWriter().Open("/nonexistent-dir-ss2d", "Us", 3).ok());
}

}  // namespace
}  // namespace ss2d
