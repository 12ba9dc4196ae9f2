// CoachSession against the coach's side of a real rcssserver 19 transcript
// (tests/data/coach_run_player_v18.annotated.txt) and constructed messages.
#include "client-agent/coach/coach_session.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "tests/protocol/transcript.h"

namespace ss2d::agent {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// The server -> coach lines of the recorded run.
std::vector<std::string> CoachInbound() {
  std::vector<std::string> out;
  for (const testing::TranscriptLine& line :
       testing::ReadAnnotatedTranscript("coach_run_player_v18.annotated.txt")) {
    if (line.socket == "coach" && !line.client_to_server) out.push_back(line.message);
  }
  return out;
}

// Feeds the recorded lines up to (not including) the first one starting
// with `stop` (all when empty); returns every command sent.
std::vector<std::string> Feed(CoachSession* session, const std::vector<std::string>& lines,
                              const std::string& stop = "") {
  std::vector<std::string> sent;
  for (const std::string& m : lines) {
    if (!stop.empty() && m.rfind(stop, 0) == 0) break;
    for (std::string& c : session->OnMessage(m)) sent.push_back(std::move(c));
  }
  return sent;
}

TEST(CoachSessionTest, TranscriptHasTheCoachSide) {
  const std::vector<std::string> lines = CoachInbound();
  ASSERT_GT(lines.size(), 100u);
  EXPECT_EQ(lines.front(), "(init l ok)");
}

TEST(CoachSessionTest, EyeOnAfterInitAndDoneForEveryThink) {
  CoachOptions options;
  options.team = "TestTeam";
  options.substitute = false;
  CoachSession session(options);
  const std::vector<std::string> lines = CoachInbound();
  const std::vector<std::string> sent = Feed(&session, lines);
  ASSERT_FALSE(sent.empty());
  EXPECT_EQ(sent.front(), "(eye on)");
  EXPECT_EQ(session.side(), 'l');
  int thinks = 0;
  for (const std::string& m : lines) thinks += m == "(think)" ? 1 : 0;
  int dones = 0;
  for (const std::string& c : sent) dones += c == "(done)" ? 1 : 0;
  EXPECT_EQ(dones, thinks);
  EXPECT_EQ(sent.size(), 1u + static_cast<size_t>(thinks));  // no substitutions
  EXPECT_EQ(session.time(), 42);
  EXPECT_EQ(session.play_mode(), "free_kick_fault_l");
}

TEST(CoachSessionTest, SubstitutesEveryPlayerBeforeTheKickOffOnly) {
  CoachOptions options;
  options.team = "TestTeam";
  CoachSession session(options);
  const std::vector<std::string> lines = CoachInbound();
  // Up to the kick-off: params arrive, then thinks at time 0.
  const std::vector<std::string> sent = Feed(&session, lines, "(hear 0 referee kick_off_l)");
  ASSERT_TRUE(session.planned());
  std::vector<std::string> subs;
  for (const std::string& c : sent)
    if (c.rfind("(change_player_type ", 0) == 0) subs.push_back(c);
  ASSERT_FALSE(subs.empty());
  // The first round asks for all 11, each type once, by the plan.
  std::set<int> types;
  for (int unum = 1; unum <= 11; ++unum) {
    const int type = session.planned_types()[static_cast<size_t>(unum)];
    ASSERT_GE(type, 0) << unum;
    ASSERT_LT(type, 18) << unum;
    types.insert(type);
    EXPECT_EQ(subs[static_cast<size_t>(unum - 1)],
              "(change_player_type " + std::to_string(unum) + " " + std::to_string(type) + ")");
  }
  EXPECT_EQ(types.size(), 11u);
  // A round of substitutions goes out before the (done) of its think.
  const auto first = std::find(sent.begin(), sent.end(), subs.front());
  ASSERT_LE(first + 11, sent.end() - 1);
  EXPECT_EQ(*(first + 11), "(done)");
  // After the kick-off, nothing but (done).
  std::vector<std::string> after;
  bool past = false;
  for (const std::string& m : lines) {
    if (m.rfind("(hear 0 referee kick_off_l)", 0) == 0) past = true;
    if (!past) continue;
    for (std::string& c : session.OnMessage(m)) after.push_back(std::move(c));
  }
  for (const std::string& c : after) EXPECT_EQ(c, "(done)");
}

TEST(CoachSessionTest, ConfirmedPlayersAreNotAskedAgain) {
  CoachOptions options;
  options.retry_cycles = 1;
  CoachSession session(options);
  const std::vector<std::string> lines = CoachInbound();
  // Everything before the first think after the params.
  std::vector<std::string> head;
  bool have_types = false;
  for (const std::string& m : lines) {
    if (m.rfind("(hear 0 referee kick_off_l)", 0) == 0) break;
    head.push_back(m);
    if (m.rfind("(player_type (id 17)", 0) == 0) have_types = true;
    if (have_types && m == "(think)") break;
  }
  Feed(&session, head);
  ASSERT_TRUE(session.planned());
  const int type5 = session.planned_types()[5];
  session.OnMessage("(ok change_player_type 5 " + std::to_string(type5) + ")");
  session.OnMessage("(warning no_such_player)");
  EXPECT_EQ(session.confirmed(), 1);
  const std::vector<std::string> next = session.OnMessage("(think)");
  EXPECT_EQ(next.size(), 11u);  // 10 substitutions and (done)
  for (const std::string& c : next) EXPECT_THAT(c, ::testing::Not(HasSubstr("type 5 ")));
  EXPECT_EQ(next.back(), "(done)");
}

TEST(CoachSessionTest, MalformedMessagesAreSkippedAndTimeOverFinishes) {
  CoachSession session;
  EXPECT_TRUE(session.OnMessage("(init l").empty());
  EXPECT_TRUE(session.OnMessage(")(").empty());
  EXPECT_TRUE(session.OnMessage("()").empty());
  EXPECT_TRUE(session.OnMessage("(init q ok)").empty());
  EXPECT_EQ(session.parse_errors(), 4);
  EXPECT_FALSE(session.initialized());
  EXPECT_THAT(session.OnMessage("(init r ok)"), ElementsAre("(eye on)"));
  EXPECT_THAT(session.OnMessage("(think)"), ElementsAre("(done)"));
  EXPECT_FALSE(session.finished());
  session.OnMessage("(hear 6000 referee time_over)");
  EXPECT_FALSE(session.finished());
  EXPECT_THAT(session.OnMessage("(think)"), ElementsAre("(done)"));
  EXPECT_TRUE(session.finished());
}

// An opponent that moves with type 4's decay is told to our players once
// known, in a freeform window only (not in play_on's first 600 cycles).
TEST(CoachSessionTest, TellsTheOpponentsTypesWhenFreeformIsAllowed) {
  CoachOptions options;
  options.team = "TestTeam";
  options.substitute = false;
  CoachSession session(options);
  double decay4 = 0.0;
  for (const std::string& m : CoachInbound()) {
    if (m.rfind("(see_global", 0) == 0) break;  // init and the parameters
    session.OnMessage(m);
    if (m.rfind("(player_type (id 4)", 0) == 0) {
      const size_t at = m.find("(player_decay ");
      ASSERT_NE(at, std::string::npos);
      decay4 = std::strtod(m.c_str() + at + 14, nullptr);
    }
  }
  ASSERT_GT(decay4, 0.2);
  auto see = [&](int t) {
    const double x = -10.0 + 0.5 * t;
    char buf[256];
    std::snprintf(buf, sizeof(buf),
                  "(see_global %d ((g r) 52.5 0) ((b) 0 0 0 0) ((p \"TestTeam\" 2) 1 1 0 0 0 0) "
                  "((p \"Them\" 3) %.4f 5 %.6f 0 0 0 k))",
                  t, x, 0.5 * decay4);
    return std::string(buf);
  };
  session.OnMessage("(hear 1 referee play_on)");
  std::vector<std::string> said;
  for (int t = 1; t <= 20; ++t) {
    session.OnMessage(see(t));
    for (const std::string& c : session.OnMessage("(think)"))
      if (c.rfind("(say ", 0) == 0) said.push_back(c);
  }
  EXPECT_EQ(session.opponent_types()[3], 4);
  EXPECT_EQ(session.opponent_types()[2], -1);  // ours are not analysed
  EXPECT_TRUE(said.empty());                   // play_on, no window yet
  session.OnMessage("(hear 21 referee kick_in_l)");
  session.OnMessage(see(21));
  const std::vector<std::string> now = session.OnMessage("(think)");
  ASSERT_EQ(now.size(), 2u);
  EXPECT_EQ(now[0], "(say (freeform \"ot --4--------\"))");
  EXPECT_EQ(now[1], "(done)");
  // Unchanged: not said again until say_refresh_cycles passed.
  session.OnMessage(see(22));
  EXPECT_EQ(session.OnMessage("(think)").size(), 1u);
  EXPECT_EQ(session.says(), 1);
}

TEST(CoachSessionTest, LateSubstitutionReplacesTheMostTiredPlayerOutsidePlayOn) {
  CoachOptions options;
  options.team = "TestTeam";
  options.late_subs = true;
  options.late_sub_min_time = 30;
  options.late_sub_spent_share = 0.01;  // about 1,400 of the half's 138,600
  CoachSession session(options);
  for (const std::string& m : CoachInbound()) {
    if (m.rfind("(see_global", 0) == 0) break;  // init and the parameters
    session.OnMessage(m);
  }
  ASSERT_TRUE(session.planned());
  // Our 7 starts and stops every other cycle (a dash each time), our 5
  // stands; nobody else is seen.
  auto see = [](int t) {
    char buf[256];
    std::snprintf(buf, sizeof(buf),
                  "(see_global %d ((g r) 52.5 0) ((b) 0 0 0 0) ((p \"TestTeam\" 5) 1 1 0 0 0 0) "
                  "((p \"TestTeam\" 7) 5 5 %.2f 0 0 0))",
                  t, t % 2 == 0 ? 0.0 : 0.3);
    return std::string(buf);
  };
  auto subs_in = [](const std::vector<std::string>& sent) {
    std::vector<std::string> subs;
    for (const std::string& c : sent)
      if (c.rfind("(change_player_type", 0) == 0) subs.push_back(c);
    return subs;
  };
  session.OnMessage("(hear 1 referee play_on)");
  std::vector<std::string> sent;
  for (int t = 1; t <= 40; ++t) {
    session.OnMessage(see(t));
    for (std::string& c : session.OnMessage("(think)")) sent.push_back(std::move(c));
  }
  EXPECT_TRUE(subs_in(sent).empty());  // play_on: no substitution
  EXPECT_GT(session.spent(7), 1400.0);
  EXPECT_DOUBLE_EQ(session.spent(5), 0.0);
  session.OnMessage("(hear 41 referee kick_in_l)");
  session.OnMessage(see(41));
  const std::vector<std::string> subs = subs_in(session.OnMessage("(think)"));
  ASSERT_EQ(subs.size(), 1u);
  EXPECT_EQ(subs[0].rfind("(change_player_type 7 ", 0), 0u) << subs[0];
  // The new type is none of the eleven planned before the kick-off.
  const int type = std::atoi(subs[0].c_str() + 22);
  for (int unum = 1; unum <= 11; ++unum) EXPECT_NE(session.planned_types()[unum], type) << unum;
  EXPECT_EQ(session.late_subs(), 1);
  EXPECT_DOUBLE_EQ(session.spent(7), 0.0);  // the substitute is fresh
  // Our 5 has spent nothing: no second substitution.
  session.OnMessage(see(42));
  EXPECT_TRUE(subs_in(session.OnMessage("(think)")).empty());
}

TEST(CoachSessionTest, NoLateSubstitutionBeforeItsTimeOrWhenOff) {
  for (const bool on : {true, false}) {
    CoachOptions options;
    options.team = "TestTeam";
    options.late_subs = on;
    options.late_sub_min_time = on ? 1000 : 0;
    options.late_sub_spent_share = 0.0;
    CoachSession session(options);
    for (const std::string& m : CoachInbound()) {
      if (m.rfind("(see_global", 0) == 0) break;
      session.OnMessage(m);
    }
    session.OnMessage("(hear 5 referee kick_in_l)");
    for (int t = 5; t <= 20; ++t) {
      for (const std::string& c : session.OnMessage("(think)"))
        EXPECT_NE(c.rfind("(change_player_type", 0), 0u) << c;
    }
    EXPECT_EQ(session.late_subs(), 0);
  }
}

TEST(CoachSessionTest, InitCommandNamesTheTeamAndVersion) {
  EXPECT_EQ(CoachSession::InitCommand("SS2D"), "(init SS2D (version 18))");
}

}  // namespace
}  // namespace ss2d::agent
