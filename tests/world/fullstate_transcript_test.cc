// Replays tests/data/player_v18_fullstate.txt (a real rcssserver 19 run:
// one left-side player, fullstate every cycle) through the proxy's parser
// and the FullStateWorldModel, and checks the state against the fullstate
// lines themselves.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "client-agent/protocol/server_message_parser.h"
#include "service/world/fullstate_world_model.h"

namespace ss2d {
namespace {

namespace pb = brain::v1;

std::vector<pb::ServerMessage> ReadTranscript(const std::string& name) {
  std::ifstream in(std::string(SS2D_TEST_DATA_DIR) + "/" + name);
  std::vector<pb::ServerMessage> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    absl::StatusOr<pb::ServerMessage> m = agent::ParseServerMessage(line);
    if (m.ok()) out.push_back(*std::move(m));
  }
  return out;
}

TEST(FullStateTranscriptTest, ReplayMatchesFullstates) {
  const std::vector<pb::ServerMessage> messages = ReadTranscript("player_v18_fullstate.txt");
  ASSERT_GT(messages.size(), 100u);

  // The hello: everything up to the first sensation.
  pb::Hello hello;
  size_t i = 0;
  for (; i < messages.size(); ++i) {
    const pb::ServerMessage& m = messages[i];
    if (m.has_init()) {
      *hello.mutable_init()->mutable_init() = m.init();
    } else if (m.has_server_param()) {
      *hello.mutable_init()->mutable_server_param() = m.server_param();
    } else if (m.has_player_param()) {
      *hello.mutable_init()->mutable_player_param() = m.player_param();
    } else if (m.has_player_type()) {
      *hello.mutable_init()->add_player_types() = m.player_type();
    } else if (m.has_reply()) {
      continue;
    } else {
      break;
    }
  }
  hello.set_side(hello.init().init().side());
  hello.set_unum(hello.init().init().unum());
  ASSERT_EQ(hello.init().player_types_size(), 18);

  FullStateWorldModel wm;
  const absl::Status init = wm.Init(hello);
  ASSERT_TRUE(init.ok()) << init;
  EXPECT_EQ(wm.params().types.size(), 18u);
  EXPECT_EQ(wm.params().server.half_time_cycles, 3000);
  EXPECT_TRUE(wm.params().server.fullstate_l);
  EXPECT_EQ(wm.state().play_mode.mode, GameMode::kBeforeKickOff);
  EXPECT_EQ(wm.state().self.unum, 1);

  int fullstates = 0;
  int max_stopped = 0;
  bool saw_kick_off = false;
  for (; i < messages.size(); ++i) {
    const pb::ServerMessage& m = messages[i];
    wm.Apply(m);
    const WorldState& s = wm.state();
    max_stopped = std::max(max_stopped, s.stopped_cycles);
    if (s.play_mode == PlayMode{GameMode::kKickOff, ModeSide::kOurs}) saw_kick_off = true;
    if (!m.has_fullstate()) continue;
    ++fullstates;
    const pb::FullState& fs = m.fullstate();
    EXPECT_EQ(s.cycle, fs.time());
    EXPECT_TRUE(s.self.localized);
    ASSERT_EQ(fs.players_size(), 1);
    // Left side: our frame is the server's.
    EXPECT_DOUBLE_EQ(s.self.pos.x, fs.players(0).x());
    EXPECT_DOUBLE_EQ(s.self.pos.y, fs.players(0).y());
    EXPECT_DOUBLE_EQ(s.ball.pos.x, fs.ball().x());
    EXPECT_DOUBLE_EQ(s.ball.vel.y, fs.ball().vy());
    EXPECT_DOUBLE_EQ(s.self.stamina, fs.players(0).stamina());
    EXPECT_EQ(s.play_mode, ParsePlayMode(fs.play_mode(), true));
  }
  EXPECT_EQ(fullstates, 49);
  EXPECT_TRUE(saw_kick_off);
  // The last lines: free_kick_fault_l at a standing clock (36).
  EXPECT_EQ(wm.state().cycle, 36);
  EXPECT_EQ(wm.state().play_mode, (PlayMode{GameMode::kFreeKickFault, ModeSide::kOurs}));
  EXPECT_GE(wm.state().stopped_cycles, 7);
  EXPECT_GE(max_stopped, 4);  // before kick-off, the clock stood at 0
}

}  // namespace
}  // namespace ss2d
