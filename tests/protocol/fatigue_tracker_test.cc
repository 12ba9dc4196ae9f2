// FatigueTracker on velocities from rcssserver's movement model.
#include "client-agent/coach/fatigue_tracker.h"

#include <gtest/gtest.h>

#include <vector>

namespace ss2d::agent {
namespace {

class FatigueTrackerTest : public ::testing::Test {
 protected:
  FatigueTrackerTest() {
    sp_.half_time_cycles = 3000;
    types_.resize(2);
    types_[1].player_decay = 0.5;
    types_[1].dash_power_rate = 0.007;
  }
  ServerParam sp_;
  std::vector<PlayerType> types_;
};

TEST_F(FatigueTrackerTest, SumsTheDashesThatExplainTheVelocityAndResetsEachHalf) {
  FatigueTracker tracker(types_, sp_);
  tracker.StartPlayer(9, 1);
  const PlayerType& type = types_[1];
  // rcssserver: vel += power * dash_power_rate * effort (in the dash
  // direction); pos += vel; vel *= decay. see_global shows the decayed vel.
  Vector2D vel;
  int t = 100;
  tracker.Observe(t, 9, vel, false);
  for (int i = 0; i < 10; ++i) {
    vel = (vel + Vector2D(60.0 * type.dash_power_rate, 0.0)) * type.player_decay;
    tracker.Observe(++t, 9, vel, false);
  }
  EXPECT_NEAR(tracker.Spent(9), 600.0, 1e-6);
  // Gliding (no dash) costs nothing.
  for (int i = 0; i < 10; ++i) {
    vel = vel * type.player_decay;
    tracker.Observe(++t, 9, vel, false);
  }
  EXPECT_NEAR(tracker.Spent(9), 600.0, 1e-6);
  // A gap, or a move by the rules, pairs no two cycles.
  tracker.Observe(t + 5, 9, Vector2D(0.5, 0.0), false);
  tracker.Observe(t + 6, 9, Vector2D(0.0, 0.0), true);
  EXPECT_NEAR(tracker.Spent(9), 600.0, 1e-6);
  // A dash at 100 after a stop, and one above max_dash_power, count 100.
  tracker.Observe(t + 7, 9, Vector2D(0.0, 0.0), false);
  tracker.Observe(t + 8, 9, Vector2D(2.0, 0.0), false);
  EXPECT_NEAR(tracker.Spent(9), 700.0, 1e-6);
  // A small wobble (player_rand's noise) is not a dash.
  tracker.Observe(t + 9, 9, Vector2D(2.0, 0.0) * type.player_decay + Vector2D(0.02, 0.0), false);
  EXPECT_NEAR(tracker.Spent(9), 700.0, 1e-6);
  // Half time: the capacity comes back, the count starts again.
  tracker.Observe(3001, 9, Vector2D(0.0, 0.0), false);
  tracker.Observe(3002, 9, Vector2D(30.0 * type.dash_power_rate * type.player_decay, 0.0), false);
  EXPECT_NEAR(tracker.Spent(9), 30.0, 1e-6);
  // A substitute starts fresh; unknown players have spent nothing.
  tracker.StartPlayer(9, 1);
  EXPECT_DOUBLE_EQ(tracker.Spent(9), 0.0);
  EXPECT_DOUBLE_EQ(tracker.Spent(0), 0.0);
  EXPECT_DOUBLE_EQ(tracker.Spent(12), 0.0);
}

}  // namespace
}  // namespace ss2d::agent
