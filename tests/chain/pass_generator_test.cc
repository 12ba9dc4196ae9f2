#include "service/chain/pass_generator.h"

#include <gtest/gtest.h>

#include "service/chain/reach_check.h"
#include "tests/chain/chain_test_util.h"

namespace ss2d::chain {
namespace {

using testing::AddOpponent;
using testing::AddTeammate;
using testing::KickerWorld;

class PassGeneratorTest : public ::testing::Test {
 protected:
  PassGeneratorTest() : models_(testing::DefaultParams()) {}

  std::vector<CooperativeAction> Generate(const WorldState& w, int depth = 0) {
    PassGenerator gen(models_);
    std::vector<CooperativeAction> out;
    gen.Generate(PredictState::FromWorld(w, models_), depth, &out);
    return out;
  }
  static int Count(const std::vector<CooperativeAction>& v, int receiver, PassKind kind) {
    int n = 0;
    for (const CooperativeAction& a : v) n += a.receiver_unum == receiver && a.pass_kind == kind;
    return n;
  }

  ChainModels models_;
};

TEST_F(PassGeneratorTest, ClearPassToOpenTeammateIsFound) {
  WorldState w = KickerWorld(Vector2D(0, 0));
  AddTeammate(&w, 9, Vector2D(15, 0));
  AddOpponent(&w, 1, Vector2D(50, 0), 180.0, true);  // keep the receiver onside
  AddOpponent(&w, 2, Vector2D(30, -15));
  AddOpponent(&w, 5, Vector2D(10, 20));
  AddOpponent(&w, 6, Vector2D(-20, -20));
  const std::vector<CooperativeAction> passes = Generate(w);
  ASSERT_EQ(Count(passes, 9, PassKind::kDirect), 1);
  for (const CooperativeAction& a : passes) {
    EXPECT_EQ(a.kind, ActionKind::kPass);
    EXPECT_EQ(a.kicker_unum, 10);
    EXPECT_GE(a.kick_count, 1);
    EXPECT_LE(a.first_ball_speed, models_.server().ball_speed_max + 1e-9);
    EXPECT_GT(a.safety, 0.0);
    EXPECT_LE(a.safety, 1.0);
    if (a.pass_kind != PassKind::kDirect) continue;
    EXPECT_NEAR(a.target.x, 15.0, 1e-6);
    // The ball covers the distance in ball_cycles at that first speed.
    EXPECT_NEAR(models_.ball().TravelDistance(a.first_ball_speed, a.ball_cycles),
                a.target.Dist(a.ball_start), 1e-6);
    EXPECT_EQ(a.duration_cycles, a.ball_cycles + a.kick_count - 1);
  }
  // Lead and through passes to the open receiver exist too.
  EXPECT_GT(Count(passes, 9, PassKind::kLead) + Count(passes, 9, PassKind::kThrough), 0);
  // At depth >= 1 only direct passes are generated (default options).
  const std::vector<CooperativeAction> deep = Generate(w, 1);
  EXPECT_EQ(Count(deep, 9, PassKind::kDirect), 1);
  EXPECT_EQ(Count(deep, 9, PassKind::kLead) + Count(deep, 9, PassKind::kThrough), 0);
}

TEST_F(PassGeneratorTest, PassThroughOpponentReachIsRejected) {
  WorldState w = KickerWorld(Vector2D(0, 0));
  AddTeammate(&w, 9, Vector2D(15, 0));
  AddOpponent(&w, 1, Vector2D(50, 0), 180.0, true);
  AddOpponent(&w, 2, Vector2D(30, -15));
  AddOpponent(&w, 5, Vector2D(7.5, 0.8), 90.0);
  const std::vector<CooperativeAction> passes = Generate(w);
  EXPECT_EQ(Count(passes, 9, PassKind::kDirect), 0);
  // Every pass that survived really is out of the opponent's reach: the
  // intercept model does not get it there before the receive step.
  const PredictState s = PredictState::FromWorld(w, models_);
  for (const CooperativeAction& a : passes) {
    const Vector2D vel = Vector2D::Polar(a.first_ball_speed, a.BallDir());
    const InterceptResult r =
        models_.intercept().Estimate(ToInterceptPlayer(s.opponents[2], false), {a.ball_start, vel});
    EXPECT_GT(r.cycles, a.ball_cycles + a.kick_count - 1) << ToString(a.pass_kind);
  }
}

TEST_F(PassGeneratorTest, StaleOpponentsReachTheLaneSooner) {
  // An opponent slid away from the lane, seen 8 cycles ago: with a
  // staleness factor of 0.5 it reaches 4 cycles sooner, so every pass kept
  // for it is kept for a fresh one, and some are dropped.
  PassGenerator gen(models_);
  int fresh_only = 0;
  for (double oy = 1.0; oy <= 12.0; oy += 0.5) {
    WorldState w = KickerWorld(Vector2D(0, 0));
    AddTeammate(&w, 9, Vector2D(15, 0));
    AddOpponent(&w, 1, Vector2D(50, 0), 180.0, true);
    AddOpponent(&w, 2, Vector2D(30, -15));  // the receiver onside
    AddOpponent(&w, 5, Vector2D(8.0, oy), 90.0);
    w.opponents.back().pos_count = 8;
    std::vector<CooperativeAction> fresh, stale;
    gen.Generate(PredictState::FromWorld(w, models_), 0, &fresh);
    const PredictState s = PredictState::FromWorld(w, models_, 0.5);
    EXPECT_EQ(s.opponents[2].stale_cycles, 4);
    gen.Generate(s, 0, &stale);
    const int f = Count(fresh, 9, PassKind::kDirect), t = Count(stale, 9, PassKind::kDirect);
    EXPECT_TRUE(f > 0 || t == 0) << "opponent y " << oy;
    fresh_only += f > 0 && t == 0;
    // On fullstate the positions are exact: no staleness.
    w.from_fullstate = true;
    EXPECT_EQ(PredictState::FromWorld(w, models_, 0.5).opponents[2].stale_cycles, 0);
  }
  EXPECT_GT(fresh_only, 0);
}

TEST_F(PassGeneratorTest, OffsideAndFarReceiversAreIgnored) {
  WorldState w = KickerWorld(Vector2D(0, 0));
  AddTeammate(&w, 9, Vector2D(30, 0));   // beyond the second-last opponent
  AddTeammate(&w, 7, Vector2D(-45, 0));  // farther than 40 m
  AddOpponent(&w, 1, Vector2D(50, 0), 180.0, true);
  AddOpponent(&w, 4, Vector2D(20, 10));
  const std::vector<CooperativeAction> passes = Generate(w);
  for (const CooperativeAction& a : passes) {
    EXPECT_NE(a.receiver_unum, 9);
    EXPECT_NE(a.receiver_unum, 7);
  }
}

}  // namespace
}  // namespace ss2d::chain
