// Replays a recorded rcssserver 19 transcript (one player, fullstate on) and
// compares the perception estimate with the fullstate ground truth of the
// same cycle.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "client-agent/protocol/server_message_parser.h"
#include "service/world/perception/perception_world_model.h"
#include "service/world/perception/truth_substitution.h"
#include "service/world/perception/world_trace.h"

namespace ss2d {
namespace {

std::vector<brain::v1::ServerMessage> LoadTranscript(const std::string& path) {
  std::vector<brain::v1::ServerMessage> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    absl::StatusOr<brain::v1::ServerMessage> m = agent::ParseServerMessage(line);
    if (m.ok()) out.push_back(*std::move(m));
  }
  return out;
}

// The hello a proxy would send after the init messages at the start of
// `msgs`; `*first` is set to the index of the first sensation.
brain::v1::Hello HelloFrom(const std::vector<brain::v1::ServerMessage>& msgs, size_t* first) {
  brain::v1::Hello hello;
  hello.set_team_name("TestTeam");
  hello.set_protocol_version(18);
  size_t i = 0;
  for (; i < msgs.size(); ++i) {
    const brain::v1::ServerMessage& m = msgs[i];
    if (m.has_init()) {
      *hello.mutable_init()->mutable_init() = m.init();
      hello.set_side(m.init().side());
      hello.set_unum(m.init().unum());
    } else if (m.has_server_param()) {
      *hello.mutable_init()->mutable_server_param() = m.server_param();
    } else if (m.has_player_param()) {
      *hello.mutable_init()->mutable_player_param() = m.player_param();
    } else if (m.has_player_type()) {
      *hello.mutable_init()->add_player_types() = m.player_type();
    } else if (m.has_sense_body()) {
      break;
    }
  }
  *first = i;
  return hello;
}

// The truth of the TruthParts tests below, at cycle 3: teammates #7 at (5, 5)
// and #8 at (-20, 0), both moving at (0.5, 0); opponents #4 at (10, 0) and
// #9 at (30, 10).
WorldState TwoAndTwoTruth() {
  WorldState truth;
  truth.cycle = 3;
  PlayerState mate;
  mate.unum = 7;
  mate.pos = Vector2D(5.0, 5.0);
  mate.vel = Vector2D(0.5, 0.0);
  PlayerState mate8 = mate;
  mate8.unum = 8;
  mate8.pos = Vector2D(-20.0, 0.0);
  truth.teammates = {mate, mate8};
  PlayerState opp;
  opp.unum = 4;
  opp.pos = Vector2D(10.0, 0.0);
  PlayerState opp9 = opp;
  opp9.unum = 9;
  opp9.pos = Vector2D(30.0, 10.0);
  truth.opponents = {opp, opp9};
  return truth;
}

TEST(ReplayTest, EstimateTracksFullstateTruth) {
  const std::vector<brain::v1::ServerMessage> msgs =
      LoadTranscript(std::string(SS2D_TEST_DATA_DIR) + "/player_v18_fullstate.txt");
  ASSERT_GT(msgs.size(), 50u);
  size_t i = 0;
  const brain::v1::Hello hello = HelloFrom(msgs, &i);
  ASSERT_EQ(hello.unum(), 1);
  PerceptionWorldModel wm;
  ASSERT_TRUE(wm.Init(hello).ok());

  std::vector<double> self_err, ball_err;
  int sees = 0, sees_with_ball = 0;
  std::string trace;
  for (; i < msgs.size(); ++i) {
    wm.Apply(msgs[i]);
    if (!msgs[i].has_see()) continue;
    wm.Finish();
    ++sees;
    const WorldState* truth = wm.ground_truth();
    ASSERT_NE(truth, nullptr);
    const WorldState& est = wm.state();
    ASSERT_TRUE(est.self.localized);
    ASSERT_EQ(truth->cycle, est.cycle);
    self_err.push_back(est.self.pos.Dist(truth->self.pos));
    EXPECT_LT(std::fabs(AngleDiff(est.self.body, truth->self.body)), 2.0) << "cycle " << est.cycle;
    if (msgs[i].see().ball_seen()) {
      ++sees_with_ball;
      const double d = truth->ball.pos.Dist(truth->self.pos);
      const double e = est.ball.pos.Dist(truth->ball.pos);
      ball_err.push_back(e);
      EXPECT_LT(e, 0.07 * d + 0.6) << "cycle " << est.cycle << " ball dist " << d;
    }
    WorldTraceWriter::Format(est, truth, &trace);
  }
  ASSERT_GT(sees, 10);
  ASSERT_GT(sees_with_ball, 5);
  const double self_max = *std::max_element(self_err.begin(), self_err.end());
  double self_mean = 0.0;
  for (double e : self_err) self_mean += e / static_cast<double>(self_err.size());
  const double ball_max = *std::max_element(ball_err.begin(), ball_err.end());
  std::printf("replay: %d sees; self err mean %.3f max %.3f m; ball err max %.3f m\n", sees,
              self_mean, self_max, ball_max);
  EXPECT_LT(self_max, 0.6);
  EXPECT_LT(self_mean, 0.3);
  EXPECT_NE(trace.find("\"truth\":{"), std::string::npos);
}

// The truth ablation: the chosen parts come from the ground truth, the
// others stay the estimate, and the trackers underneath are untouched.
TEST(ReplayTest, DecideOnTruthReplacesOnlyTheChosenParts) {
  const std::vector<brain::v1::ServerMessage> msgs =
      LoadTranscript(std::string(SS2D_TEST_DATA_DIR) + "/player_v18_fullstate.txt");
  size_t first = 0;
  const brain::v1::Hello hello = HelloFrom(msgs, &first);
  PerceptionWorldModel plain;
  PerceptionWorldModel::Options options;
  options.decide_on_truth.ball = true;
  options.decide_on_truth.opponents = true;
  PerceptionWorldModel ablated(options);
  ASSERT_TRUE(plain.Init(hello).ok());
  ASSERT_TRUE(ablated.Init(hello).ok());
  int compared = 0, ball_differs = 0;
  for (size_t i = first; i < msgs.size(); ++i) {
    plain.Apply(msgs[i]);
    ablated.Apply(msgs[i]);
    if (!msgs[i].has_see()) continue;
    plain.Finish();
    ablated.Finish();
    const WorldState* truth = ablated.ground_truth();
    ASSERT_NE(truth, nullptr);
    const WorldState& est = plain.state();
    const WorldState& mixed = ablated.state();
    ASSERT_EQ(truth->cycle, mixed.cycle);
    ++compared;
    EXPECT_EQ(mixed.ball.pos.x, truth->ball.pos.x);
    EXPECT_EQ(mixed.ball.pos.y, truth->ball.pos.y);
    EXPECT_EQ(mixed.ball.vel.x, truth->ball.vel.x);
    EXPECT_EQ(mixed.ball.pos_count, 0);
    if (est.ball.pos.Dist(truth->ball.pos) > 1e-9) ++ball_differs;
    ASSERT_EQ(mixed.opponents.size(), truth->opponents.size());
    // Self and teammates are still the estimate.
    EXPECT_EQ(mixed.self.pos.x, est.self.pos.x);
    EXPECT_EQ(mixed.self.body, est.self.body);
    ASSERT_EQ(mixed.teammates.size(), est.teammates.size());
    EXPECT_FALSE(mixed.from_fullstate);
  }
  EXPECT_GT(compared, 10);
  EXPECT_GT(ball_differs, 0) << "the estimate never differed from the truth: nothing was shown";
}

TEST(TruthPartsTest, OpponentTypesComeByUnumOrFromTheNearestTrueOpponent) {
  WorldState truth;
  truth.cycle = 7;
  PlayerState a;
  a.unum = 4;
  a.type_id = 3;
  a.pos = Vector2D(10.0, 0.0);
  PlayerState b = a;
  b.unum = 9;
  b.type_id = 5;
  b.pos = Vector2D(20.0, 5.0);
  truth.opponents = {a, b};
  WorldState est;
  est.cycle = 7;
  PlayerState known = a;  // unum 4, far from its true place: still type 3
  known.type_id = 0;
  known.pos = Vector2D(0.0, 0.0);
  PlayerState anonymous;  // no unum, 1 m from 9: type 5
  anonymous.pos = Vector2D(21.0, 5.0);
  PlayerState ghost;  // no unum, nobody within 3 m: unchanged
  ghost.pos = Vector2D(-30.0, 0.0);
  est.opponents = {known, anonymous, ghost};
  TruthParts parts;
  parts.opponent_types = true;
  ASSERT_TRUE(SubstituteTruth(truth, parts, est));
  EXPECT_EQ(est.opponents[0].type_id, 3);
  EXPECT_EQ(est.opponents[0].pos.x, 0.0);  // positions stay the estimate
  EXPECT_EQ(est.opponents[1].type_id, 5);
  EXPECT_EQ(est.opponents[2].type_id, 0);
  // Truth of another cycle: nothing changes.
  est.opponents[2].type_id = 0;
  truth.cycle = 8;
  est.opponents[0].type_id = 0;
  EXPECT_FALSE(SubstituteTruth(truth, parts, est));
  EXPECT_EQ(est.opponents[0].type_id, 0);
}

TEST(TruthPartsTest, TrackedPlayersTakeTheirTruePlacesButTheSetStaysTheEstimates) {
  const WorldState truth = TwoAndTwoTruth();
  WorldState est;
  est.cycle = 3;
  PlayerState stale_mate;  // #7, 6 m off and unseen for 12 cycles
  stale_mate.unum = 7;
  stale_mate.pos = Vector2D(1.0, 1.0);
  stale_mate.pos_count = 12;
  est.teammates = {stale_mate};  // #8 is not in the picture
  PlayerState anonymous;         // no unum, 2 m from #9
  anonymous.pos = Vector2D(30.0, 12.0);
  anonymous.pos_count = 4;
  PlayerState ghost;  // nobody within 3 m
  ghost.pos = Vector2D(-40.0, 0.0);
  est.opponents = {anonymous, ghost};
  TruthParts parts;
  parts.tracked_teammates = parts.tracked_opponents = true;
  ASSERT_TRUE(SubstituteTruth(truth, parts, est));
  ASSERT_EQ(est.teammates.size(), 1u);
  EXPECT_EQ(est.teammates[0].pos.x, 5.0);
  EXPECT_EQ(est.teammates[0].vel.x, 0.5);
  EXPECT_EQ(est.teammates[0].pos_count, 12);
  ASSERT_EQ(est.opponents.size(), 2u);
  EXPECT_EQ(est.opponents[0].pos.y, 10.0);
  EXPECT_EQ(est.opponents[0].unum, 0);
  EXPECT_EQ(est.opponents[0].pos_count, 4);
  EXPECT_EQ(est.opponents[1].pos.x, -40.0);
  EXPECT_EQ(parts.ToString(), "tracked_teammates,tracked_opponents");
  // Parsed by name; teammates wins over tracked_teammates.
  absl::StatusOr<TruthParts> parsed =
      ParseTruthParts("tracked_opponents,teammates,tracked_teammates");
  ASSERT_TRUE(parsed.ok());
  EXPECT_TRUE(parsed->tracked_opponents && parsed->tracked_teammates && parsed->teammates);
  WorldState est2;
  est2.cycle = 3;
  est2.teammates = {stale_mate};
  ASSERT_TRUE(SubstituteTruth(truth, *parsed, est2));
  EXPECT_EQ(est2.teammates.size(), 2u);
}

TEST(TruthPartsTest, MissingPlayersAreAddedFromTheTruthBesideTheEstimates) {
  const WorldState truth = TwoAndTwoTruth();
  WorldState est;
  est.cycle = 3;
  PlayerState e7;  // #7, off and stale: kept as it is
  e7.unum = 7;
  e7.pos = Vector2D(1.0, 1.0);
  e7.pos_count = 12;
  est.teammates = {e7};
  PlayerState anonymous;  // 2 m from #9: stands for him
  anonymous.pos = Vector2D(30.0, 12.0);
  est.opponents = {anonymous};
  TruthParts parts;
  parts.missing_teammates = parts.missing_opponents = true;
  ASSERT_TRUE(SubstituteTruth(truth, parts, est));
  ASSERT_EQ(est.teammates.size(), 2u);
  EXPECT_EQ(est.teammates[0].pos.x, 1.0);
  EXPECT_EQ(est.teammates[0].pos_count, 12);
  EXPECT_EQ(est.teammates[1].unum, 8);
  EXPECT_EQ(est.teammates[1].pos_count, 0);
  ASSERT_EQ(est.opponents.size(), 2u);
  EXPECT_EQ(est.opponents[0].pos.y, 12.0);
  EXPECT_EQ(est.opponents[1].unum, 4);
  EXPECT_EQ(parts.ToString(), "missing_teammates,missing_opponents");
  EXPECT_TRUE(ParseTruthParts("missing_opponents")->missing_opponents);
}

TEST(TruthPartsTest, FreshPlayersLoseTheirStalenessAndAnonymousOnesTakeTheirNumbers) {
  WorldState truth;
  truth.cycle = 3;
  PlayerState o4;
  o4.unum = 4;
  o4.type_id = 2;
  o4.pos = Vector2D(10.0, 0.0);
  PlayerState o9 = o4;
  o9.unum = 9;
  o9.type_id = 5;
  o9.pos = Vector2D(30.0, 10.0);
  truth.opponents = {o4, o9};
  WorldState est;
  est.cycle = 3;
  PlayerState e4;  // #4, 1 m off, unseen for 8 cycles
  e4.unum = 4;
  e4.pos = Vector2D(11.0, 0.0);
  e4.pos_count = e4.vel_count = e4.body_count = 8;
  PlayerState near9;  // anonymous, 2 m from #9
  near9.pos = Vector2D(30.0, 12.0);
  near9.pos_count = 3;
  PlayerState near4;  // anonymous, next to #4, whose number e4 already has
  near4.pos = Vector2D(10.0, 1.0);
  est.opponents = {e4, near9, near4};
  TruthParts parts;
  parts.fresh_opponents = parts.numbered_opponents = true;
  ASSERT_TRUE(SubstituteTruth(truth, parts, est));
  ASSERT_EQ(est.opponents.size(), 3u);
  EXPECT_EQ(est.opponents[0].pos.x, 11.0);  // places stay the estimate's
  EXPECT_EQ(est.opponents[0].pos_count, 0);
  EXPECT_EQ(est.opponents[0].vel_count, 0);
  EXPECT_EQ(est.opponents[0].body_count, 0);
  EXPECT_EQ(est.opponents[1].unum, 9);
  EXPECT_EQ(est.opponents[1].type_id, 5);
  EXPECT_EQ(est.opponents[1].pos.y, 12.0);
  EXPECT_EQ(est.opponents[1].pos_count, 0);
  EXPECT_EQ(est.opponents[2].unum, 0);  // #4 is taken
  EXPECT_EQ(parts.ToString(), "fresh_opponents,numbered_opponents");
  // With tracked_*, the newly numbered player is placed by his number; the
  // missing players are added after the fresh ones.
  absl::StatusOr<TruthParts> parsed = ParseTruthParts(
      "numbered_teammates,numbered_opponents,tracked_opponents,fresh_teammates,missing_teammates");
  ASSERT_TRUE(parsed.ok());
  WorldState est2;
  est2.cycle = 3;
  est2.opponents = {near9};
  PlayerState t7;
  t7.unum = 7;
  t7.pos = Vector2D(-5.0, 0.0);
  truth.teammates = {t7};
  ASSERT_TRUE(SubstituteTruth(truth, *parsed, est2));
  ASSERT_EQ(est2.opponents.size(), 1u);
  EXPECT_EQ(est2.opponents[0].pos.y, 10.0);
  EXPECT_EQ(est2.opponents[0].pos_count, 3);
  ASSERT_EQ(est2.teammates.size(), 1u);
  EXPECT_EQ(est2.teammates[0].unum, 7);
  // motion_*: the true velocity and body, the estimate's position.
  WorldState est3;
  est3.cycle = 3;
  est3.opponents = {e4};
  truth.opponents[0].vel = Vector2D(0.4, 0.0);
  truth.opponents[0].body = 90.0;
  TruthParts motion;
  motion.motion_opponents = true;
  ASSERT_TRUE(SubstituteTruth(truth, motion, est3));
  EXPECT_EQ(est3.opponents[0].pos.x, 11.0);
  EXPECT_EQ(est3.opponents[0].vel.x, 0.4);
  EXPECT_EQ(est3.opponents[0].body, 90.0);
  EXPECT_EQ(est3.opponents[0].pos_count, 8);
  EXPECT_EQ(motion.ToString(), "motion_opponents");
}

// The scopes split tracked_* by staleness and by distance to the ball: only
// the players inside them take their true places.
TEST(TruthPartsTest, TrackedScopesLimitTheTruthToStaleOrNearPlayers) {
  const WorldState truth = TwoAndTwoTruth();
  auto estimate = [] {
    WorldState est;
    est.cycle = 3;
    est.ball.pos = Vector2D(9.0, 0.0);
    PlayerState near_fresh;  // #4, 1 m from the ball, seen this cycle
    near_fresh.unum = 4;
    near_fresh.pos = Vector2D(9.0, 1.0);
    near_fresh.pos_count = 0;
    PlayerState far_stale;  // #9, 22 m from the ball, unseen for 7 cycles
    far_stale.unum = 9;
    far_stale.pos = Vector2D(27.0, 14.0);
    far_stale.pos_count = 7;
    est.opponents = {near_fresh, far_stale};
    return est;
  };
  absl::StatusOr<TruthParts> stale = ParseTruthParts("tracked_opponents, tracked_min_count=3");
  ASSERT_TRUE(stale.ok()) << stale.status();
  WorldState est = estimate();
  ASSERT_TRUE(SubstituteTruth(truth, *stale, est));
  EXPECT_EQ(est.opponents[0].pos.y, 1.0);   // fresh: kept
  EXPECT_EQ(est.opponents[1].pos.x, 30.0);  // stale: true
  EXPECT_EQ(stale->ToString(), "tracked_opponents,tracked_min_count=3");

  absl::StatusOr<TruthParts> seen = ParseTruthParts("tracked_opponents,tracked_max_count=2");
  ASSERT_TRUE(seen.ok());
  est = estimate();
  ASSERT_TRUE(SubstituteTruth(truth, *seen, est));
  EXPECT_EQ(est.opponents[0].pos.y, 0.0);
  EXPECT_EQ(est.opponents[1].pos.x, 27.0);

  absl::StatusOr<TruthParts> near =
      ParseTruthParts("motion_opponents,tracked_opponents,tracked_max_ball_dist=15");
  ASSERT_TRUE(near.ok());
  est = estimate();
  ASSERT_TRUE(SubstituteTruth(truth, *near, est));
  EXPECT_EQ(est.opponents[0].pos.y, 0.0);
  EXPECT_EQ(est.opponents[1].pos.y, 14.0);
  EXPECT_EQ(near->ToString(), "tracked_opponents,motion_opponents,tracked_max_ball_dist=15");
  absl::StatusOr<TruthParts> far = ParseTruthParts("tracked_opponents,tracked_min_ball_dist=15");
  ASSERT_TRUE(far.ok()) << far.status();
  est = estimate();
  ASSERT_TRUE(SubstituteTruth(truth, *far, est));
  EXPECT_EQ(est.opponents[0].pos.y, 1.0);   // 1 m from the ball: kept
  EXPECT_EQ(est.opponents[1].pos.x, 30.0);  // 22 m: true
  EXPECT_EQ(far->ToString(), "tracked_opponents,tracked_min_ball_dist=15");

  // By the size of the error: #4 is 1.4 m off, #9 5 m.
  absl::StatusOr<TruthParts> wrong = ParseTruthParts("tracked_opponents,tracked_min_err=2");
  ASSERT_TRUE(wrong.ok());
  est = estimate();
  ASSERT_TRUE(SubstituteTruth(truth, *wrong, est));
  EXPECT_EQ(est.opponents[0].pos.y, 1.0);
  EXPECT_EQ(est.opponents[1].pos.x, 30.0);
  EXPECT_EQ(wrong->ToString(), "tracked_opponents,tracked_min_err=2");
  absl::StatusOr<TruthParts> close = ParseTruthParts("tracked_opponents,tracked_max_err=2");
  ASSERT_TRUE(close.ok());
  est = estimate();
  ASSERT_TRUE(SubstituteTruth(truth, *close, est));
  EXPECT_EQ(est.opponents[0].pos.y, 0.0);
  EXPECT_EQ(est.opponents[1].pos.x, 27.0);
  EXPECT_EQ(close->ToString(), "tracked_opponents,tracked_max_err=2");

  for (const char* bad : {"tracked_min_count=x", "tracked_max_count=-1", "tracked_reach=3",
                          "tracked_min_err=-2", "tracked_min_ball_dist=far"}) {
    absl::StatusOr<TruthParts> parsed = ParseTruthParts(bad);
    ASSERT_FALSE(parsed.ok()) << bad;
    EXPECT_EQ(parsed.status().code(), absl::StatusCode::kInvalidArgument);
  }
}

TEST(TruthPartsTest, ParsesNamesAndRejectsUnknownOnes) {
  absl::StatusOr<TruthParts> none = ParseTruthParts("");
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->any());
  absl::StatusOr<TruthParts> two = ParseTruthParts("ball, opponents");
  ASSERT_TRUE(two.ok());
  EXPECT_TRUE(two->ball && two->opponents);
  EXPECT_FALSE(two->self || two->teammates);
  EXPECT_EQ(two->ToString(), "ball,opponents");
  absl::StatusOr<TruthParts> all = ParseTruthParts("all");
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->ToString(), "self,ball,teammates,opponents");
  absl::StatusOr<TruthParts> bad = ParseTruthParts("ball,referee");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(ParseTruthParts("opponent_types")->opponent_types);
  EXPECT_FALSE(ParseTruthParts("all")->opponent_types);
  EXPECT_NE(bad.status().message().find("referee"), std::string::npos);
}

// Against helios-base (no fullstate): every see localizes on the pitch,
// the opponents are told from us by team name and the tracks stay bounded.
TEST(ReplayTest, VsHeliosTracksOpponents) {
  const std::vector<brain::v1::ServerMessage> msgs =
      LoadTranscript(std::string(SS2D_TEST_DATA_DIR) + "/player_v18_vs_helios.txt");
  ASSERT_GT(msgs.size(), 100u);
  size_t i = 0;
  const brain::v1::Hello hello = HelloFrom(msgs, &i);
  PerceptionWorldModel wm;
  ASSERT_TRUE(wm.Init(hello).ok());
  int sees = 0, sees_with_players = 0;
  size_t max_opponents = 0;
  for (; i < msgs.size(); ++i) {
    wm.Apply(msgs[i]);
    if (!msgs[i].has_see()) continue;
    wm.Finish();
    ++sees;
    const WorldState& s = wm.state();
    ASSERT_TRUE(s.self.localized) << "cycle " << s.cycle;
    EXPECT_LT(std::fabs(s.self.pos.x), 57.5);
    EXPECT_LT(std::fabs(s.self.pos.y), 39.0);
    ASSERT_NE(wm.last_pose(), std::nullopt);
    EXPECT_LT(wm.last_pose()->pos_sigma, 0.5) << "cycle " << s.cycle;
    EXPECT_TRUE(s.teammates.empty());  // only HELIOS_R players in this run
    for (const PlayerState& p : s.opponents) {
      EXPECT_FALSE(p.ours);
      EXPECT_LT(std::fabs(p.pos.x), 60.0);
      EXPECT_LT(std::fabs(p.pos.y), 42.0);
    }
    if (msgs[i].see().players_size() > 0) ++sees_with_players;
    max_opponents = std::max(max_opponents, s.opponents.size());
  }
  std::printf("vs helios: %d sees, %d with players, at most %zu opponent tracks\n", sees,
              sees_with_players, max_opponents);
  EXPECT_GT(sees_with_players, 5);
  EXPECT_GT(max_opponents, 0u);
  EXPECT_LE(max_opponents, 11u);
}

}  // namespace
}  // namespace ss2d
