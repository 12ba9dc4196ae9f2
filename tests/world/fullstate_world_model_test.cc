// FullStateWorldModel on messages built by hand from
// tests/data/player_v18_fullstate.txt (left side, unum 1) and on
// constructed right-side fullstates (the 180-degree frame flip).
#include "service/world/fullstate_world_model.h"

#include <gtest/gtest.h>

namespace ss2d {
namespace {

namespace pb = brain::v1;

pb::Hello MakeHello(pb::Side side, int unum, const std::string& mode = "before_kick_off") {
  pb::Hello hello;
  hello.set_side(side);
  hello.set_unum(unum);
  hello.set_use_fullstate(true);
  pb::InitReply* init = hello.mutable_init()->mutable_init();
  init->set_side(side);
  init->set_unum(unum);
  init->set_play_mode(mode);
  pb::PlayerType* t0 = hello.mutable_init()->add_player_types();
  t0->set_id(0);
  pb::PlayerType* t1 = hello.mutable_init()->add_player_types();
  t1->set_id(1);
  t1->set_player_decay(0.361904);
  t1->set_inertia_moment(4.04759);
  return hello;
}

pb::ServerMessage Referee(int time, const std::string& msg) {
  pb::ServerMessage m;
  m.mutable_hear()->set_time(time);
  m.mutable_hear()->set_referee(msg);
  return m;
}

pb::ServerMessage SenseBody(int time, double stamina, double head_angle) {
  pb::ServerMessage m;
  pb::SenseBody* sb = m.mutable_sense_body();
  sb->set_time(time);
  sb->set_stamina(stamina);
  sb->set_effort(1.0);
  sb->set_stamina_capacity(130600);
  sb->set_head_angle(head_angle);
  return m;
}

pb::FullStatePlayer* AddPlayer(pb::FullState* fs, pb::Side side, int unum, double x, double y,
                               double vx, double vy, double body, double neck) {
  pb::FullStatePlayer* p = fs->add_players();
  p->set_side(side);
  p->set_unum(unum);
  p->set_x(x);
  p->set_y(y);
  p->set_vx(vx);
  p->set_vy(vy);
  p->set_body(body);
  p->set_neck(neck);
  p->set_stamina(8000);
  p->set_effort(1);
  p->set_recovery(1);
  p->set_stamina_capacity(130600);
  return p;
}

// (fullstate 3 (pmode play_on) ... (score 0 0) ((b) 1.0396 -0.0282409 0.977226 -0.0265464)
//  ((p l 1 0) -0.355803 0.184068 -0.00726954 -0.000380051 0 60 ... (stamina 8000 1 1 130520) k))
pb::ServerMessage FullState3() {
  pb::ServerMessage m;
  pb::FullState* fs = m.mutable_fullstate();
  fs->set_time(3);
  fs->set_play_mode("play_on");
  fs->mutable_ball()->set_x(1.0396);
  fs->mutable_ball()->set_y(-0.0282409);
  fs->mutable_ball()->set_vx(0.977226);
  fs->mutable_ball()->set_vy(-0.0265464);
  pb::FullStatePlayer* p =
      AddPlayer(fs, pb::SIDE_LEFT, 1, -0.355803, 0.184068, -0.00726954, -0.000380051, 0, 60);
  p->set_stamina_capacity(130520);
  p->set_kicking(true);
  return m;
}

pb::DecisionRequest Request(std::initializer_list<pb::ServerMessage> messages) {
  pb::DecisionRequest r;
  for (const auto& m : messages) *r.add_messages() = m;
  return r;
}

TEST(FullStateWorldModelTest, UsableBeforeFirstFullstate) {
  FullStateWorldModel wm;
  ASSERT_TRUE(wm.Init(MakeHello(pb::SIDE_LEFT, 1)).ok());
  const WorldState& s = wm.state();
  EXPECT_EQ(s.our_side, Side::kLeft);
  EXPECT_EQ(s.self.unum, 1);
  EXPECT_EQ(s.play_mode.mode, GameMode::kBeforeKickOff);
  EXPECT_FALSE(s.self.localized);
  EXPECT_FALSE(s.from_fullstate);
  EXPECT_EQ(wm.params().types.size(), 2u);

  // (sense_body 0 ... (stamina 8000 1 130600) ... (head_angle 0) ...)
  wm.Update(Request({SenseBody(0, 8000, 0)}));
  EXPECT_EQ(wm.state().cycle, 0);
  EXPECT_DOUBLE_EQ(wm.state().self.stamina, 8000);
  EXPECT_FALSE(wm.has_fullstate());
}

TEST(FullStateWorldModelTest, TranscriptLinesLeftSide) {
  FullStateWorldModel wm;
  ASSERT_TRUE(wm.Init(MakeHello(pb::SIDE_LEFT, 1)).ok());

  // (fullstate 0 (pmode before_kick_off) ... ((b) 0 0 0 0) ((p l 1 0) -3 -37 0 0 0 0 ...))
  pb::ServerMessage fs0;
  fs0.mutable_fullstate()->set_time(0);
  fs0.mutable_fullstate()->set_play_mode("before_kick_off");
  AddPlayer(fs0.mutable_fullstate(), pb::SIDE_LEFT, 1, -3, -37, 0, 0, 0, 0);
  wm.Update(Request({SenseBody(0, 8000, 0), fs0}));
  EXPECT_TRUE(wm.state().self.localized);
  EXPECT_EQ(wm.state().self.pos, Vector2D(-3, -37));
  EXPECT_EQ(wm.state().stopped_cycles, 0);

  // The clock stands at 0 for the next sense_bodies.
  wm.Update(Request({SenseBody(0, 8000, 0)}));
  wm.Update(Request({SenseBody(0, 8000, 0)}));
  EXPECT_EQ(wm.state().stopped_cycles, 2);

  // (hear 0 referee kick_off_l) then (sense_body 1 ...)
  wm.Update(Request({Referee(0, "kick_off_l"), SenseBody(1, 8000, 0)}));
  EXPECT_EQ(wm.state().play_mode, (PlayMode{GameMode::kKickOff, ModeSide::kOurs}));
  EXPECT_EQ(wm.state().stopped_cycles, 0);
  EXPECT_EQ(wm.state().cycle, 1);

  // (hear 2 referee play_on), (sense_body 3 ... (head_angle 59)), fullstate 3.
  wm.Update(Request({Referee(2, "play_on"), SenseBody(3, 8000, 59), FullState3()}));
  const WorldState& s = wm.state();
  EXPECT_EQ(s.cycle, 3);
  EXPECT_TRUE(s.play_mode.IsPlayOn());
  EXPECT_NEAR(s.ball.pos.x, 1.0396, 1e-9);
  EXPECT_NEAR(s.ball.pos.y, -0.0282409, 1e-9);
  EXPECT_NEAR(s.ball.vel.x, 0.977226, 1e-9);
  EXPECT_EQ(s.ball.pos_count, 0);
  EXPECT_NEAR(s.self.pos.x, -0.355803, 1e-9);
  EXPECT_NEAR(s.self.vel.y, -0.000380051, 1e-12);
  EXPECT_DOUBLE_EQ(s.self.neck, 60);  // fullstate overrides sense_body's 59
  EXPECT_DOUBLE_EQ(s.self.stamina_capacity, 130520);
  EXPECT_TRUE(s.teammates.empty());
  EXPECT_TRUE(s.opponents.empty());
  EXPECT_TRUE(s.from_fullstate);

  // (hear 36 referee free_kick_fault_l): we committed it.
  wm.Update(Request({Referee(36, "free_kick_fault_l")}));
  EXPECT_EQ(wm.state().play_mode, (PlayMode{GameMode::kFreeKickFault, ModeSide::kOurs}));
  EXPECT_TRUE(wm.state().play_mode.IsTheirSetPlay());
  // Unknown referee events keep the mode.
  wm.Update(Request({Referee(36, "foul_l"), Referee(36, "yellow_card_l_1")}));
  EXPECT_EQ(wm.state().play_mode.mode, GameMode::kFreeKickFault);
}

TEST(FullStateWorldModelTest, RightSideIsRotated) {
  FullStateWorldModel wm;
  ASSERT_TRUE(wm.Init(MakeHello(pb::SIDE_RIGHT, 7)).ok());
  pb::ServerMessage m;
  pb::FullState* fs = m.mutable_fullstate();
  fs->set_time(120);
  fs->set_play_mode("kick_in_r");
  fs->set_score_our(2);
  fs->set_score_their(1);
  fs->mutable_ball()->set_x(10);
  fs->mutable_ball()->set_y(-5);
  fs->mutable_ball()->set_vx(1);
  fs->mutable_ball()->set_vy(0.5);
  AddPlayer(fs, pb::SIDE_RIGHT, 7, 20, 10, -0.3, 0.2, 30, -40)->set_type(1);
  pb::FullStatePlayer* g = AddPlayer(fs, pb::SIDE_RIGHT, 1, 50, 0, 0, 0, 180, 0);
  g->set_goalie(true);
  AddPlayer(fs, pb::SIDE_LEFT, 9, -30, 12, 0, 0, -90, 0)->set_type(5);
  wm.Update(Request({m}));

  const WorldState& s = wm.state();
  EXPECT_EQ(s.our_side, Side::kRight);
  EXPECT_EQ(s.play_mode, (PlayMode{GameMode::kKickIn, ModeSide::kOurs}));
  // The server sends the fullstate score ours-first, for either side.
  EXPECT_EQ(s.our_score, 2);
  EXPECT_EQ(s.their_score, 1);
  EXPECT_EQ(s.ball.pos, Vector2D(-10, 5));
  EXPECT_EQ(s.ball.vel, Vector2D(-1, -0.5));
  EXPECT_EQ(s.self.pos, Vector2D(-20, -10));
  EXPECT_EQ(s.self.vel, Vector2D(0.3, -0.2));
  EXPECT_DOUBLE_EQ(s.self.body, -150);
  EXPECT_DOUBLE_EQ(s.self.neck, -40);  // relative: not rotated
  EXPECT_EQ(s.self.type_id, 1);
  ASSERT_EQ(s.teammates.size(), 1u);
  EXPECT_TRUE(s.teammates[0].goalie);
  EXPECT_TRUE(s.teammates[0].ours);
  EXPECT_EQ(s.teammates[0].pos, Vector2D(-50, 0));
  EXPECT_NEAR(s.teammates[0].body, 0, 1e-9);
  ASSERT_EQ(s.opponents.size(), 1u);
  EXPECT_FALSE(s.opponents[0].ours);
  EXPECT_EQ(s.opponents[0].unum, 9);
  EXPECT_EQ(s.opponents[0].type_id, 5);
  EXPECT_EQ(s.opponents[0].pos, Vector2D(30, -12));
  EXPECT_DOUBLE_EQ(s.opponents[0].body, 90);
  // Round trip back to the server frame.
  EXPECT_EQ(ToGlobal(s.self.pos, s.our_side), Vector2D(20, 10));
  EXPECT_DOUBLE_EQ(AngleToGlobal(s.self.body, s.our_side), 30);
}

TEST(FullStateWorldModelTest, GoalsUpdateScoreAndMode) {
  FullStateWorldModel wm;
  ASSERT_TRUE(wm.Init(MakeHello(pb::SIDE_RIGHT, 3, "play_on")).ok());
  EXPECT_TRUE(wm.state().play_mode.IsPlayOn());
  wm.Update(Request({Referee(100, "goal_r_1")}));
  EXPECT_EQ(wm.state().our_score, 1);
  EXPECT_EQ(wm.state().their_score, 0);
  EXPECT_EQ(wm.state().play_mode, (PlayMode{GameMode::kGoal, ModeSide::kOurs}));
  EXPECT_TRUE(wm.state().play_mode.AllowsMove());
  wm.Update(Request({Referee(300, "goal_l_2")}));
  EXPECT_EQ(wm.state().their_score, 2);
  EXPECT_EQ(wm.state().play_mode.side, ModeSide::kTheirs);

  pb::ServerMessage score;
  score.mutable_score()->set_our(4);
  score.mutable_score()->set_their(5);
  wm.Update(Request({score, Referee(3000, "half_time")}));
  EXPECT_EQ(wm.state().our_score, 4);
  EXPECT_EQ(wm.state().their_score, 5);
  EXPECT_EQ(wm.state().play_mode.mode, GameMode::kBeforeKickOff);
  wm.Update(Request({Referee(6000, "time_up")}));
  EXPECT_EQ(wm.state().play_mode.mode, GameMode::kTimeOver);
}

TEST(FullStateWorldModelTest, PlayerTypeChanges) {
  FullStateWorldModel wm;
  pb::Hello hello = MakeHello(pb::SIDE_LEFT, 4);
  pb::ChangePlayerType* c = hello.mutable_init()->add_changes();
  c->set_unum(4);
  c->set_type(1);
  ASSERT_TRUE(wm.Init(hello).ok());
  EXPECT_EQ(wm.state().self.type_id, 1);

  pb::ServerMessage change;
  change.mutable_change_player_type()->set_unum(4);
  change.mutable_change_player_type()->set_type(0);
  wm.Update(Request({change}));
  EXPECT_EQ(wm.state().self.type_id, 0);
}

TEST(FullStateWorldModelTest, BadParamsFailInit) {
  FullStateWorldModel wm;
  pb::Hello hello = MakeHello(pb::SIDE_LEFT, 1);
  hello.mutable_init()->mutable_server_param()->set_ball_decay(2.0);
  const absl::Status s = wm.Init(hello);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
}

TEST(FullStateWorldModelTest, ReInitSamePlayerKeepsState) {
  FullStateWorldModel wm;
  ASSERT_TRUE(wm.Init(MakeHello(pb::SIDE_LEFT, 1)).ok());
  wm.Update(Request({SenseBody(3, 7000, 0), FullState3()}));
  ASSERT_TRUE(wm.has_fullstate());
  ASSERT_TRUE(wm.Init(MakeHello(pb::SIDE_LEFT, 1, "before_kick_off")).ok());
  EXPECT_TRUE(wm.has_fullstate());
  EXPECT_EQ(wm.state().cycle, 3);
  EXPECT_TRUE(wm.state().play_mode.IsPlayOn());
  // Another player: a fresh state.
  ASSERT_TRUE(wm.Init(MakeHello(pb::SIDE_LEFT, 2)).ok());
  EXPECT_FALSE(wm.has_fullstate());
  EXPECT_EQ(wm.state().cycle, 0);
}

TEST(FullStateWorldModelTest, OffsideLine) {
  FullStateWorldModel wm;
  ASSERT_TRUE(wm.Init(MakeHello(pb::SIDE_LEFT, 5)).ok());
  pb::ServerMessage m;
  pb::FullState* fs = m.mutable_fullstate();
  fs->set_play_mode("play_on");
  fs->mutable_ball()->set_x(5);
  AddPlayer(fs, pb::SIDE_LEFT, 5, 0, 0, 0, 0, 0, 0);
  AddPlayer(fs, pb::SIDE_LEFT, 2, -30, 0, 0, 0, 0, 0);
  AddPlayer(fs, pb::SIDE_RIGHT, 1, 50, 0, 0, 0, 0, 0)->set_goalie(true);
  AddPlayer(fs, pb::SIDE_RIGHT, 2, 20, 0, 0, 0, 0, 0);
  AddPlayer(fs, pb::SIDE_RIGHT, 3, 10, 0, 0, 0, 0, 0);
  wm.Update(Request({m}));
  EXPECT_DOUBLE_EQ(wm.state().offside_line_x, 20);
  EXPECT_DOUBLE_EQ(wm.state().our_defense_line_x, -30);
}

TEST(FullStateWorldModelTest, FactoryMakesAWorldModel) {
  std::unique_ptr<WorldModel> wm = MakeFullStateWorldModel();
  ASSERT_NE(wm, nullptr);
  EXPECT_TRUE(wm->Init(MakeHello(pb::SIDE_LEFT, 1)).ok());
  EXPECT_EQ(wm->state().self.unum, 1);
}

}  // namespace
}  // namespace ss2d
