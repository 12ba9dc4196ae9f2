// TeamState: one per (match, team), shared by the team's sessions and freed
// with its last one; the per-cycle marking slot (computed once, reused,
// safe from many threads); its counters in GetStats and /metrics; and the
// "rules" strategy's shared_marking driven through SessionRegistry and
// Session::Decide on constructed world states.
#include "service/serving/team_state.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "absl/synchronization/barrier.h"
#include "absl/synchronization/mutex.h"
#include "absl/synchronization/notification.h"
#include "google/protobuf/util/message_differencer.h"
#include "service/behavior/chain_strategy.h"
#include "service/behavior/strategy_factory.h"
#include "service/serving/admin_service.h"
#include "service/serving/prometheus_text.h"
#include "service/serving/proto_convert.h"
#include "service/serving/session_registry.h"
#include "service/strategy/strategy_spec.h"
#include "service/strategy/strategy_store.h"
#include "tests/behavior/behavior_test_util.h"
#include "tests/serving/fakes.h"

namespace ss2d::serving {
namespace {

namespace pb = ::ss2d::brain::v1;
using ::google::protobuf::util::MessageDifferencer;
using ::ss2d::serving::testing::FakeCounters;
using ::ss2d::serving::testing::FakeFactories;
using ::ss2d::serving::testing::MakeHello;
using ::ss2d::serving::testing::ManualClock;
using ::testing::HasSubstr;
using SteadyClock = std::chrono::steady_clock;

pb::DecisionRequest Request(uint64_t sequence, int cycle) {
  pb::DecisionRequest request;
  request.set_sequence(sequence);
  request.set_cycle(cycle);
  return request;
}

TeamMarking MarkingBy(int decided_by, double x) {
  TeamMarking m;
  m.decided_by = decided_by;
  m.assigned[2] = true;
  m.spot[2] = Vector2D(x, 1.0);
  return m;
}

// --- TeamState on its own -------------------------------------------------

TEST(TeamStateTest, FirstCallerComputesAndTheOthersReuse) {
  TeamState team({"m", "A"});
  int computes = 0;
  const TeamCycle c100{100, 0};
  TeamDecisions::MarkingPtr first = team.Marking(c100, [&] {
    ++computes;
    return MarkingBy(4, -30.0);
  });
  TeamDecisions::MarkingPtr second = team.Marking(c100, [&] {
    ++computes;
    return MarkingBy(5, -10.0);
  });
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first, second);  // the same object
  EXPECT_EQ(computes, 1);
  EXPECT_EQ(first->decided_by, 4);
  EXPECT_EQ(first->cycle, c100);  // set by the slot
  EXPECT_EQ(team.FindMarking(c100), first);

  // Another cycle (also only stopped_cycles differing) is computed afresh.
  TeamDecisions::MarkingPtr stopped = team.Marking({100, 1}, [&] {
    ++computes;
    return MarkingBy(5, -10.0);
  });
  EXPECT_EQ(computes, 2);
  EXPECT_EQ(stopped->decided_by, 5);
  EXPECT_EQ(team.FindMarking({101, 0}), nullptr);

  const TeamState::Snapshot s = team.Take();
  EXPECT_EQ(s.marking_computed, 2u);
  EXPECT_EQ(s.marking_reused, 1u);
  EXPECT_EQ(s.marking_waited, 0u);
  EXPECT_EQ(s.marking_published, 0u);
}

TEST(TeamStateTest, PublishIsFirstComeFirstServed) {
  TeamState team({"m", "A"});
  TeamMarking external = MarkingBy(0, -20.0);
  external.cycle = {7, 0};
  TeamDecisions::MarkingPtr published = team.PublishMarking(external);
  EXPECT_EQ(published->spot[2].x, -20.0);
  // A later publish and a session's Marking both get the first one.
  TeamMarking late = MarkingBy(0, -40.0);
  late.cycle = {7, 0};
  EXPECT_EQ(team.PublishMarking(late), published);
  bool computed = false;
  EXPECT_EQ(team.Marking({7, 0},
                         [&] {
                           computed = true;
                           return MarkingBy(3, 0.0);
                         }),
            published);
  EXPECT_FALSE(computed);
  const TeamState::Snapshot s = team.Take();
  EXPECT_EQ(s.marking_published, 1u);
  EXPECT_EQ(s.marking_reused, 1u);
  EXPECT_EQ(s.marking_computed, 0u);
}

TEST(TeamStateTest, CountsDecisionsPerCycleOverAWindow) {
  TeamState team({"m", "A"});
  // Cycles 1..20, cycle c with c % 4 + 1 decisions; a lagging decision for
  // the previous cycle each time (still in the window).
  uint64_t decisions = 0;
  std::map<int, int> per_cycle;
  for (int c = 1; c <= 20; ++c) {
    for (int i = 0; i < c % 4 + 1; ++i) {
      team.CountDecision({c, 0});
      ++per_cycle[c];
      ++decisions;
    }
    if (c > 1) {
      team.CountDecision({c - 1, 0});
      ++per_cycle[c - 1];
      ++decisions;
    }
  }
  const TeamState::Snapshot s = team.Take();
  EXPECT_EQ(s.decisions, decisions);
  EXPECT_EQ(s.cycles, 20u);
  // The window keeps the latest 8 cycles: 12 are finished.
  std::array<uint64_t, TeamState::kDecisionBuckets> expected{};
  for (int c = 1; c <= 20 - static_cast<int>(TeamState::kKeptCycles); ++c) ++expected[per_cycle[c]];
  EXPECT_EQ(s.cycles_by_decisions, expected);
  uint64_t finished = 0;
  for (const uint64_t n : s.cycles_by_decisions) finished += n;
  EXPECT_EQ(finished, 12u);
}

TEST(TeamStateTest, ClockGoingBackStartsAfresh) {
  TeamState team({"m", "A"});
  for (int c = 5990; c < 6000; ++c) {
    team.Marking({c, 0}, [&] { return MarkingBy(2, -c); });
  }
  // A new match under the same key: cycle 1 again, computed and shared.
  int computes = 0;
  for (int i = 0; i < 3; ++i) {
    team.Marking({1, 0}, [&] {
      ++computes;
      return MarkingBy(2, 0.0);
    });
  }
  EXPECT_EQ(computes, 1);
}

TEST(TeamStateTest, ConcurrentSessionsOfATeamGetOneMarkingPerCycle) {
  TeamState team({"m", "A"});
  constexpr int kThreads = 11;
  constexpr int kCycles = 300;
  std::vector<std::atomic<int>> computes(kCycles);
  // got[cycle][thread]: the object each thread was handed.
  std::vector<std::vector<const TeamMarking*>> got(kCycles,
                                                   std::vector<const TeamMarking*>(kThreads));
  std::vector<TeamDecisions::MarkingPtr> keep(kCycles * kThreads);
  // Players of a match are at most a cycle or two apart (the server's
  // clock): no thread runs more than 4 cycles ahead of the slowest, so no
  // cycle falls out of the 8-cycle window while a thread still needs it.
  std::vector<std::atomic<int>> done(kCycles);
  absl::Barrier* start = new absl::Barrier(kThreads + 1);
  std::atomic<bool> stop_reader{false};
  std::atomic<int> lost_publishes{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      if (start->Block()) delete start;
      for (int c = 0; c < kCycles; ++c) {
        while (c >= 4 && done[static_cast<size_t>(c - 4)].load() < kThreads) {
          std::this_thread::yield();
        }
        // Thread 0 sometimes publishes as a team-level assigner would.
        TeamDecisions::MarkingPtr m;
        if (t == 0 && c % 3 == 0) {
          TeamMarking p = MarkingBy(0, c);
          p.cycle = {c, 0};
          m = team.PublishMarking(p);
          // A session computed this cycle first: the publish is dropped.
          if (m->decided_by != 0) lost_publishes.fetch_add(1);
        } else {
          m = team.Marking({c, 0}, [&] {
            computes[static_cast<size_t>(c)].fetch_add(1);
            std::this_thread::yield();  // widen the race window
            return MarkingBy(t + 1, c);
          });
        }
        got[static_cast<size_t>(c)][static_cast<size_t>(t)] = m.get();
        keep[static_cast<size_t>(c * kThreads + t)] = m;
        team.CountDecision({c, 0});
        team.FindMarking({c, 0});
        done[static_cast<size_t>(c)].fetch_add(1);
      }
    });
  }
  // A reader taking snapshots meanwhile (admin GetStats, /metrics).
  std::thread reader([&] {
    while (!stop_reader.load()) team.Take();
  });
  if (start->Block()) delete start;
  for (std::thread& t : threads) t.join();
  stop_reader.store(true);
  reader.join();

  for (int c = 0; c < kCycles; ++c) {
    const auto& row = got[static_cast<size_t>(c)];
    EXPECT_EQ(std::set<const TeamMarking*>(row.begin(), row.end()).size(), 1u) << "cycle " << c;
    EXPECT_LE(computes[static_cast<size_t>(c)].load(), 1) << "cycle " << c;
    EXPECT_EQ(row[0]->spot[2].x, c);
  }
  const TeamState::Snapshot s = team.Take();
  EXPECT_EQ(s.decisions, static_cast<uint64_t>(kThreads * kCycles));
  EXPECT_EQ(s.cycles, static_cast<uint64_t>(kCycles));
  EXPECT_EQ(s.marking_computed + s.marking_published, static_cast<uint64_t>(kCycles));
  EXPECT_EQ(s.marking_computed + s.marking_reused + s.marking_published +
                static_cast<uint64_t>(lost_publishes.load()),
            static_cast<uint64_t>(kThreads * kCycles));
  // Every finished cycle had all 11 decisions.
  EXPECT_EQ(s.cycles_by_decisions[kThreads], kCycles - TeamState::kKeptCycles);
}

TEST(TeamMarkingTest, OpponentIndicesBecomeUnums) {
  WorldState w;
  PlayerState a;
  a.unum = 9;
  PlayerState b;
  b.unum = 0;  // unknown unum
  w.opponents = {a, b};
  MarkAssignment marks;
  marks.opponent.fill(-1);
  marks.opponent[2] = 1;
  marks.spot[2] = Vector2D(-30, 4);
  marks.opponent[3] = 0;
  marks.spot[3] = Vector2D(-35, -2);
  marks.zone[4] = true;
  marks.spot[4] = Vector2D(-43.5, 6);
  marks.spot[5] = Vector2D(1, 1);  // not assigned: dropped
  const TeamMarking m = TeamMarking::From(marks, w, {50, 0}, 6);
  EXPECT_EQ(m.decided_by, 6);
  EXPECT_EQ(m.cycle, (TeamCycle{50, 0}));
  EXPECT_TRUE(m.assigned[2] && m.assigned[3] && m.assigned[4]);
  EXPECT_FALSE(m.assigned[5] || m.assigned[1] || m.assigned[11]);
  EXPECT_EQ(m.opponent_unum[2], 0);
  EXPECT_EQ(m.opponent_unum[3], 9);
  EXPECT_TRUE(m.zone[4]);
  EXPECT_EQ(m.opponent_unum[4], 0);
  EXPECT_EQ(m.spot[3].x, -35);
  EXPECT_EQ(m.spot[5].x, 0);
}

// --- TeamState in the SessionRegistry -------------------------------------

class TeamRegistryTest : public ::testing::Test {
 protected:
  SessionRegistry::Options Options() {
    SessionRegistry::Options options;
    options.max_sessions = 64;
    options.idle_timeout = absl::Minutes(1);
    options.clock = clock_.AsClock();
    return options;
  }

  FakeCounters counters_;
  ManualClock clock_;
};

TEST_F(TeamRegistryTest, OneStatePerMatchAndTeam) {
  SessionRegistry registry(Options(), FakeFactories(&counters_));
  auto a7 = registry.Attach(MakeHello("m1", "A", 7));
  auto a9 = registry.Attach(MakeHello("m1", "A", 9));
  auto b7 = registry.Attach(MakeHello("m1", "B", 7, pb::SIDE_RIGHT));
  auto other_match = registry.Attach(MakeHello("m2", "A", 7));
  ASSERT_TRUE(a7.ok() && a9.ok() && b7.ok() && other_match.ok());
  ASSERT_NE(a7->session->team(), nullptr);
  EXPECT_EQ(a7->session->team(), a9->session->team());
  EXPECT_NE(a7->session->team(), b7->session->team());
  EXPECT_NE(a7->session->team(), other_match->session->team());
  EXPECT_NE(b7->session->team(), other_match->session->team());
  EXPECT_EQ(registry.FindTeam({"m1", "A"}), a7->session->team());
  EXPECT_EQ(registry.FindTeam({"m1", "B"}), b7->session->team());
  EXPECT_EQ(registry.FindTeam({"m3", "A"}), nullptr);
  EXPECT_EQ(a7->session->team()->sessions(), 2);
  EXPECT_EQ(b7->session->team()->sessions(), 1);
  EXPECT_EQ(registry.Teams().size(), 3u);

  // A resumed session keeps its team and does not join twice.
  registry.Detach(*a7);
  auto resumed = registry.Attach(MakeHello("m1", "A", 7));
  ASSERT_TRUE(resumed.ok());
  EXPECT_TRUE(resumed->resumed);
  EXPECT_EQ(resumed->session->team(), a9->session->team());
  EXPECT_EQ(resumed->session->team()->sessions(), 2);

  const std::vector<TeamState::Snapshot> snapshots = registry.TeamSnapshots();
  ASSERT_EQ(snapshots.size(), 3u);
  EXPECT_EQ(snapshots[0].key, (TeamKey{"m1", "A"}));
  EXPECT_EQ(snapshots[1].key, (TeamKey{"m1", "B"}));
  EXPECT_EQ(snapshots[2].key, (TeamKey{"m2", "A"}));
  EXPECT_EQ(snapshots[0].sessions_joined, 2u);
}

TEST_F(TeamRegistryTest, FreedWhenTheLastSessionLeaves) {
  SessionRegistry registry(Options(), FakeFactories(&counters_));
  std::weak_ptr<TeamState> weak;
  {
    auto a7 = registry.Attach(MakeHello("m", "A", 7));
    auto a9 = registry.Attach(MakeHello("m", "A", 9));
    ASSERT_TRUE(a7.ok() && a9.ok());
    weak = a7->session->team();
    registry.Remove(*a7);
    EXPECT_EQ(registry.FindTeam({"m", "A"}), weak.lock());  // 9 is still there
    EXPECT_EQ(weak.lock()->sessions(), 1);
    registry.Remove(*a9);
    EXPECT_EQ(registry.FindTeam({"m", "A"}), nullptr);
    EXPECT_TRUE(registry.Teams().empty());
    // The handles still hold their sessions, and so the state.
    EXPECT_FALSE(weak.expired());
  }
  EXPECT_TRUE(weak.expired());

  // A new first session gets a new state.
  auto again = registry.Attach(MakeHello("m", "A", 7));
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->session->team()->Take().sessions_joined, 1u);
}

TEST_F(TeamRegistryTest, FreedWhenTheLastSessionExpires) {
  SessionRegistry registry(Options(), FakeFactories(&counters_));
  std::weak_ptr<TeamState> weak_a;
  std::weak_ptr<TeamState> weak_b;
  {
    auto a7 = registry.Attach(MakeHello("m", "A", 7));
    auto a9 = registry.Attach(MakeHello("m", "A", 9));
    auto b2 = registry.Attach(MakeHello("m", "B", 2, pb::SIDE_RIGHT));
    ASSERT_TRUE(a7.ok() && a9.ok() && b2.ok());
    weak_a = a7->session->team();
    weak_b = b2->session->team();
    registry.Detach(*a7);
    registry.Detach(*a9);
  }
  clock_.Advance(absl::Minutes(2));
  EXPECT_EQ(registry.DropIdle(), 2);
  EXPECT_TRUE(weak_a.expired());
  EXPECT_EQ(registry.FindTeam({"m", "A"}), nullptr);
  // Team B's session is still attached (its handle was dropped without a
  // Detach, as a stream that is still open).
  EXPECT_FALSE(weak_b.expired());
  EXPECT_EQ(registry.FindTeam({"m", "B"}), weak_b.lock());
}

TEST_F(TeamRegistryTest, SessionsCountTheirDecisionsPerCycle) {
  SessionRegistry registry(Options(), FakeFactories(&counters_));
  std::vector<SessionRegistry::Attached> team;
  for (int unum = 1; unum <= 11; ++unum) {
    auto attached = registry.Attach(MakeHello("m", "A", unum));
    ASSERT_TRUE(attached.ok());
    team.push_back(*attached);
  }
  auto other = registry.Attach(MakeHello("m", "B", 1, pb::SIDE_RIGHT));
  ASSERT_TRUE(other.ok());
  // 20 cycles, each on 11 threads at once; player 11 misses every 5th.
  for (int cycle = 1; cycle <= 20; ++cycle) {
    absl::Barrier* start = new absl::Barrier(11);
    std::vector<std::thread> threads;
    for (int i = 0; i < 11; ++i) {
      threads.emplace_back([&, i, cycle] {
        if (start->Block()) delete start;
        if (i == 10 && cycle % 5 == 0) return;
        auto decision = team[static_cast<size_t>(i)].session->Decide(
            team[static_cast<size_t>(i)].token, Request(static_cast<uint64_t>(cycle), cycle),
            SteadyClock::now(), {});
        EXPECT_TRUE(decision.ok()) << decision.status();
      });
    }
    for (std::thread& t : threads) t.join();
  }
  ASSERT_TRUE(other->session->Decide(other->token, Request(1, 1), SteadyClock::now(), {}).ok());

  const TeamState::Snapshot a = registry.FindTeam({"m", "A"})->Take();
  EXPECT_EQ(a.sessions, 11);
  EXPECT_EQ(a.decisions, 11u * 20u - 4u);
  EXPECT_EQ(a.cycles, 20u);
  // Finished: cycles 1..12; 5 and 10 had 10 decisions.
  EXPECT_EQ(a.cycles_by_decisions[11], 10u);
  EXPECT_EQ(a.cycles_by_decisions[10], 2u);
  EXPECT_EQ(registry.FindTeam({"m", "B"})->Take().decisions, 1u);
  // The fake strategy does not mark.
  EXPECT_EQ(a.marking_computed + a.marking_reused, 0u);

  // GetStats carries them.
  MetricsRegistry metrics;
  const pb::GetStatsResponse stats = BuildStats({}, metrics, registry, 0);
  ASSERT_EQ(stats.team_states_size(), 2);
  const pb::TeamStateStats& sa = stats.team_states(0);
  EXPECT_EQ(sa.match_id(), "m");
  EXPECT_EQ(sa.team(), "A");
  EXPECT_EQ(sa.sessions(), 11u);
  EXPECT_EQ(sa.decisions(), a.decisions);
  EXPECT_EQ(sa.cycles(), 20u);
  ASSERT_EQ(sa.cycles_by_decisions_size(), static_cast<int>(TeamState::kDecisionBuckets));
  EXPECT_EQ(sa.cycles_by_decisions(11), 10u);
  EXPECT_EQ(stats.team_states(1).team(), "B");

  // And so does /metrics.
  BrainGauges gauges;
  gauges.teams = registry.TeamSnapshots();
  const std::string text = RenderPrometheus(metrics.Take(), gauges);
  EXPECT_THAT(text, HasSubstr("# TYPE ss2d_team_sessions gauge\n"));
  EXPECT_THAT(text, HasSubstr("ss2d_team_sessions{match=\"m\",team=\"A\"} 11\n"));
  EXPECT_THAT(text, HasSubstr("ss2d_team_decisions_total{match=\"m\",team=\"A\"} 216\n"));
  EXPECT_THAT(text, HasSubstr("ss2d_team_cycles_total{match=\"m\",team=\"B\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("ss2d_team_decisions_per_cycle_bucket{match=\"m\",team=\"A\","
                              "le=\"10\"} 2\n"));
  EXPECT_THAT(text, HasSubstr("ss2d_team_decisions_per_cycle_bucket{match=\"m\",team=\"A\","
                              "le=\"11\"} 12\n"));
  EXPECT_THAT(text, HasSubstr("ss2d_team_decisions_per_cycle_count{match=\"m\",team=\"A\"} 12\n"));
  EXPECT_THAT(text, HasSubstr("ss2d_team_decisions_per_cycle_sum{match=\"m\",team=\"A\"} 130\n"));
  EXPECT_THAT(text, HasSubstr("ss2d_team_marking_total{match=\"m\",team=\"A\",result=\"reused\"} "
                              "0\n"));
}

// --- shared_marking through the real decision path -------------------------

// A world model that serves a constructed world: the test sets it per
// player; Update only moves the clock.
class ConstructedWorldModel final : public WorldModel {
 public:
  ConstructedWorldModel(WorldState state, MatchParams params)
      : state_(std::move(state)), params_(std::move(params)) {}
  absl::Status Init(const pb::Hello& /*hello*/) override { return absl::OkStatus(); }
  void Update(const pb::DecisionRequest& request) override { state_.cycle = request.cycle(); }
  void OnCommandsSent(const PlayerCommands& /*commands*/) override {}
  const WorldState& state() const override { return state_; }
  const MatchParams& params() const override { return params_; }

 private:
  WorldState state_;
  MatchParams params_;
};

using ::ss2d::testing_util::DefaultParams;
using ::ss2d::testing_util::Player;

// Our homes in defence, roughly: a 4-3-3 in our half.
const Vector2D kOurs[12] = {{},       {-50, 0},   {-38, -6}, {-38, 6},   {-36, -16}, {-36, 16},
                            {-28, 0}, {-26, -10}, {-26, 10}, {-10, -15}, {-8, 0},    {-10, 15}};

// They attack down our right with the ball at (-22, 18); player `unum`
// sees the opponents off by `jitter` metres (its own world model's error),
// each opponent by a different amount.
WorldState DefendingWorld(int unum, double jitter) {
  WorldState w;
  w.cycle = 100;
  w.our_side = Side::kLeft;
  w.play_mode = PlayMode{GameMode::kPlayOn, ModeSide::kNone};
  w.self.unum = unum;
  w.self.goalie = unum == 1;
  w.self.pos = kOurs[unum];
  w.self.localized = true;
  w.self.pos_count = 0;
  w.ball.pos = Vector2D(-22, 18);
  w.ball.pos_count = 0;
  w.ball.vel_count = 0;
  w.offside_line_x = 0;
  w.our_defense_line_x = -38;
  w.from_fullstate = true;
  for (int u = 1; u <= 11; ++u) {
    if (u != unum) w.teammates.push_back(Player(true, u, kOurs[u]));
  }
  const Vector2D theirs[] = {{-22, 18.5}, {-33, 4},  {-34, -6}, {-30, 12}, {-25, -14},
                             {-15, 5},    {-12, 20}, {-40, 25}, {50, 0},   {5, -20}};
  int n = 0;
  for (const Vector2D& p : theirs) {
    ++n;
    const double dy = jitter * ((n * 7 + unum * 3) % 5 - 2) / 2.0;
    const double dx = jitter * ((n * 3 + unum * 5) % 5 - 2) / 2.0;
    w.opponents.push_back(Player(false, n + 1, p + Vector2D(dx, dy)));
  }
  return w;
}

struct TeamRun {
  // Per unum: the decision's commands and the spot it marked (if it did).
  std::map<int, pb::PlayerCommands> commands;
  std::map<int, std::optional<Vector2D>> spots;
  TeamState::Snapshot counters;
  TeamDecisions::MarkingPtr marking;
};

// The field players 2..11 of team A decide cycle 100 .. 100 + cycles - 1,
// all at once on their own threads, through SessionRegistry::Attach and
// Session::Decide, with the "rules" strategy (shared_marking and
// mark_in_defence as given).
TeamRun RunTeam(bool shared_marking, double jitter, int cycles = 1, bool mark_in_defence = true) {
  StrategyConfig config;
  config.shared_marking = shared_marking;
  config.mark_in_defence = mark_in_defence;
  absl::Mutex mu;
  std::map<int, ChainStrategy*> strategies;
  SessionFactories factories;
  factories.world_model =
      [jitter](const pb::Hello& hello) -> absl::StatusOr<std::unique_ptr<WorldModel>> {
    return std::make_unique<ConstructedWorldModel>(DefendingWorld(hello.unum(), jitter),
                                                   DefaultParams());
  };
  factories.strategy = [&](const pb::Hello& hello) -> absl::StatusOr<std::unique_ptr<Strategy>> {
    std::unique_ptr<Strategy> made = MakeStrategy("rules", config);
    absl::MutexLock lock(&mu);
    strategies[hello.unum()] = dynamic_cast<ChainStrategy*>(made.get());
    return made;
  };
  SessionRegistry registry(SessionRegistry::Options{}, factories);
  std::vector<SessionRegistry::Attached> team;
  for (int unum = 2; unum <= 11; ++unum) {
    absl::StatusOr<SessionRegistry::Attached> attached = registry.Attach(MakeHello("m", "A", unum));
    EXPECT_TRUE(attached.ok()) << attached.status();
    if (!attached.ok()) return {};
    team.push_back(*attached);
  }
  TeamRun run;
  for (int cycle = 100; cycle < 100 + cycles; ++cycle) {
    absl::Barrier* start = new absl::Barrier(static_cast<int>(team.size()));
    std::vector<std::thread> threads;
    for (const SessionRegistry::Attached& player : team) {
      threads.emplace_back([&, player, cycle] {
        if (start->Block()) delete start;
        absl::StatusOr<pb::Decision> decision = player.session->Decide(
            player.token, Request(static_cast<uint64_t>(cycle), cycle), SteadyClock::now(), {});
        ASSERT_TRUE(decision.ok()) << decision.status();
        absl::MutexLock lock(&mu);
        run.commands[player.session->key().unum] = decision->commands();
      });
    }
    for (std::thread& t : threads) t.join();
    if (shared_marking && mark_in_defence) {
      // Everyone who marked this cycle stood where the team's marking says.
      TeamDecisions::MarkingPtr marking =
          registry.FindTeam({"m", "A"})->FindMarking(TeamCycle{cycle, 0});
      EXPECT_NE(marking, nullptr) << "cycle " << cycle;
      if (marking == nullptr) return run;
      for (const auto& [unum, strategy] : strategies) {
        const std::optional<Vector2D>& spot = strategy->last_mark_spot();
        EXPECT_EQ(spot.has_value(), marking->assigned[static_cast<size_t>(unum)])
            << "cycle " << cycle << " unum " << unum;
        if (spot) {
          EXPECT_EQ(*spot, marking->spot[static_cast<size_t>(unum)]) << "unum " << unum;
        }
      }
      run.marking = marking;
    }
  }
  for (const auto& [unum, strategy] : strategies) run.spots[unum] = strategy->last_mark_spot();
  run.counters = registry.FindTeam({"m", "A"})->Take();
  return run;
}

// What player `unum` decides alone, without any team state.
pb::PlayerCommands AloneDecides(int unum, double jitter) {
  StrategyConfig config;
  config.mark_in_defence = true;
  std::unique_ptr<Strategy> strategy = MakeStrategy("rules", config);
  const MatchParams params = DefaultParams();
  return ToProto(strategy->Decide(DefendingWorld(unum, jitter), params, {}, nullptr));
}

int Markers(const TeamRun& run) {
  int n = 0;
  for (const auto& [unum, spot] : run.spots) n += spot.has_value() ? 1 : 0;
  return n;
}

TEST(SharedMarkingTest, OffLeavesEveryPlayersDecisionAsItWas) {
  const TeamRun run = RunTeam(/*shared_marking=*/false, /*jitter=*/1.5);
  ASSERT_EQ(run.commands.size(), 10u);
  EXPECT_GE(Markers(run), 3);  // the scenario has marking in it
  for (const auto& [unum, commands] : run.commands) {
    EXPECT_TRUE(MessageDifferencer::Equals(commands, AloneDecides(unum, 1.5)))
        << "unum " << unum << "\nteam: " << commands.DebugString()
        << "\nalone: " << AloneDecides(unum, 1.5).DebugString();
  }
  EXPECT_EQ(run.counters.marking_computed + run.counters.marking_reused, 0u);
  EXPECT_EQ(run.counters.decisions, 10u);
}

TEST(SharedMarkingTest, WithoutMarkingInDefenceNobodyMarksOrAssigns) {
  const TeamRun marking = RunTeam(/*shared_marking=*/true, /*jitter=*/0.0);
  const TeamRun zonal =
      RunTeam(/*shared_marking=*/true, /*jitter=*/0.0, /*cycles=*/1, /*mark_in_defence=*/false);
  ASSERT_EQ(zonal.commands.size(), 10u);
  EXPECT_GE(Markers(marking), 3);
  EXPECT_EQ(Markers(zonal), 0);
  EXPECT_EQ(zonal.counters.marking_computed + zonal.counters.marking_reused, 0u);
  // The markers now go elsewhere (their formation homes).
  int moved = 0;
  for (const auto& [unum, spot] : marking.spots) {
    if (spot && !MessageDifferencer::Equals(marking.commands.at(unum), zonal.commands.at(unum))) {
      ++moved;
    }
  }
  EXPECT_GE(moved, 3);
}

TEST(SharedMarkingTest, OnWithIdenticalWorldsDecidesAsAlone) {
  // Every player sees the same world (fullstate): one shared assignment is
  // the one each would have computed.
  const TeamRun run = RunTeam(/*shared_marking=*/true, /*jitter=*/0.0);
  ASSERT_EQ(run.commands.size(), 10u);
  EXPECT_GE(Markers(run), 3);
  for (const auto& [unum, commands] : run.commands) {
    EXPECT_TRUE(MessageDifferencer::Equals(commands, AloneDecides(unum, 0.0))) << "unum " << unum;
  }
  EXPECT_EQ(run.counters.marking_computed, 1u);
  EXPECT_GE(run.counters.marking_reused, 2u);
}

TEST(SharedMarkingTest, OnEveryPlayerFollowsTheOneAssignmentOfTheCycle) {
  // Different worlds (perception): each cycle, one player computes and all
  // who mark stand where it says (checked per cycle inside RunTeam).
  constexpr int kCycles = 12;
  const TeamRun run = RunTeam(/*shared_marking=*/true, /*jitter=*/1.5, kCycles);
  ASSERT_EQ(run.commands.size(), 10u);
  ASSERT_NE(run.marking, nullptr);
  EXPECT_GE(Markers(run), 3);
  EXPECT_EQ(run.counters.marking_computed, static_cast<uint64_t>(kCycles));
  EXPECT_GE(run.counters.marking_reused, 2u * kCycles);
  EXPECT_EQ(run.counters.decisions, 10u * kCycles);
  // Every finished cycle had all 10 field players.
  EXPECT_EQ(run.counters.cycles_by_decisions[10], kCycles - TeamState::kKeptCycles);

  // Each marked spot is the decider's, not the player's own: with their
  // own worlds at least one of them would have stood elsewhere.
  const TeamRun alone = RunTeam(/*shared_marking=*/false, /*jitter=*/1.5);
  int differ = 0;
  for (const auto& [unum, spot] : run.spots) {
    const std::optional<Vector2D>& own = alone.spots.at(unum);
    if (spot.has_value() != own.has_value() || (spot && own && spot->Dist(*own) > 1e-9)) ++differ;
  }
  EXPECT_GE(differ, 1);
  // One opponent, one marker.
  std::set<int> marked;
  for (size_t unum = 1; unum <= 11; ++unum) {
    const int opp = run.marking->opponent_unum[unum];
    if (run.marking->assigned[unum] && opp > 0) {
      EXPECT_TRUE(marked.insert(opp).second) << opp;
    }
  }
}

TEST(SharedMarkingTest, StrategyFileSwitchesItOnAtTheNextDecision) {
  // The strategy file of docs/OPERATIONS.md, hot-swapped in by a team
  // assignment: the new instances get the team state too.
  const std::string text =
      "name: \"rules_team_marks\"\nbase: \"rules\"\n"
      "params { team { shared_marking: true mark_in_defence: true } }\n";
  ParsedStrategyFile parsed;
  std::vector<StrategyFileError> errors;
  ASSERT_TRUE(ParseStrategyText("rules_team_marks.textproto", text, &parsed, &errors));
  std::shared_ptr<const StrategyDefinition> team_marks = DefinitionFromSpec(parsed, "", &errors);
  ASSERT_NE(team_marks, nullptr);
  EXPECT_TRUE(team_marks->config.shared_marking);
  ASSERT_NE(CompiledInDefinition("rules"), nullptr);
  EXPECT_FALSE(CompiledInDefinition("rules")->config.shared_marking);  // default off

  auto store = std::make_shared<StrategyStore>();
  store->Put(team_marks);
  SessionFactories factories;
  factories.world_model =
      [](const pb::Hello& hello) -> absl::StatusOr<std::unique_ptr<WorldModel>> {
    return std::make_unique<ConstructedWorldModel>(DefendingWorld(hello.unum(), 1.5),
                                                   DefaultParams());
  };
  factories.strategies = store;
  SessionRegistry registry(SessionRegistry::Options{}, factories);
  std::vector<SessionRegistry::Attached> team;
  for (int unum = 2; unum <= 11; ++unum) {
    absl::StatusOr<SessionRegistry::Attached> attached = registry.Attach(MakeHello("m", "A", unum));
    ASSERT_TRUE(attached.ok()) << attached.status();
    team.push_back(*attached);
  }
  const auto decide_all = [&](int cycle) {
    for (const SessionRegistry::Attached& player : team) {
      ASSERT_TRUE(player.session
                      ->Decide(player.token, Request(static_cast<uint64_t>(cycle), cycle),
                               SteadyClock::now(), {})
                      .ok());
    }
  };
  std::shared_ptr<TeamState> state = registry.FindTeam({"m", "A"});
  ASSERT_NE(state, nullptr);
  decide_all(100);
  EXPECT_EQ(team[0].session->strategy_name(), "rules");
  EXPECT_EQ(state->Take().marking_computed, 0u);

  ASSERT_TRUE(store->AssignTeam("m", "A", "rules_team_marks").ok());
  decide_all(101);
  EXPECT_EQ(team[0].session->strategy_name(), "rules_team_marks");
  const TeamState::Snapshot s = state->Take();
  EXPECT_EQ(s.marking_computed, 1u);
  EXPECT_GE(s.marking_reused, 2u);
  ASSERT_NE(state->FindMarking({101, 0}), nullptr);
  EXPECT_EQ(state->FindMarking({100, 0}), nullptr);
}

}  // namespace
}  // namespace ss2d::serving
