#include <gtest/gtest.h>

#include "service/chain/clear_generator.h"
#include "service/chain/cross_generator.h"
#include "service/chain/hold_generator.h"
#include "tests/chain/chain_test_util.h"

namespace ss2d::chain {
namespace {

using testing::AddOpponent;
using testing::AddTeammate;
using testing::KickerWorld;

class HoldClearCrossTest : public ::testing::Test {
 protected:
  HoldClearCrossTest() : models_(testing::DefaultParams()) {}
  ChainModels models_;
};

TEST_F(HoldClearCrossTest, HoldIsAlwaysThereAndLessSafeUnderPressure) {
  WorldState w = KickerWorld(Vector2D(0, 0));
  HoldGenerator gen(models_);
  std::vector<CooperativeAction> out;
  gen.Generate(PredictState::FromWorld(w, models_), 0, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, ActionKind::kHold);
  EXPECT_DOUBLE_EQ(out[0].safety, 1.0);
  AddOpponent(&w, 3, Vector2D(2.0, 0.5));
  out.clear();
  gen.Generate(PredictState::FromWorld(w, models_), 0, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_LT(out[0].safety, 0.9);
  out.clear();
  gen.Generate(PredictState::FromWorld(w, models_), 1, &out);  // root only
  EXPECT_TRUE(out.empty());
}

TEST_F(HoldClearCrossTest, ClearGoesAwayFromTheAttackers) {
  WorldState w = KickerWorld(Vector2D(-40, 0), 0.0);
  AddOpponent(&w, 9, Vector2D(-37, 2.5));
  AddOpponent(&w, 10, Vector2D(-30, -10));
  AddOpponent(&w, 11, Vector2D(-25, 5));
  ClearGenerator gen(models_);
  std::vector<CooperativeAction> out;
  gen.Generate(PredictState::FromWorld(w, models_), 0, &out);
  ASSERT_EQ(out.size(), 1u);
  const CooperativeAction& c = out[0];
  EXPECT_EQ(c.kind, ActionKind::kClear);
  EXPECT_TRUE(c.final_action);
  EXPECT_GT(c.target.Dist(w.ball.pos), 10.0);
  EXPECT_GE(c.opponent_margin, 5);
  // Not active in midfield without pressure.
  out.clear();
  gen.Generate(PredictState::FromWorld(KickerWorld(Vector2D(10, 0)), models_), 0, &out);
  EXPECT_TRUE(out.empty());
}

TEST_F(HoldClearCrossTest, CrossFromTheWingToTheBox) {
  WorldState w = KickerWorld(Vector2D(40, -20), 90.0);
  AddTeammate(&w, 9, Vector2D(42, -5));
  AddOpponent(&w, 1, Vector2D(51, 5), 180.0, true);
  AddOpponent(&w, 2, Vector2D(46, 8));
  CrossGenerator gen(models_);
  std::vector<CooperativeAction> out;
  gen.Generate(PredictState::FromWorld(w, models_), 0, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, ActionKind::kCross);
  EXPECT_EQ(out[0].receiver_unum, 9);
  EXPECT_GE(out[0].first_ball_speed, CrossGenerator::Options().min_first_speed);
  // No cross from midfield.
  out.clear();
  gen.Generate(PredictState::FromWorld(KickerWorld(Vector2D(0, -25)), models_), 0, &out);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace ss2d::chain
