// Regression test for a bug found with ss2d-world-accuracy: SelfModel's
// dead reckoning let a player who ran into the pitch boundary (and saw no
// landmark) drift off to x = 138 m while the server held it at 57.5 m.
#include <gtest/gtest.h>

#include "service/params/player_type.h"
#include "service/world/perception/self_model.h"

namespace ss2d {
namespace {

TEST(SelfModelBoundTest, DeadReckoningStaysWithinPitchAndMargin) {
  const ServerParam sp;
  const PlayerType type = PlayerType{}.Derive(sp);
  SelfModel model;
  model.Reset(10, false);
  SelfPose pose;
  pose.pos = Vector2D(56.0, -20.0);
  pose.face = 0.0;
  model.OnLocalized(pose);
  brain::v1::SenseBody sb;
  sb.set_speed(0.36);
  sb.set_speed_direction(0.0);
  for (int i = 0; i < 50; ++i) model.OnSenseBody(sb, type, sp, true);
  EXPECT_DOUBLE_EQ(model.state().pos.x, sp.pitch_length / 2 + sp.pitch_margin);
  EXPECT_NEAR(model.state().pos.y, -20.0, 1e-9);
  // Inside the pitch the dead reckoning is unchanged: v / decay per step.
  pose.pos = Vector2D(0.0, 0.0);
  pose.face = 90.0;
  model.OnLocalized(pose);
  model.OnSenseBody(sb, type, sp, true);
  EXPECT_NEAR(model.state().pos.y, 0.36 / type.player_decay, 1e-9);
  EXPECT_NEAR(model.state().pos.x, 0.0, 1e-9);
}

}  // namespace
}  // namespace ss2d
