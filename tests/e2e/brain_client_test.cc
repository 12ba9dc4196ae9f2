// BrainClient against the in-process FakeBrain on 127.0.0.1: the stream is
// driven on the caller's thread (Submit writes, Await polls), so these check
// the contract that this must keep: answers matched by sequence, the
// deadline bounds Await, late answers are dropped and counted, a broken
// stream is resumed with a new Hello and sequences from 1, and no stream
// means sent = false at once.
#include "client-agent/runtime/brain_client.h"

#include <chrono>
#include <optional>
#include <string>
#include <thread>

#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"
#include "tests/e2e/fake_brain.h"

namespace ss2d::agent {
namespace {

using Clock = BrainClient::Clock;

BrainClientOptions OptionsFor(int port) {
  BrainClientOptions options;
  options.target = absl::StrCat("127.0.0.1:", port);
  options.min_backoff_ms = 20;
  options.max_backoff_ms = 100;
  return options;
}

brain::v1::Hello TestHello() {
  brain::v1::Hello hello;
  hello.set_team_name("TEST");
  hello.set_unum(4);
  hello.set_side(brain::v1::SIDE_LEFT);
  return hello;
}

bool WaitLive(const BrainClient& client, int timeout_ms = 5000) {
  const auto until = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!client.live() && Clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return client.live();
}

brain::v1::DecisionRequest RequestForCycle(int cycle) {
  brain::v1::DecisionRequest request;
  request.set_cycle(cycle);
  request.set_trigger(brain::v1::DECISION_TRIGGER_THINK);
  return request;
}

TEST(BrainClientTest, EveryRequestGetsItsOwnAnswerInOrder) {
  e2e::FakeBrain brain(0, 0);
  BrainClient client(OptionsFor(brain.port()));
  client.SetHello(TestHello());
  ASSERT_TRUE(WaitLive(client));
  for (int i = 1; i <= 50; ++i) {
    const BrainClient::Ticket ticket = client.Submit(RequestForCycle(i));
    ASSERT_TRUE(ticket.sent) << i;
    EXPECT_EQ(ticket.stream, 1u);
    EXPECT_EQ(ticket.sequence, static_cast<uint64_t>(i));
    std::optional<brain::v1::Decision> decision =
        client.Await(ticket, Clock::now() + std::chrono::seconds(2));
    ASSERT_TRUE(decision.has_value()) << i;
    EXPECT_EQ(decision->sequence(), ticket.sequence);
    EXPECT_EQ(decision->commands().say().message(), absl::StrCat("s", i));
  }
  EXPECT_EQ(brain.requests(), 50);
  EXPECT_EQ(brain.sequence_errors(), 0);
  EXPECT_EQ(client.counters().late_dropped, 0);
  ASSERT_EQ(brain.hellos().size(), 1u);
  EXPECT_EQ(brain.hello().unum(), 4);
}

TEST(BrainClientTest, SlowAnswerEndsAwaitAtTheDeadlineAndIsDroppedAsLate) {
  // Every 2nd request is answered 300 ms late.
  e2e::FakeBrain brain(/*late_every=*/2, /*late_ms=*/300);
  BrainClient client(OptionsFor(brain.port()));
  client.SetHello(TestHello());
  ASSERT_TRUE(WaitLive(client));
  const BrainClient::Ticket first = client.Submit(RequestForCycle(1));
  ASSERT_TRUE(client.Await(first, Clock::now() + std::chrono::seconds(2)).has_value());

  const BrainClient::Ticket slow = client.Submit(RequestForCycle(2));
  ASSERT_TRUE(slow.sent);
  const Clock::time_point start = Clock::now();
  EXPECT_FALSE(client.Await(slow, start + std::chrono::milliseconds(40)).has_value());
  // Returned at the deadline, long before the answer (generous margin for
  // a loaded machine, well below the 300 ms the answer takes).
  EXPECT_LT(Clock::now() - start, std::chrono::milliseconds(250));

  // The next request's answer comes after the late one, which is dropped.
  const BrainClient::Ticket third = client.Submit(RequestForCycle(3));
  ASSERT_TRUE(third.sent);
  std::optional<brain::v1::Decision> decision =
      client.Await(third, Clock::now() + std::chrono::seconds(2));
  ASSERT_TRUE(decision.has_value());
  EXPECT_EQ(decision->sequence(), 3u);
  EXPECT_EQ(client.counters().late_dropped, 1);
}

TEST(BrainClientTest, BrokenStreamIsResumedWithAHelloAndSequencesFromOne) {
  // The 3rd request ends its stream with INVALID_ARGUMENT.
  e2e::FakeBrain brain(0, 0, /*fail_at_request=*/3);
  BrainClient client(OptionsFor(brain.port()));
  brain::v1::Hello hello = TestHello();
  client.SetHello(hello);
  ASSERT_TRUE(WaitLive(client));
  for (int i = 1; i <= 2; ++i) {
    const BrainClient::Ticket ticket = client.Submit(RequestForCycle(i));
    ASSERT_TRUE(client.Await(ticket, Clock::now() + std::chrono::seconds(2)).has_value());
  }
  brain::v1::ChangePlayerType change;
  change.set_unum(7);
  change.set_type(3);
  client.AddChange(change);
  const BrainClient::Ticket refused = client.Submit(RequestForCycle(3));
  ASSERT_TRUE(refused.sent);
  // The stream breaks: Await returns without an answer, before its deadline.
  const Clock::time_point start = Clock::now();
  EXPECT_FALSE(client.Await(refused, start + std::chrono::seconds(3)).has_value());
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(2));

  // The background thread resumes; the next live stream is number 2.
  const auto until = Clock::now() + std::chrono::seconds(5);
  BrainClient::Ticket ticket;
  while (Clock::now() < until) {
    ticket = client.Submit(RequestForCycle(4));
    if (ticket.sent) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(ticket.sent);
  EXPECT_EQ(ticket.stream, 2u);
  EXPECT_EQ(ticket.sequence, 1u);
  std::optional<brain::v1::Decision> decision =
      client.Await(ticket, Clock::now() + std::chrono::seconds(2));
  ASSERT_TRUE(decision.has_value());
  EXPECT_EQ(decision->sequence(), 1u);
  EXPECT_EQ(client.counters().reconnects, 1);
  EXPECT_EQ(brain.sequence_errors(), 0);
  ASSERT_EQ(brain.hellos().size(), 2u);
  ASSERT_EQ(brain.hellos()[1].init().changes_size(), 1);
  EXPECT_EQ(brain.hellos()[1].init().changes(0).unum(), 7);
}

TEST(BrainClientTest, WithoutABrainSubmitSendsNothingAndShutdownIsPrompt) {
  int free_port = 0;
  {
    e2e::FakeBrain gone(0, 0);  // a port that was free a moment ago
    free_port = gone.port();
  }
  const Clock::time_point start = Clock::now();
  {
    BrainClient client(OptionsFor(free_port));
    client.SetHello(TestHello());
    for (int i = 0; i < 5; ++i) {
      const BrainClient::Ticket ticket = client.Submit(RequestForCycle(i));
      EXPECT_FALSE(ticket.sent);
      EXPECT_FALSE(client.Await(ticket, Clock::now() + std::chrono::milliseconds(40)).has_value());
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_FALSE(client.live());
  }
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(3));
}

TEST(BrainClientTest, ShutdownSaysGoodbyeOnTheLiveStream) {
  e2e::FakeBrain brain(0, 0);
  {
    BrainClient client(OptionsFor(brain.port()));
    client.SetHello(TestHello());
    ASSERT_TRUE(WaitLive(client));
    const BrainClient::Ticket ticket = client.Submit(RequestForCycle(1));
    ASSERT_TRUE(client.Await(ticket, Clock::now() + std::chrono::seconds(2)).has_value());
    client.Shutdown("test over");
    EXPECT_FALSE(client.live());
    EXPECT_FALSE(client.Submit(RequestForCycle(2)).sent);
  }
  const auto until = Clock::now() + std::chrono::seconds(2);
  while (!brain.got_goodbye() && Clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_TRUE(brain.got_goodbye());
}

}  // namespace
}  // namespace ss2d::agent
