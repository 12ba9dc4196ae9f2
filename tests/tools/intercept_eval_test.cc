// InterceptEval on a constructed log: a pass that our player, standing in
// front of the ball, tackles at once while an opponent would control it
// first -- a miss for the control-only model, a hit when the eval knows our
// team's tackle policy (EvalOptions::tackle_team_side).
#include "tools/intercept_eval.h"

#include <gtest/gtest.h>

#include "tests/tools/rcg_builders.h"

namespace ss2d {
namespace intercept_eval {
namespace {

using rcg::testing::MakePlayer;

rcg::Show S(int cycle, const rcg::Ball& ball, std::vector<rcg::Player> players) {
  rcg::Show s;
  s.cycle = cycle;
  s.play_mode = "play_on";
  s.ball = ball;
  s.players = std::move(players);
  return s;
}

// r10 passes from (5.4, 0) toward r9 at the origin; l4 faces the ball from
// 1.3 m (tackle success ~0.95) but cannot run it down; it tackles in the
// first cycle.
rcg::Log TackledPass() {
  rcg::Log log;
  rcg::Player r10 = MakePlayer('r', 10, 6.0, 0.0, 180.0);
  const rcg::Player r9 = MakePlayer('r', 9, 0.0, 0.0, 0.0);
  rcg::Player l4 = MakePlayer('l', 4, 5.2, 0.4, 180.0);
  log.shows.push_back(S(100, {5.4, 0.0, 0.0, 0.0}, {l4, r9, r10}));
  r10.kick_count = 1;
  log.shows.push_back(S(101, {4.0, 0.0, -1.4, 0.0}, {l4, r9, r10}));
  l4.tackle_count = 1;
  log.shows.push_back(S(102, {4.3, 0.3, 1.5, 0.3}, {l4, r9, r10}));
  log.shows.push_back(S(103, {5.7, 0.6, 1.4, 0.28}, {l4, r9, r10}));
  return log;
}

TEST(InterceptEvalTest, KnownTeamTacklePolicyPredictsTheTackler) {
  const rcg::Log log = TackledPass();
  const MatchParams params = ParamsFromLog(log);
  EvalOptions control_only;
  control_only.tie_by_margin = true;
  const Result a = Evaluate(log, params, control_only);
  ASSERT_EQ(a.events.size(), 1u);
  EXPECT_EQ(a.events[0].actual_side, 'l');
  EXPECT_EQ(a.events[0].actual_unum, 4);
  EXPECT_EQ(a.events[0].touch, Touch::kTackle);
  EXPECT_EQ(a.events[0].predicted_side, 'r');
  EXPECT_EQ(a.events[0].predicted_unum, 9);
  EXPECT_EQ(a.correct, 0);

  EvalOptions ours = control_only;
  ours.tackle_team_side = 'l';
  ours.team_tackle_probability = 0.7;
  const Result b = Evaluate(log, params, ours);
  ASSERT_EQ(b.events.size(), 1u);
  EXPECT_EQ(b.correct, 1);
  EXPECT_TRUE(b.events[0].predicted_by_tackle);
  // --misses lists only a's miss; --events lists b's hit too.
  EXPECT_NE(ResultText(a, true).find("  miss t=101 kicker r10: predicted r9"), std::string::npos);
  EXPECT_EQ(ResultText(b, true).find(" t=101 "), std::string::npos);
  EXPECT_NE(ResultText(b, false, true).find("  hit t=101 kicker r10: predicted l4"),
            std::string::npos)
      << ResultText(b, false, true);

  // Above the tackle's success probability, or the other team's policy:
  // still r9.
  EvalOptions strict = ours;
  strict.team_tackle_probability = 0.99;
  EXPECT_EQ(Evaluate(log, params, strict).correct, 0);
  EvalOptions theirs = ours;
  theirs.tackle_team_side = 'r';
  EXPECT_EQ(Evaluate(log, params, theirs).correct, 0);
}

}  // namespace
}  // namespace intercept_eval
}  // namespace ss2d
