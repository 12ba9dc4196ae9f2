#include "service/serving/proto_convert.h"

#include <gtest/gtest.h>

namespace ss2d::serving {
namespace {

namespace pb = ::ss2d::brain::v1;

TEST(ProtoConvertTest, NoBodyCommandLeavesBodyUnset) {
  EXPECT_FALSE(ToProto(PlayerCommands{}).has_body());
  EXPECT_TRUE(std::holds_alternative<std::monostate>(FromProto(pb::PlayerCommands{}).body));
}

TEST(ProtoConvertTest, DashStraightAheadHasNoDirection) {
  PlayerCommands commands;
  commands.body = DashCmd{80.0, 0.0};
  const pb::PlayerCommands proto = ToProto(commands);
  ASSERT_TRUE(proto.body().has_dash());
  EXPECT_EQ(proto.body().dash().power(), 80.0);
  EXPECT_FALSE(proto.body().dash().has_direction());
}

TEST(ProtoConvertTest, TackleWithoutFoulLeavesFoulAbsent) {
  PlayerCommands commands;
  commands.body = TackleCmd{30.0, false};
  EXPECT_FALSE(ToProto(commands).body().tackle().has_foul());
  commands.body = TackleCmd{30.0, true};
  EXPECT_TRUE(ToProto(commands).body().tackle().foul());
}

// Every body command survives ToProto -> FromProto.
TEST(ProtoConvertTest, BodyCommandsRoundTrip) {
  const BodyCmd bodies[] = {DashCmd{50.0, -90.0},  TurnCmd{33.0},   KickCmd{100.0, 45.0},
                            TackleCmd{10.0, true}, CatchCmd{-20.0}, MoveCmd{{-10.0, 5.5}}};
  for (const BodyCmd& body : bodies) {
    PlayerCommands commands;
    commands.body = body;
    const PlayerCommands back = FromProto(ToProto(commands));
    ASSERT_EQ(back.body.index(), body.index());
    if (const auto* dash = std::get_if<DashCmd>(&back.body)) {
      EXPECT_EQ(dash->power, 50.0);
      EXPECT_EQ(dash->direction, -90.0);
    } else if (const auto* turn = std::get_if<TurnCmd>(&back.body)) {
      EXPECT_EQ(turn->moment, 33.0);
    } else if (const auto* kick = std::get_if<KickCmd>(&back.body)) {
      EXPECT_EQ(kick->power, 100.0);
      EXPECT_EQ(kick->direction, 45.0);
    } else if (const auto* tackle = std::get_if<TackleCmd>(&back.body)) {
      EXPECT_EQ(tackle->direction, 10.0);
      EXPECT_TRUE(tackle->foul);
    } else if (const auto* catch_cmd = std::get_if<CatchCmd>(&back.body)) {
      EXPECT_EQ(catch_cmd->direction, -20.0);
    } else if (const auto* move = std::get_if<MoveCmd>(&back.body)) {
      EXPECT_EQ(move->pos.x, -10.0);
      EXPECT_EQ(move->pos.y, 5.5);
    }
  }
}

TEST(ProtoConvertTest, OtherCommandsRoundTrip) {
  PlayerCommands commands;
  commands.turn_neck = -45.0;
  commands.change_view = ViewWidthCmd::kWide;
  commands.say = "hi";
  commands.point_to = PointToCmd{false, 10.0, 30.0};
  commands.attention_to = AttentionCmd{false, true, 7};

  const pb::PlayerCommands proto = ToProto(commands);
  EXPECT_EQ(proto.turn_neck().moment(), -45.0);
  EXPECT_EQ(proto.change_view().width(), pb::VIEW_WIDTH_WIDE);
  EXPECT_EQ(proto.say().message(), "hi");

  const PlayerCommands back = FromProto(proto);
  EXPECT_EQ(back.turn_neck, -45.0);
  EXPECT_EQ(back.change_view, ViewWidthCmd::kWide);
  EXPECT_EQ(back.say, "hi");
  ASSERT_TRUE(back.point_to.has_value());
  EXPECT_FALSE(back.point_to->off);
  EXPECT_EQ(back.point_to->distance, 10.0);
  EXPECT_EQ(back.point_to->direction, 30.0);
  ASSERT_TRUE(back.attention_to.has_value());
  EXPECT_FALSE(back.attention_to->off);
  EXPECT_TRUE(back.attention_to->our_team);
  EXPECT_EQ(back.attention_to->unum, 7);
}

TEST(ProtoConvertTest, PointToOffAndAttentionOff) {
  PlayerCommands commands;
  commands.point_to = PointToCmd{true, 0.0, 0.0};
  commands.attention_to = AttentionCmd{true, true, 0};
  const pb::PlayerCommands proto = ToProto(commands);
  EXPECT_TRUE(proto.point_to().off());
  EXPECT_TRUE(proto.attention_to().off());
  EXPECT_EQ(proto.attention_to().unum(), 0);
}

}  // namespace
}  // namespace ss2d::serving
