#include "service/physics/player_model.h"

#include <gtest/gtest.h>

namespace ss2d {
namespace {

class PlayerModelTest : public ::testing::Test {
 protected:
  ServerParam sp_;
  PlayerType type_ = PlayerType{}.Derive(sp_);
  PlayerModel model_{sp_, type_};
};

TEST_F(PlayerModelTest, DashDirRate) {
  EXPECT_NEAR(model_.DashDirRate(0), 1.0, 1e-12);
  EXPECT_NEAR(model_.DashDirRate(45), 0.7, 1e-12);
  EXPECT_NEAR(model_.DashDirRate(90), 0.4, 1e-12);
  EXPECT_NEAR(model_.DashDirRate(-90), 0.4, 1e-12);
  EXPECT_NEAR(model_.DashDirRate(135), 0.55, 1e-12);
  EXPECT_NEAR(model_.DashDirRate(180), 0.7, 1e-12);
  EXPECT_NEAR(model_.DashDirRate(-180), 0.7, 1e-12);
}

TEST_F(PlayerModelTest, DashArgumentsAreNormalized) {
  EXPECT_DOUBLE_EQ(model_.NormalizeDashDir(37.4), 37.0);
  EXPECT_DOUBLE_EQ(model_.NormalizeDashDir(200.0), 180.0);
  EXPECT_DOUBLE_EQ(model_.NormalizeDashPower(120.0), 100.0);
  EXPECT_DOUBLE_EQ(model_.NormalizeDashPower(-50.0), 0.0);  // min_dash_power 0
}

TEST_F(PlayerModelTest, DashAccel) {
  Vector2D a = model_.DashAccel(0.0, 100.0, 0.0, 1.0);
  EXPECT_NEAR(a.x, 0.6, 1e-12);
  EXPECT_NEAR(a.y, 0.0, 1e-12);
  a = model_.DashAccel(90.0, 50.0, 0.0, 0.8);
  EXPECT_NEAR(a.x, 0.0, 1e-12);
  EXPECT_NEAR(a.y, 0.24, 1e-12);
  a = model_.DashAccel(0.0, 100.0, 180.0, 1.0);  // back dash, rate 0.7
  EXPECT_NEAR(a.x, -0.42, 1e-12);
  a = model_.DashAccel(0.0, 100.0, 90.0, 1.0);  // side dash, rate 0.4
  EXPECT_NEAR(a.y, 0.24, 1e-12);
}

TEST_F(PlayerModelTest, DashStaminaCostAndLimit) {
  StaminaState st;
  DashEffect e = model_.Dash(0.0, 80.0, 180.0, st);
  EXPECT_DOUBLE_EQ(e.consumed, 80.0);  // dir 180 costs like forward
  st.stamina = 20.0;                   // + extra_stamina 50 = 70 available
  e = model_.Dash(0.0, 100.0, 0.0, st);
  EXPECT_DOUBLE_EQ(e.consumed, 70.0);
  EXPECT_DOUBLE_EQ(e.power, 70.0);
  EXPECT_NEAR(e.accel.x, 0.42, 1e-12);
  // A server that allows negative power: back dash costs 2 * |power|.
  ServerParam sp = sp_;
  sp.min_dash_power = -100.0;
  const PlayerModel old(sp, type_);
  EXPECT_DOUBLE_EQ(old.DashStaminaCost(-50.0), 100.0);
  e = old.Dash(0.0, -50.0, 0.0, StaminaState());
  EXPECT_DOUBLE_EQ(e.consumed, 100.0);
  EXPECT_NEAR(e.accel.x, -0.3, 1e-12);
}

TEST_F(PlayerModelTest, TurnDependsOnSpeedAndInertia) {
  EXPECT_NEAR(model_.ActualTurn(180.0, 0.0), 180.0, 1e-12);
  EXPECT_NEAR(model_.ActualTurn(180.0, 1.0), 30.0, 1e-12);   // 1 + 5 * 1
  EXPECT_NEAR(model_.ActualTurn(400.0, 0.0), 180.0, 1e-12);  // clamped moment
  EXPECT_NEAR(model_.MomentForTurn(10.0, 0.2), 20.0, 1e-12);
  EXPECT_NEAR(model_.MomentForTurn(60.0, 1.0), 180.0, 1e-12);  // clamped
  EXPECT_EQ(model_.TurnCycles(90.0, 0.0), 1);
  // 30 (speed 1) + 60 (0.4) + 100 (0.16) >= 180.
  EXPECT_EQ(model_.TurnCycles(180.0, 1.0), 3);
  EXPECT_EQ(model_.TurnCycles(0.0, 1.0), 0);
  const BodyKinematics b = model_.StepTurn({Vector2D(), Vector2D(1.0, 0), 10.0}, 60.0);
  EXPECT_NEAR(b.body, 20.0, 1e-12);
  EXPECT_NEAR(b.pos.x, 1.0, 1e-12);
  EXPECT_NEAR(b.vel.x, 0.4, 1e-12);
}

TEST_F(PlayerModelTest, StepCapsOnlyWhenAccelerating) {
  BodyKinematics b = model_.Step({Vector2D(), Vector2D(1.0, 0), 0.0}, Vector2D(0.6, 0));
  EXPECT_NEAR(b.pos.x, 1.05, 1e-12);  // 1.6 capped to player_speed_max
  EXPECT_NEAR(b.vel.x, 0.42, 1e-12);
  b = model_.Step({Vector2D(), Vector2D(2.0, 0), 0.0});
  EXPECT_NEAR(b.pos.x, 2.0, 1e-12);
  EXPECT_NEAR(b.vel.x, 0.8, 1e-12);
  b = model_.Step({Vector2D(), Vector2D(), 0.0}, Vector2D(1.5, 0));  // accel cap 1.0
  EXPECT_NEAR(b.pos.x, 1.0, 1e-12);
}

TEST_F(PlayerModelTest, InertiaPos) {
  const Vector2D p = model_.InertiaPos(Vector2D(), Vector2D(1.0, 0), 2);
  EXPECT_NEAR(p.x, 1.4, 1e-12);
  EXPECT_NEAR(model_.InertiaFinalPos(Vector2D(), Vector2D(0.6, 0)).x, 1.0, 1e-12);
}

TEST_F(PlayerModelTest, StaminaRecovery) {
  StaminaState st{7920.0, 1.0, 1.0, 130600.0};
  st = model_.UpdateStamina(st);
  EXPECT_DOUBLE_EQ(st.stamina, 7965.0);
  EXPECT_DOUBLE_EQ(st.capacity, 130555.0);
  st = model_.UpdateStamina(st);  // only 35 fits below stamina_max
  EXPECT_DOUBLE_EQ(st.stamina, 8000.0);
  EXPECT_DOUBLE_EQ(st.capacity, 130520.0);
  // Replayed: dash 80 then recover, as the real server did.
  st = model_.StepStaminaDash(StaminaState{8000.0, 1.0, 1.0, 130600.0}, 80.0);
  EXPECT_DOUBLE_EQ(st.stamina, 7965.0);
}

TEST_F(PlayerModelTest, StaminaLowDecreasesRecoveryAndEffort) {
  StaminaState st{2000.0, 1.0, 1.0, 130600.0};
  st = model_.UpdateStamina(st);
  EXPECT_NEAR(st.recovery, 0.998, 1e-12);
  EXPECT_NEAR(st.effort, 0.995, 1e-12);
  EXPECT_NEAR(st.stamina, 2000.0 + 0.998 * 45.0, 1e-9);
  st = model_.UpdateStamina({5000.0, 0.9, 0.7, 130600.0});
  EXPECT_NEAR(st.effort, 0.91, 1e-12);
  EXPECT_NEAR(st.recovery, 0.7, 1e-12);
  st = model_.UpdateStamina({5000.0, 0.9, 1.0, 10.0});  // capacity limits
  EXPECT_NEAR(st.stamina, 5010.0, 1e-12);
  EXPECT_NEAR(st.capacity, 0.0, 1e-12);
  st = model_.UpdateStamina({100.0, 0.6, 0.5, 1000.0});  // floors
  EXPECT_NEAR(st.effort, 0.6, 1e-12);
  EXPECT_NEAR(st.recovery, 0.5, 1e-12);
}

}  // namespace
}  // namespace ss2d
