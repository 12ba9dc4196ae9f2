#include "service/world/param_convert.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ss2d {
namespace {

namespace pb = brain::v1;

pb::PlayerType ProtoType(int id, double decay) {
  pb::PlayerType t;
  t.set_id(id);
  t.set_player_decay(decay);
  t.set_kickable_margin(0.7 + 0.01 * id);
  t.set_dash_power_rate(0.006);
  t.set_effort_max(1.0);
  t.set_effort_min(0.6);
  return t;
}

TEST(MatchParamsFromProtoTest, EmptyGivesDefaults) {
  absl::StatusOr<MatchParams> mp = MatchParamsFromProto(pb::InitParams{});
  ASSERT_TRUE(mp.ok()) << mp.status();
  const ServerParam def;
  EXPECT_DOUBLE_EQ(mp->server.ball_decay, def.ball_decay);
  EXPECT_EQ(mp->server.half_time_cycles, 3000);
  ASSERT_EQ(mp->types.size(), 1u);
  EXPECT_EQ(mp->types[0].id, 0);
  EXPECT_NEAR(mp->types[0].kickable_area, 1.085, 1e-9);
  EXPECT_GT(mp->types[0].real_speed_max, 0.0);
}

TEST(MatchParamsFromProtoTest, CopiesFieldsAndConvertsHalfTime) {
  pb::InitParams init;
  pb::ServerParam* sp = init.mutable_server_param();
  sp->set_ball_decay(0.9);
  sp->set_maxpower(120);
  sp->set_maxneckang(80);
  sp->set_half_time(300);
  sp->set_simulator_step(50);
  sp->set_catch_ban_cycle(7);
  sp->set_use_offside(false);
  sp->set_fullstate_l(true);
  sp->set_goal_width(20);
  absl::StatusOr<MatchParams> mp = MatchParamsFromProto(init);
  ASSERT_TRUE(mp.ok()) << mp.status();
  EXPECT_DOUBLE_EQ(mp->server.ball_decay, 0.9);
  EXPECT_DOUBLE_EQ(mp->server.max_power, 120);
  EXPECT_DOUBLE_EQ(mp->server.max_neck_angle, 80);
  EXPECT_EQ(mp->server.simulator_step_ms, 50);
  EXPECT_EQ(mp->server.half_time_cycles, 6000);  // 300 s at 50 ms
  EXPECT_EQ(mp->server.catch_ban_cycle, 7);
  EXPECT_FALSE(mp->server.use_offside);
  EXPECT_TRUE(mp->server.fullstate_l);
  EXPECT_DOUBLE_EQ(mp->server.goal_width, 20);
  // Untouched fields keep their defaults.
  EXPECT_DOUBLE_EQ(mp->server.player_decay, ServerParam{}.player_decay);
}

TEST(MatchParamsFromProtoTest, TypesIndexedByIdWithDerivedValues) {
  pb::InitParams init;
  // Out of order on purpose.
  *init.add_player_types() = ProtoType(2, 0.45);
  *init.add_player_types() = ProtoType(0, 0.4);
  *init.add_player_types() = ProtoType(1, 0.35);
  init.mutable_player_param()->set_player_types(3);
  absl::StatusOr<MatchParams> mp = MatchParamsFromProto(init);
  ASSERT_TRUE(mp.ok()) << mp.status();
  ASSERT_EQ(mp->types.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(mp->types[static_cast<size_t>(i)].id, i);
  EXPECT_DOUBLE_EQ(mp->types[2].player_decay, 0.45);
  EXPECT_NEAR(mp->types[1].kickable_area, 0.3 + 0.085 + 0.71, 1e-9);
  EXPECT_GT(mp->types[1].cycles_to_reach_max_speed, 0);
  EXPECT_EQ(&mp->Type(2), &mp->types[2]);
  // Absent type fields fall back to the server parameter.
  EXPECT_DOUBLE_EQ(mp->types[0].inertia_moment, ServerParam{}.inertia_moment);
}

TEST(MatchParamsFromProtoTest, TypeDefaultsFollowServerParams) {
  pb::InitParams init;
  init.mutable_server_param()->set_player_size(0.4);
  pb::PlayerType t;
  t.set_id(0);
  *init.add_player_types() = t;
  absl::StatusOr<MatchParams> mp = MatchParamsFromProto(init);
  ASSERT_TRUE(mp.ok()) << mp.status();
  EXPECT_DOUBLE_EQ(mp->types[0].player_size, 0.4);
}

class BadServerParamTest : public ::testing::TestWithParam<std::pair<const char*, double>> {};

TEST_P(BadServerParamTest, IsInvalidArgument) {
  pb::InitParams init;
  pb::ServerParam* sp = init.mutable_server_param();
  const auto& [name, value] = GetParam();
  const std::string n = name;
  if (n == "ball_decay") sp->set_ball_decay(value);
  if (n == "player_decay") sp->set_player_decay(value);
  if (n == "ball_size") sp->set_ball_size(value);
  if (n == "simulator_step") sp->set_simulator_step(value);
  if (n == "half_time") sp->set_half_time(value);
  if (n == "minpower") sp->set_minpower(value);
  if (n == "kickable_margin") sp->set_kickable_margin(value);
  absl::StatusOr<MatchParams> mp = MatchParamsFromProto(init);
  ASSERT_FALSE(mp.ok()) << name << " = " << value;
  EXPECT_EQ(mp.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(mp.status().message().find(name), std::string::npos) << mp.status();
}

INSTANTIATE_TEST_SUITE_P(
    Values, BadServerParamTest,
    ::testing::Values(std::make_pair("ball_decay", 1.0), std::make_pair("ball_decay", 0.0),
                      std::make_pair("ball_decay", std::numeric_limits<double>::quiet_NaN()),
                      std::make_pair("player_decay", 1.5), std::make_pair("ball_size", -1.0),
                      std::make_pair("simulator_step", 0.0),
                      std::make_pair("half_time", std::numeric_limits<double>::infinity()),
                      std::make_pair("minpower", 200.0), std::make_pair("kickable_margin", 0.0)));

TEST(MatchParamsFromProtoTest, BadTypesAreInvalidArgument) {
  {
    pb::InitParams init;  // ids must be 0..N-1
    *init.add_player_types() = ProtoType(0, 0.4);
    *init.add_player_types() = ProtoType(2, 0.4);
    EXPECT_EQ(MatchParamsFromProto(init).status().code(), absl::StatusCode::kInvalidArgument);
  }
  {
    pb::InitParams init;  // duplicate id
    *init.add_player_types() = ProtoType(0, 0.4);
    *init.add_player_types() = ProtoType(0, 0.4);
    EXPECT_EQ(MatchParamsFromProto(init).status().code(), absl::StatusCode::kInvalidArgument);
  }
  {
    pb::InitParams init;  // decay out of (0, 1)
    *init.add_player_types() = ProtoType(0, 1.2);
    const absl::Status s = MatchParamsFromProto(init).status();
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
    EXPECT_NE(s.message().find("player_decay"), std::string::npos) << s;
  }
  {
    pb::InitParams init;  // missing id
    pb::PlayerType t = ProtoType(0, 0.4);
    t.clear_id();
    *init.add_player_types() = t;
    EXPECT_EQ(MatchParamsFromProto(init).status().code(), absl::StatusCode::kInvalidArgument);
  }
  {
    pb::InitParams init;  // too many types
    for (int i = 0; i <= kMaxPlayerTypes; ++i) *init.add_player_types() = ProtoType(i, 0.4);
    EXPECT_EQ(MatchParamsFromProto(init).status().code(), absl::StatusCode::kInvalidArgument);
  }
  {
    pb::InitParams init;  // count disagrees with player_param
    *init.add_player_types() = ProtoType(0, 0.4);
    init.mutable_player_param()->set_player_types(18);
    EXPECT_EQ(MatchParamsFromProto(init).status().code(), absl::StatusCode::kInvalidArgument);
  }
  {
    pb::InitParams init;  // kickable_margin NaN
    pb::PlayerType t = ProtoType(0, 0.4);
    t.set_kickable_margin(std::numeric_limits<double>::quiet_NaN());
    *init.add_player_types() = t;
    EXPECT_EQ(MatchParamsFromProto(init).status().code(), absl::StatusCode::kInvalidArgument);
  }
}

TEST(MatchParamsFromProtoTest, SixtyFourTypesAreFine) {
  pb::InitParams init;
  for (int i = 0; i < kMaxPlayerTypes; ++i) *init.add_player_types() = ProtoType(i, 0.4);
  absl::StatusOr<MatchParams> mp = MatchParamsFromProto(init);
  ASSERT_TRUE(mp.ok()) << mp.status();
  EXPECT_EQ(mp->types.size(), static_cast<size_t>(kMaxPlayerTypes));
}

}  // namespace
}  // namespace ss2d
