#include "service/chain/field_evaluator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "service/chain/chain_planner.h"
#include "service/params/pitch_geometry.h"
#include "tests/chain/chain_test_util.h"

namespace ss2d::chain {
namespace {

using testing::AddOpponent;
using testing::AddTeammate;
using testing::KickerWorld;

class FieldEvaluatorTest : public ::testing::Test {
 protected:
  FieldEvaluatorTest() : models_(testing::DefaultParams()) {}

  // The value of self holding the ball at `ball`, nobody else on the pitch.
  double HoldingAt(const DefaultFieldEvaluator& eval, const Vector2D& ball) {
    const WorldState w = KickerWorld(ball - Vector2D(0.6, 0.0));  // the ball 0.6 m ahead
    const PredictState s = PredictState::FromWorld(w, models_);
    return eval.Evaluate(s, ChainSummary{});
  }

  static DefaultFieldEvaluator::Options Central() {
    DefaultFieldEvaluator::Options o;
    o.x_cap = 36.0;
    o.goal_angle_weight = 0.5;
    return o;
  }

  ChainModels models_;
};

TEST_F(FieldEvaluatorTest, GoalMouthAngleIsThePostsAngle) {
  const ServerParam& sp = models_.server();
  const double half = sp.goal_width * 0.5;
  EXPECT_NEAR(TheirGoalMouthAngle(sp, Vector2D(41.5, 0)), 2.0 * RadToDeg(std::atan(half / 11.0)),
              1e-9);
  EXPECT_LT(TheirGoalMouthAngle(sp, Vector2D(51, 17)), 6.0);
  EXPECT_GT(TheirGoalMouthAngle(sp, Vector2D(41.5, 0)), TheirGoalMouthAngle(sp, Vector2D(34, 9)));
}

TEST_F(FieldEvaluatorTest, CappedXAndTheGoalAngleRankTheBoxAboveTheByLine) {
  const Vector2D corner(51, 17), edge(34, 9), spot(41.5, 0);
  // agent2d's value: the corner of their by-line above the edge of the box.
  const DefaultFieldEvaluator hb(models_);
  EXPECT_GT(HoldingAt(hb, corner), HoldingAt(hb, edge));
  const DefaultFieldEvaluator central(models_, Central());
  EXPECT_GT(HoldingAt(central, edge), HoldingAt(central, corner));
  EXPECT_GT(HoldingAt(central, spot), HoldingAt(central, edge));
  // Below the cap, x still counts in full.
  EXPECT_NEAR(HoldingAt(central, Vector2D(0, 0)) - HoldingAt(central, Vector2D(-10, 0)),
              10.0 + 0.5 * (TheirGoalMouthAngle(models_.server(), Vector2D(0, 0)) -
                            TheirGoalMouthAngle(models_.server(), Vector2D(-10, 0))),
              1e-9);
}

TEST_F(FieldEvaluatorTest, AtTheByLineTheChainCutsTheBallBack) {
  // Self at the corner of their by-line, their box packed, one teammate
  // free at the edge of the box.
  WorldState w = KickerWorld(Vector2D(51, 16), 180.0);
  AddOpponent(&w, 1, Vector2D(51, 3), 180.0, true);
  const Vector2D box[6] = {{47, 11}, {46, 6}, {46, 0}, {46, -6}, {42, 3}, {42, -4}};
  for (int i = 0; i < 6; ++i) AddOpponent(&w, 2 + i, box[i]);
  AddOpponent(&w, 8, Vector2D(53, 20));  // presses from behind
  AddTeammate(&w, 9, Vector2D(34, 9));
  ChainConfig hb;
  hb.evaluator.risk_weight = 0.0;
  ChainConfig central = hb;
  central.evaluator.x_cap = Central().x_cap;
  central.evaluator.goal_angle_weight = Central().goal_angle_weight;
  const ChainResult with_hb = ChainPlanner(models_, hb).Plan(w, SearchClock::TimePoint::max());
  const ChainResult with_central =
      ChainPlanner(models_, central).Plan(w, SearchClock::TimePoint::max());
  ASSERT_FALSE(with_hb.actions.empty());
  ASSERT_FALSE(with_central.actions.empty());
  EXPECT_NE(with_hb.actions.front().receiver_unum, 9);
  EXPECT_EQ(with_central.actions.front().kind, ActionKind::kPass);
  EXPECT_EQ(with_central.actions.front().receiver_unum, 9);
}

}  // namespace
}  // namespace ss2d::chain
