// Regression test for a bug found with ss2d-world-accuracy: after a goal
// BallTracker turned the referee's move of the ball into a velocity.
#include <gtest/gtest.h>

#include "service/world/perception/ball_tracker.h"

namespace ss2d {
namespace {

// Regression (match 1, player 10, cycle 4597): the ball was last seen in
// the goal (-54.8, 5.6); after the goal the referee put it at the centre
// and the next see was a close-by (B) without velocity. The velocity was
// re-estimated from the two sees as 25.8 m/cycle, and the ball "flew" to
// x = 430 m while unseen.
double VelocityAfterJump(double first_dist) {
  const ServerParam sp;
  BallTracker bt;
  brain::v1::SeenBall first;
  first.set_in_view(true);
  first.set_distance(first_dist);
  first.set_direction(0.0);
  first.set_dist_change(0.0);
  first.set_dir_change(0.0);
  bt.OnSee(first, {-0.5, 0.0}, 0.0, {}, sp);
  bt.Predict(sp, true);
  bt.Predict(sp, true);
  brain::v1::SeenBall close;  // (B): no velocity
  close.set_in_view(false);
  close.set_distance(0.5);
  close.set_direction(0.0);
  bt.OnSee(close, {-0.5, 0.0}, 0.0, {}, sp);
  EXPECT_NEAR(bt.state().pos.x, 0.0, 1e-9);
  return bt.state().vel.x;
}

TEST(BallFilterTest, RefereeMoveIsNotAVelocity) {
  // 54 m in two steps: moved by the referee.
  EXPECT_NEAR(VelocityAfterJump(54.5), 0.0, 1e-9);
  // 4 m in two steps: rolled, mean velocity at this step's decay.
  EXPECT_NEAR(VelocityAfterJump(4.5), -4.0 / 2.0 * 0.94, 1e-9);
}

}  // namespace
}  // namespace ss2d
