#include "service/serving/session_registry.h"

#include <gtest/gtest.h>

#include <memory>

#include "absl/synchronization/mutex.h"
#include "tests/serving/fakes.h"

namespace ss2d::serving {
namespace {

namespace pb = ::ss2d::brain::v1;
using ::ss2d::serving::testing::FakeCounters;
using ::ss2d::serving::testing::FakeFactories;
using ::ss2d::serving::testing::MakeHello;
using ::ss2d::serving::testing::ManualClock;
using SteadyClock = std::chrono::steady_clock;

class SessionRegistryTest : public ::testing::Test {
 protected:
  SessionRegistry::Options Options(size_t max_sessions = 8) {
    SessionRegistry::Options options;
    options.max_sessions = max_sessions;
    options.idle_timeout = absl::Minutes(1);
    options.clock = clock_.AsClock();
    return options;
  }

  FakeCounters counters_;
  ManualClock clock_;
};

pb::DecisionRequest Request(uint64_t sequence, int cycle) {
  pb::DecisionRequest request;
  request.set_sequence(sequence);
  request.set_cycle(cycle);
  return request;
}

TEST_F(SessionRegistryTest, SameKeyResumesAndKeepsTheModels) {
  SessionRegistry registry(Options(), FakeFactories(&counters_));
  absl::StatusOr<SessionRegistry::Attached> first = registry.Attach(MakeHello("m", "A", 7));
  ASSERT_TRUE(first.ok()) << first.status();
  EXPECT_FALSE(first->resumed);
  registry.Detach(*first);

  absl::StatusOr<SessionRegistry::Attached> second = registry.Attach(MakeHello("m", "A", 7));
  ASSERT_TRUE(second.ok()) << second.status();
  EXPECT_TRUE(second->resumed);
  EXPECT_EQ(second->session, first->session);
  EXPECT_EQ(counters_.world_models_made.load(), 1);
  EXPECT_EQ(counters_.strategies_made.load(), 1);
  EXPECT_EQ(counters_.inits.load(), 1);  // unchanged hello: not re-initialized
  EXPECT_EQ(registry.size(), 1u);
}

TEST_F(SessionRegistryTest, KeyIsMatchTeamAndUnum) {
  SessionRegistry registry(Options(), FakeFactories(&counters_));
  ASSERT_TRUE(registry.Attach(MakeHello("m1", "A", 7)).ok());
  ASSERT_TRUE(registry.Attach(MakeHello("m2", "A", 7)).ok());
  ASSERT_TRUE(registry.Attach(MakeHello("m1", "B", 7)).ok());
  ASSERT_TRUE(registry.Attach(MakeHello("m1", "A", 8)).ok());
  EXPECT_EQ(registry.size(), 4u);
  EXPECT_NE(registry.Find({"m1", "A", 7}), nullptr);
  EXPECT_EQ(registry.Find({"m3", "A", 7}), nullptr);
}

TEST_F(SessionRegistryTest, ChangedHelloReinitializes) {
  SessionRegistry registry(Options(), FakeFactories(&counters_));
  ASSERT_TRUE(registry.Attach(MakeHello("m", "A", 7)).ok());

  pb::Hello changed = MakeHello("m", "A", 7);
  changed.set_goalie(true);
  absl::StatusOr<SessionRegistry::Attached> resumed = registry.Attach(changed);
  ASSERT_TRUE(resumed.ok());
  EXPECT_TRUE(resumed->resumed);
  EXPECT_EQ(counters_.inits.load(), 2);              // Init again on the same model
  EXPECT_EQ(counters_.world_models_made.load(), 1);  // same kind of model
  EXPECT_EQ(counters_.strategies_made.load(), 1);    // same strategy name

  changed.set_use_fullstate(false);
  changed.set_strategy("other");
  ASSERT_TRUE(registry.Attach(changed).ok());
  EXPECT_EQ(counters_.world_models_made.load(), 2);
  EXPECT_EQ(counters_.strategies_made.load(), 2);
}

TEST_F(SessionRegistryTest, InitFailureIsReturnedAndNothingIsKept) {
  SessionRegistry registry(Options(), FakeFactories(&counters_));
  pb::Hello hello = MakeHello("m", "A", 7);
  hello.set_strategy("fail_init");
  absl::StatusOr<SessionRegistry::Attached> attached = registry.Attach(hello);
  EXPECT_EQ(attached.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(registry.size(), 0u);
}

TEST_F(SessionRegistryTest, LimitGivesResourceExhausted) {
  SessionRegistry registry(Options(/*max_sessions=*/2), FakeFactories(&counters_));
  ASSERT_TRUE(registry.Attach(MakeHello("m", "A", 1)).ok());
  ASSERT_TRUE(registry.Attach(MakeHello("m", "A", 2)).ok());
  absl::StatusOr<SessionRegistry::Attached> third = registry.Attach(MakeHello("m", "A", 3));
  EXPECT_EQ(third.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_NE(third.status().message().find("session limit"), std::string::npos);
  // A known player may still resume when the registry is full.
  EXPECT_TRUE(registry.Attach(MakeHello("m", "A", 2)).ok());
}

TEST_F(SessionRegistryTest, FullRegistryMakesRoomByDroppingIdleSessions) {
  SessionRegistry registry(Options(/*max_sessions=*/1), FakeFactories(&counters_));
  absl::StatusOr<SessionRegistry::Attached> old = registry.Attach(MakeHello("m", "A", 1));
  ASSERT_TRUE(old.ok());
  registry.Detach(*old);
  clock_.Advance(absl::Minutes(2));
  EXPECT_TRUE(registry.Attach(MakeHello("m", "A", 2)).ok());
  EXPECT_EQ(registry.Find({"m", "A", 1}), nullptr);
}

TEST_F(SessionRegistryTest, DropIdleKeepsAttachedAndRecentSessions) {
  SessionRegistry registry(Options(), FakeFactories(&counters_));
  absl::StatusOr<SessionRegistry::Attached> attached = registry.Attach(MakeHello("m", "A", 1));
  absl::StatusOr<SessionRegistry::Attached> detached = registry.Attach(MakeHello("m", "A", 2));
  ASSERT_TRUE(attached.ok() && detached.ok());
  registry.Detach(*detached);

  clock_.Advance(absl::Seconds(30));
  EXPECT_EQ(registry.DropIdle(), 0);  // not idle long enough
  clock_.Advance(absl::Seconds(31));
  EXPECT_EQ(registry.DropIdle(), 1);  // only the detached one
  EXPECT_NE(registry.Find({"m", "A", 1}), nullptr);
  EXPECT_EQ(registry.Find({"m", "A", 2}), nullptr);
}

TEST_F(SessionRegistryTest, NewerStreamTakesTheSessionOver) {
  SessionRegistry registry(Options(), FakeFactories(&counters_));
  absl::StatusOr<SessionRegistry::Attached> old = registry.Attach(MakeHello("m", "A", 1));
  absl::StatusOr<SessionRegistry::Attached> fresh = registry.Attach(MakeHello("m", "A", 1));
  ASSERT_TRUE(old.ok() && fresh.ok());
  const auto now = SteadyClock::now();
  EXPECT_EQ(old->session->Decide(old->token, Request(1, 1), now, {}).status().code(),
            absl::StatusCode::kAborted);
  EXPECT_TRUE(fresh->session->Decide(fresh->token, Request(1, 1), now, {}).ok());
  // The old stream closing must not detach the new owner.
  registry.Detach(*old);
  EXPECT_TRUE(fresh->session->attached());
  // Nor may the old stream's goodbye remove it.
  registry.Remove(*old);
  EXPECT_EQ(registry.size(), 1u);
  registry.Remove(*fresh);
  EXPECT_EQ(registry.size(), 0u);
}

TEST_F(SessionRegistryTest, DecideRunsTheModelsAndFillsTheDecision) {
  SessionRegistry registry(Options(), FakeFactories(&counters_));
  absl::StatusOr<SessionRegistry::Attached> attached = registry.Attach(MakeHello("m", "A", 1));
  ASSERT_TRUE(attached.ok());
  pb::DecisionRequest request = Request(41, 123);
  absl::StatusOr<pb::Decision> first =
      attached->session->Decide(attached->token, request, SteadyClock::now(), {});
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(first->sequence(), 41u);
  EXPECT_EQ(first->cycle(), 123);
  EXPECT_EQ(first->commands().body().dash().power(), 123.0);
  EXPECT_GE(first->timings().total_us(), first->timings().decide_us());

  // The strategy's deadline: received + min(deadline_ms, cap) - margin.
  const auto received = SteadyClock::now();
  DecisionTimingOptions timing;
  request = Request(41, 123);
  request.set_deadline_ms(30);
  ASSERT_TRUE(attached->session->Decide(attached->token, request, received, timing).ok());
  EXPECT_EQ(counters_.last_deadline_ticks.load(),
            DecisionDeadline(received, 30, timing).time_since_epoch().count());
  EXPECT_EQ(counters_.commands_sent.load(), 0);  // no previous_sent yet

  request = Request(42, 124);
  *request.mutable_previous_sent() = first->commands();
  ASSERT_TRUE(attached->session->Decide(attached->token, request, SteadyClock::now(), {}).ok());
  EXPECT_EQ(counters_.commands_sent.load(), 1);
  EXPECT_EQ(counters_.updates.load(), 3);
  EXPECT_EQ(attached->session->decisions(), 3u);
}

TEST(DecisionDeadlineTest, CappedAndMargined) {
  DecisionTimingOptions options;
  options.max_budget = absl::Milliseconds(100);
  options.margin = absl::Milliseconds(5);
  const auto t0 = SteadyClock::time_point{} + std::chrono::hours(1);
  EXPECT_EQ(DecisionDeadline(t0, 40, options), t0 + std::chrono::milliseconds(35));
  EXPECT_EQ(DecisionDeadline(t0, 500, options), t0 + std::chrono::milliseconds(95));
  EXPECT_EQ(DecisionDeadline(t0, 0, options), t0 + std::chrono::milliseconds(95));
  EXPECT_EQ(DecisionDeadline(t0, 3, options), t0);  // never before the request arrived
}

}  // namespace
}  // namespace ss2d::serving
