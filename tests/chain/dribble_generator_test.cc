#include "service/chain/dribble_generator.h"

#include <gtest/gtest.h>

#include "tests/chain/chain_test_util.h"

namespace ss2d::chain {
namespace {

using testing::AddOpponent;
using testing::KickerWorld;

class DribbleGeneratorTest : public ::testing::Test {
 protected:
  DribbleGeneratorTest() : models_(testing::DefaultParams()) {}

  std::vector<CooperativeAction> Generate(const WorldState& w) {
    DribbleGenerator gen(models_);
    std::vector<CooperativeAction> out;
    gen.Generate(PredictState::FromWorld(w, models_), 0, &out);
    return out;
  }
  static const CooperativeAction* Forward(const std::vector<CooperativeAction>& v) {
    for (const CooperativeAction& a : v) {
      if (std::abs(AngleDiff(a.dash_dir, 0.0)) < 1.0) return &a;
    }
    return nullptr;
  }

  ChainModels models_;
};

TEST_F(DribbleGeneratorTest, DribbleIntoFreeSpaceIsFound) {
  WorldState w = KickerWorld(Vector2D(0, 0), 0.0);
  AddOpponent(&w, 5, Vector2D(-15, 20));
  const std::vector<CooperativeAction> dribbles = Generate(w);
  const CooperativeAction* fwd = Forward(dribbles);
  ASSERT_NE(fwd, nullptr);
  EXPECT_EQ(fwd->kind, ActionKind::kDribble);
  EXPECT_EQ(fwd->turn_count, 0);
  EXPECT_EQ(fwd->dash_count, DribbleGenerator::Options().max_dash);
  EXPECT_EQ(fwd->duration_cycles, 1 + fwd->dash_count);
  EXPECT_GT(fwd->target.x, 5.0);
  EXPECT_NEAR(fwd->target.y, 0.0, 1e-6);
  // The first step is a real one-kick command that gives the planned
  // ball velocity.
  ASSERT_EQ(fwd->first_step.type, FirstStep::Type::kKick);
  const TypeModels& tm = models_.type(0);
  const Vector2D vel = tm.kick.BallVelAfterKick({w.self.pos, w.self.body, w.ball.pos, w.ball.vel},
                                                fwd->first_step.kick);
  EXPECT_NEAR(vel.Length(), fwd->first_ball_speed, 1e-6);
  // Sideways and backward directions (one turn) are found as well.
  EXPECT_GE(dribbles.size(), 8u);
}

TEST_F(DribbleGeneratorTest, DribbleIntoOpponentIsRejected) {
  WorldState w = KickerWorld(Vector2D(0, 0), 0.0);
  AddOpponent(&w, 5, Vector2D(4, 0), 180.0);
  const std::vector<CooperativeAction> dribbles = Generate(w);
  EXPECT_EQ(Forward(dribbles), nullptr);
  // Every kept dribble leads away from the opponent.
  for (const CooperativeAction& a : dribbles) {
    EXPECT_GT(a.target.Dist(Vector2D(4, 0)), 2.0);
  }
}

}  // namespace
}  // namespace ss2d::chain
