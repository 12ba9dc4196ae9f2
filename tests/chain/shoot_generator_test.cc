#include "service/chain/shoot_generator.h"

#include <gtest/gtest.h>

#include "service/chain/chain_planner.h"
#include "tests/chain/chain_test_util.h"

namespace ss2d::chain {
namespace {

using testing::AddOpponent;
using testing::AddTeammate;
using testing::KickerWorld;

class ShootGeneratorTest : public ::testing::Test {
 protected:
  ShootGeneratorTest() : models_(testing::DefaultParams()) {}

  std::vector<CooperativeAction> Generate(const WorldState& w) {
    ShootGenerator gen(models_);
    std::vector<CooperativeAction> out;
    gen.Generate(PredictState::FromWorld(w, models_), 0, &out);
    return out;
  }

  ChainModels models_;
};

TEST_F(ShootGeneratorTest, OpenShotIsFound) {
  WorldState w = KickerWorld(Vector2D(40, 0), 0.0);
  AddOpponent(&w, 1, Vector2D(48, 14), 180.0, true);  // goalie off its line
  const std::vector<CooperativeAction> shots = Generate(w);
  ASSERT_EQ(shots.size(), 1u);
  const CooperativeAction& s = shots[0];
  EXPECT_EQ(s.kind, ActionKind::kShoot);
  EXPECT_TRUE(s.final_action);
  EXPECT_NEAR(s.target.x, 52.5, 1e-9);
  EXPECT_LT(std::abs(s.target.y), models_.server().goal_width * 0.5);
  // Among equally safe targets, the one farthest from the goalie.
  EXPECT_LT(s.target.y, -4.0);
}

TEST_F(ShootGeneratorTest, GoalieOnTheLineBlocksAndFarShotsAreNotTried) {
  WorldState w = KickerWorld(Vector2D(30, 0), 0.0);
  AddOpponent(&w, 1, Vector2D(51, 0), 180.0, true);
  for (int i = 0; i < 7; ++i) AddOpponent(&w, 2 + i, Vector2D(40, -6.0 + 2.0 * i), 180.0);
  EXPECT_TRUE(Generate(w).empty());
  WorldState far = KickerWorld(Vector2D(0, 0), 0.0);
  EXPECT_TRUE(Generate(far).empty());
}

TEST_F(ShootGeneratorTest, OpenShotBeatsBackPass) {
  WorldState w = KickerWorld(Vector2D(40, 0), 0.0);
  AddOpponent(&w, 1, Vector2D(48, 14), 180.0, true);
  AddOpponent(&w, 4, Vector2D(30, 12));
  AddTeammate(&w, 6, Vector2D(25, 0));  // an easy back pass
  ChainPlanner planner(models_, ChainConfig());
  const ChainResult r = planner.Plan(w, SearchClock::TimePoint::max());
  ASSERT_FALSE(r.actions.empty());
  EXPECT_EQ(r.actions.front().kind, ActionKind::kShoot);
  // The back pass was there but valued lower.
  PassGenerator passes(models_);
  std::vector<CooperativeAction> out;
  const PredictState root = PredictState::FromWorld(w, models_);
  passes.Generate(root, 0, &out);
  bool back_pass = false;
  DefaultFieldEvaluator eval(models_);
  SimpleOpponentPredictor predictor(models_);
  for (const CooperativeAction& a : out) {
    if (a.receiver_unum != 6 || a.pass_kind != PassKind::kDirect) continue;
    back_pass = true;
    PredictState after;
    PredictAfter(root, a, predictor, &after);
    EXPECT_LT(eval.Evaluate(after, {1, a.safety, &a}), r.value);
  }
  EXPECT_TRUE(back_pass);
}

}  // namespace
}  // namespace ss2d::chain
