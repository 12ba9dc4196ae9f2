#include "service/chain/predict_state.h"

#include <gtest/gtest.h>

#include "service/chain/chain_planner.h"
#include "tests/chain/chain_test_util.h"

namespace ss2d::chain {
namespace {

using testing::AddOpponent;
using testing::AddTeammate;
using testing::KickerWorld;

class PredictStateTest : public ::testing::Test {
 protected:
  PredictStateTest() : models_(testing::DefaultParams()) {}
  ChainModels models_;
};

TEST_F(PredictStateTest, RootFromWorld) {
  WorldState w = KickerWorld(Vector2D(5, 3));
  AddTeammate(&w, 9, Vector2D(20, 0));
  AddOpponent(&w, 1, Vector2D(50, 0), 180.0, true);
  AddOpponent(&w, 4, Vector2D(30, 0));
  AddOpponent(&w, 5, Vector2D(25, 5));
  const PredictState s = PredictState::FromWorld(w, models_);
  EXPECT_TRUE(s.exact);
  EXPECT_EQ(s.holder_unum, 10);
  EXPECT_EQ(s.num_teammates, 2);
  EXPECT_EQ(s.num_opponents, 3);
  EXPECT_DOUBLE_EQ(s.offside_line_x, 30.0);
  ASSERT_NE(s.FindTeammate(9), nullptr);
  EXPECT_EQ(s.FindTeammate(3), nullptr);
  // Ball out of reach: nobody holds it.
  w.ball.pos = Vector2D(10, 3);
  EXPECT_EQ(PredictState::FromWorld(w, models_).holder_unum, 0);
}

TEST_F(PredictStateTest, PassMovesReceiverAndOpponentsChase) {
  WorldState w = KickerWorld(Vector2D(0, 0));
  AddTeammate(&w, 9, Vector2D(20, 0));
  AddOpponent(&w, 4, Vector2D(30, 0));
  AddOpponent(&w, 5, Vector2D(20, 30));
  AddOpponent(&w, 6, Vector2D(-20, 30));
  const PredictState root = PredictState::FromWorld(w, models_);
  CooperativeAction pass;
  pass.kind = ActionKind::kPass;
  pass.kicker_unum = 10;
  pass.receiver_unum = 9;
  pass.ball_start = root.ball_pos;
  pass.target = Vector2D(20, 0);
  pass.duration_cycles = 10;

  SimpleOpponentPredictor::Options stay;
  stay.mode = SimpleOpponentPredictor::Mode::kStay;
  PredictState a, b;
  PredictAfter(root, pass, SimpleOpponentPredictor(models_, stay), &a);
  EXPECT_FALSE(a.exact);
  EXPECT_EQ(a.holder_unum, 9);
  EXPECT_EQ(a.spent_cycles, 10);
  EXPECT_EQ(a.ball_pos, Vector2D(20, 0));
  EXPECT_EQ(a.opponents[0].pos, Vector2D(30, 0));

  PredictAfter(root, pass, SimpleOpponentPredictor(models_), &b);
  const double vmax = models_.type(0).type.real_speed_max;
  // The two nearest chase at full speed (stopping short), the third follows.
  EXPECT_NEAR(b.opponents[0].pos.x, 30.0 - std::min(10 * vmax, 9.0), 1e-9);
  EXPECT_NEAR(b.opponents[1].pos.Dist(Vector2D(20, 30)), 10 * vmax, 1e-9);
  EXPECT_NEAR(b.opponents[2].pos.Dist(Vector2D(-20, 30)), 10 * vmax * 0.3, 1e-9);
}

TEST_F(PredictStateTest, StalenessNearTheirBoxCanDiffer) {
  SimpleOpponentPredictor::Options o;
  o.mode = SimpleOpponentPredictor::Mode::kStay;
  o.staleness_factor = 0.5;
  EXPECT_DOUBLE_EQ(o.StalenessAt(30.0), 0.5);  // no front factor: one factor everywhere
  o.staleness_front_x = 25.0;
  o.staleness_front_factor = 0.2;
  EXPECT_DOUBLE_EQ(o.StalenessAt(10.0), 0.5);
  EXPECT_DOUBLE_EQ(o.StalenessAt(25.0), 0.2);
  // The planner reads the perceived opponents with the factor of where the
  // ball is: an opponent unseen for 10 cycles is 5 cycles nearer in our
  // half, 2 at their box.
  ChainConfig config;
  config.opponents = o;
  ChainPlanner planner(models_, config);
  for (const double x : {0.0, 30.0}) {
    WorldState w = KickerWorld(Vector2D(x, 0));
    AddOpponent(&w, 1, Vector2D(50, 0), 180.0, true);
    AddOpponent(&w, 4, Vector2D(x + 8.0, 8.0));
    w.opponents.back().pos_count = 10;
    const ChainResult r = planner.Plan(w, SearchClock::TimePoint::max());
    const PredictState& s = r.final_state;
    int stale = -1;
    for (int i = 0; i < s.num_opponents; ++i) {
      if (s.opponents[static_cast<size_t>(i)].unum == 4) {
        stale = s.opponents[static_cast<size_t>(i)].stale_cycles;
      }
    }
    EXPECT_EQ(stale, x < 25.0 ? 5 : 2) << "ball x " << x;
  }
}

}  // namespace
}  // namespace ss2d::chain
