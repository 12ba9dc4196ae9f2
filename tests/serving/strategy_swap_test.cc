// Strategy hot swap: StrategyStore resolution and assignments, sessions
// picking a swap up at their next decision (never inside one), the old
// definition freed once no session uses it, a thread hammer of swaps while
// decisions run, and the BrainAdmin strategy calls over real gRPC on
// 127.0.0.1 (token, NOT_FOUND for unknown names, metrics under the new
// strategy's name).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/synchronization/notification.h"
#include "grpcpp/grpcpp.h"
#include "service/serving/server.h"
#include "service/serving/session.h"
#include "service/strategy/strategy_store.h"
#include "tests/serving/fakes.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Woverloaded-virtual"
#include "ss2d/brain/v1/admin.grpc.pb.h"
#include "ss2d/brain/v1/session.grpc.pb.h"
#pragma GCC diagnostic pop

namespace ss2d::serving {
namespace {

namespace pb = ::ss2d::brain::v1;
using ::ss2d::serving::testing::FakeCounters;
using ::ss2d::serving::testing::FakeFactories;
using ::ss2d::serving::testing::FakeStrategy;
using ::ss2d::serving::testing::MakeHello;
using ::testing::HasSubstr;

constexpr char kToken[] = "swap-token";

// A test definition: builds FakeStrategy instances (counted in `counters`).
std::shared_ptr<const StrategyDefinition> FakeDefinition(const std::string& name,
                                                         FakeCounters* counters,
                                                         const std::string& description = "") {
  auto definition = std::make_shared<StrategyDefinition>();
  definition->name = name;
  definition->description = description;
  definition->make_for_test = [counters] {
    counters->strategies_made.fetch_add(1);
    return std::make_unique<FakeStrategy>(counters);
  };
  return definition;
}

std::shared_ptr<StrategyStore> FakeStore(FakeCounters* counters) {
  StrategyStore::Options options;
  options.default_name = "a";
  options.compiled_in = {FakeDefinition("a", counters), FakeDefinition("b", counters),
                         FakeDefinition("c", counters)};
  return std::make_shared<StrategyStore>(std::move(options));
}

pb::DecisionRequest Request(int cycle) {
  pb::DecisionRequest request;
  request.set_sequence(static_cast<uint64_t>(cycle));
  request.set_cycle(cycle);
  request.set_deadline_ms(80);
  request.add_messages()->mutable_think();
  return request;
}

TEST(StrategyStoreTest, CompiledInNamesAreThere) {
  StrategyStore store;
  for (const char* name :
       {"rules", "chain", "rules_classic", "rules_goal_side_marks", "baseline"}) {
    std::shared_ptr<const StrategyDefinition> definition = store.Find(name);
    ASSERT_NE(definition, nullptr) << name;
    EXPECT_EQ(definition->source, "compiled-in");
    absl::StatusOr<std::unique_ptr<Strategy>> built = BuildStrategy(*definition);
    ASSERT_TRUE(built.ok()) << built.status();
    EXPECT_NE(*built, nullptr);
  }
  EXPECT_EQ(store.Find("nope"), nullptr);
  EXPECT_EQ(store.List().size(), 5u);
  // rules_classic differs from rules where ClassicRulesConfig says.
  EXPECT_EQ(store.Find("rules_classic")->config.tackle.min_probability, 0.8);
  EXPECT_NE(store.Find("rules")->config.tackle.min_probability, 0.8);
}

TEST(StrategyStoreTest, ResolutionOrder) {
  FakeCounters counters;
  std::shared_ptr<StrategyStore> store = FakeStore(&counters);
  const StrategyStore::Who who{"m1", "T", "s1", "b"};
  EXPECT_EQ(store->Resolve(who).definition->name, "b");
  EXPECT_EQ(store->Resolve(who).via, "hello");
  EXPECT_EQ(store->Resolve({"m1", "T", "s1", "unknown"}).definition->name, "a");
  EXPECT_EQ(store->Resolve({"m1", "T", "s1", "unknown"}).via, "default");

  ASSERT_TRUE(store->AssignTeam("*", "T", "c").ok());
  EXPECT_EQ(store->Resolve(who).definition->name, "c");
  EXPECT_EQ(store->Resolve(who).via, "team(*)");
  ASSERT_TRUE(store->AssignTeam("m1", "T", "a").ok());
  EXPECT_EQ(store->Resolve(who).definition->name, "a");
  EXPECT_EQ(store->Resolve(who).via, "team");
  // Another match of the team still gets the "*" assignment.
  EXPECT_EQ(store->Resolve({"m2", "T", "s9", ""}).definition->name, "c");
  ASSERT_TRUE(store->AssignSession("s1", "b").ok());
  EXPECT_EQ(store->Resolve(who).via, "session");
  EXPECT_EQ(store->Resolve(who).definition->name, "b");

  // Clearing falls back to the next rule; AssignTeam reports the previous.
  absl::StatusOr<std::string> previous = store->AssignSession("s1", "");
  ASSERT_TRUE(previous.ok());
  EXPECT_EQ(*previous, "b");
  EXPECT_EQ(store->Resolve(who).via, "team");
  EXPECT_EQ(store->Assignments().size(), 2u);
}

TEST(StrategyStoreTest, UnknownNamesAreRefusedWithAReason) {
  FakeCounters counters;
  std::shared_ptr<StrategyStore> store = FakeStore(&counters);
  const uint64_t version = store->version();
  absl::StatusOr<std::string> set = store->AssignTeam("m1", "T", "nope");
  ASSERT_FALSE(set.ok());
  EXPECT_EQ(set.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(set.status().message(), HasSubstr("'nope'"));
  EXPECT_THAT(set.status().message(), HasSubstr("a, b, c"));
  EXPECT_EQ(store->AssignSession("s1", "nope").status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(store->AssignTeam("m1", "", "a").status().code(), absl::StatusCode::kInvalidArgument);
  // Nothing changed.
  EXPECT_EQ(store->version(), version);
  EXPECT_TRUE(store->Assignments().empty());
}

class SessionSwapTest : public ::testing::Test {
 protected:
  void SetUp() override {
    store_ = FakeStore(&counters_);
    factories_ = FakeFactories(&counters_);
    factories_.strategies = store_;
  }

  std::unique_ptr<Session> NewSession(int unum, const std::string& hello_strategy = "") {
    pb::Hello hello = MakeHello("m1", "T", unum);
    hello.set_strategy(hello_strategy);
    absl::StatusOr<std::unique_ptr<Session>> session =
        Session::Create(SessionKey::Of(hello), absl::StrCat("s", unum), hello, factories_,
                        [] { return absl::Now(); });
    EXPECT_TRUE(session.ok()) << session.status();
    return session.ok() ? *std::move(session) : nullptr;
  }

  // One decision; returns the strategy that made it ("" on failure).
  static std::string DecideWith(Session& session, uint64_t owner, int cycle,
                                bool* swapped = nullptr) {
    DecisionInfo info;
    absl::StatusOr<pb::Decision> decision = session.Decide(
        owner, Request(cycle), std::chrono::steady_clock::now(), DecisionTimingOptions{}, &info);
    EXPECT_TRUE(decision.ok()) << decision.status();
    if (!decision.ok()) return "";
    if (swapped != nullptr) *swapped = info.strategy_swapped;
    return info.strategy;
  }

  FakeCounters counters_;
  std::shared_ptr<StrategyStore> store_;
  SessionFactories factories_;
};

TEST_F(SessionSwapTest, SwapTakesEffectAtTheNextDecision) {
  std::unique_ptr<Session> session = NewSession(7, "b");
  const uint64_t owner = session->Attach();
  EXPECT_EQ(session->strategy_name(), "b");
  EXPECT_EQ(session->strategy_via(), "hello");
  bool swapped = true;
  EXPECT_EQ(DecideWith(*session, owner, 1, &swapped), "b");
  EXPECT_FALSE(swapped);
  const int made = counters_.strategies_made.load();

  ASSERT_TRUE(store_->AssignTeam("m1", "T", "c").ok());
  // Nothing happens until the session decides.
  EXPECT_EQ(session->strategy_name(), "b");
  EXPECT_EQ(DecideWith(*session, owner, 2, &swapped), "c");
  EXPECT_TRUE(swapped);
  EXPECT_EQ(session->strategy_name(), "c");
  EXPECT_EQ(session->strategy_via(), "team");
  EXPECT_EQ(counters_.strategies_made.load(), made + 1);
  EXPECT_EQ(DecideWith(*session, owner, 3, &swapped), "c");
  EXPECT_FALSE(swapped);

  // An assignment of another team moves the version but builds nothing.
  ASSERT_TRUE(store_->AssignTeam("m1", "Other", "a").ok());
  EXPECT_EQ(DecideWith(*session, owner, 4, &swapped), "c");
  EXPECT_FALSE(swapped);
  EXPECT_EQ(counters_.strategies_made.load(), made + 1);

  // A per-session assignment beats the team's; clearing it goes back.
  ASSERT_TRUE(store_->AssignSession("s7", "a").ok());
  EXPECT_EQ(DecideWith(*session, owner, 5), "a");
  ASSERT_TRUE(store_->AssignSession("s7", "").ok());
  EXPECT_EQ(DecideWith(*session, owner, 6), "c");
  ASSERT_TRUE(store_->AssignTeam("m1", "T", "").ok());
  EXPECT_EQ(DecideWith(*session, owner, 7), "b");
}

TEST_F(SessionSwapTest, AnUnknownHelloNamePlaysTheDefaultAndSaysSo) {
  ::testing::internal::CaptureStderr();
  std::unique_ptr<Session> session = NewSession(9, "no_such_strategy");
  const std::string said = ::testing::internal::GetCapturedStderr();
  ASSERT_NE(session, nullptr);
  EXPECT_EQ(session->strategy_via(), "default");
  EXPECT_NE(said.find("asked for strategy 'no_such_strategy', which is not loaded"),
            std::string::npos)
      << said;
  // A known name says nothing.
  ::testing::internal::CaptureStderr();
  std::unique_ptr<Session> known = NewSession(8, "b");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST_F(SessionSwapTest, InFlightDecisionKeepsItsStrategy) {
  std::unique_ptr<Session> session = NewSession(5);
  const uint64_t owner = session->Attach();
  absl::Notification entered;
  absl::Notification gate;
  counters_.gated_unum = 5;
  counters_.gate_entered = &entered;
  counters_.gate = &gate;
  std::string first;
  std::thread decider([&] { first = DecideWith(*session, owner, 1); });
  entered.WaitForNotification();
  // The decision is inside the strategy now: swap under it.
  ASSERT_TRUE(store_->AssignTeam("m1", "T", "b").ok());
  gate.Notify();
  decider.join();
  EXPECT_EQ(first, "a");
  counters_.gate = nullptr;
  EXPECT_EQ(DecideWith(*session, owner, 2), "b");
}

TEST_F(SessionSwapTest, ReplacedDefinitionIsFreedWhenNoSessionUsesIt) {
  std::weak_ptr<const StrategyDefinition> old_x;
  {
    std::shared_ptr<const StrategyDefinition> x1 = FakeDefinition("x", &counters_, "v1");
    old_x = x1;
    store_->Put(std::move(x1));
  }
  ASSERT_TRUE(store_->AssignTeam("m1", "T", "x").ok());
  std::unique_ptr<Session> s1 = NewSession(1);
  std::unique_ptr<Session> s2 = NewSession(2);
  const uint64_t o1 = s1->Attach();
  const uint64_t o2 = s2->Attach();
  EXPECT_EQ(DecideWith(*s1, o1, 1), "x");
  EXPECT_EQ(DecideWith(*s2, o2, 1), "x");

  // A reload replaces "x": the store lets go of v1, the sessions do not yet.
  store_->Put(FakeDefinition("x", &counters_, "v2"));
  EXPECT_FALSE(old_x.expired());
  EXPECT_EQ(DecideWith(*s1, o1, 2), "x");
  EXPECT_FALSE(old_x.expired());  // s2 has not decided since
  EXPECT_EQ(DecideWith(*s2, o2, 2), "x");
  EXPECT_TRUE(old_x.expired());
  EXPECT_EQ(store_->Find("x")->description, "v2");
}

TEST_F(SessionSwapTest, ConcurrentSwapsWhileDecisionsRun) {
  constexpr int kSessions = 8;
  constexpr int kSwaps = 2000;
  std::vector<std::unique_ptr<Session>> sessions;
  std::vector<uint64_t> owners;
  for (int unum = 1; unum <= kSessions; ++unum) {
    sessions.push_back(NewSession(unum));
    owners.push_back(sessions.back()->Attach());
  }
  std::atomic<bool> stop{false};
  std::atomic<int> failed{0};
  std::atomic<int> decided{0};
  std::atomic<int> swaps_seen{0};
  std::vector<std::thread> deciders;
  for (int i = 0; i < kSessions; ++i) {
    deciders.emplace_back([&, i] {
      int cycle = 0;
      while (!stop.load()) {
        DecisionInfo info;
        absl::StatusOr<pb::Decision> decision =
            sessions[i]->Decide(owners[i], Request(++cycle), std::chrono::steady_clock::now(),
                                DecisionTimingOptions{}, &info);
        if (!decision.ok() || !decision->commands().has_body() ||
            (info.strategy != "a" && info.strategy != "b" && info.strategy != "c")) {
          failed.fetch_add(1);
        }
        decided.fetch_add(1);
        if (info.strategy_swapped) swaps_seen.fetch_add(1);
      }
    });
  }
  // Team swaps, session swaps and overlay replacements, all at once.
  std::thread reloader([&] {
    for (int i = 0; i < kSwaps / 4; ++i) {
      store_->Put(FakeDefinition("x", &counters_, absl::StrCat("v", i)));
      if (i % 2 == 0) store_->AssignSession(absl::StrCat("s", 1 + i % kSessions), "").IgnoreError();
    }
  });
  const char* names[] = {"a", "b", "c"};
  for (int i = 0; i < kSwaps; ++i) {
    ASSERT_TRUE(store_->AssignTeam("m1", "T", names[i % 3]).ok());
    if (i % 7 == 0) {
      ASSERT_TRUE(
          store_->AssignSession(absl::StrCat("s", 1 + i % kSessions), names[(i + 1) % 3]).ok());
    }
  }
  reloader.join();
  // Every session settles on the last assignment at its next decision.
  for (int i = 0; i < kSessions; ++i)
    store_->AssignSession(absl::StrCat("s", i + 1), "").IgnoreError();
  ASSERT_TRUE(store_->AssignTeam("m1", "T", "b").ok());
  const int before = decided.load();
  while (decided.load() < before + 4 * kSessions) std::this_thread::yield();
  stop.store(true);
  for (std::thread& t : deciders) t.join();

  EXPECT_EQ(failed.load(), 0);
  EXPECT_GT(decided.load(), kSessions);
  EXPECT_GT(swaps_seen.load(), 0);
  for (int i = 0; i < kSessions; ++i) {
    EXPECT_EQ(DecideWith(*sessions[i], owners[i], 100000), "b") << i;
  }
}

// Over gRPC: a real BrainServer with the fake world model and the store.
class AdminStrategyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ServerOptions options;
    options.listen_address = "127.0.0.1:0";
    options.workers = 2;
    options.admin.token = kToken;
    store_ = FakeStore(&counters_);
    SessionFactories factories = FakeFactories(&counters_);
    factories.strategies = store_;
    absl::StatusOr<std::unique_ptr<BrainServer>> server =
        BrainServer::Start(std::move(options), std::move(factories));
    ASSERT_TRUE(server.ok()) << server.status();
    server_ = *std::move(server);
    channel_ = grpc::CreateChannel(server_->address(), grpc::InsecureChannelCredentials());
    admin_ = pb::BrainAdmin::NewStub(channel_);
    player_ = pb::PlayerSession::NewStub(channel_);
  }

  static std::unique_ptr<grpc::ClientContext> Context(const std::string& token) {
    auto context = std::make_unique<grpc::ClientContext>();
    context->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    if (!token.empty()) context->AddMetadata("authorization", absl::StrCat("Bearer ", token));
    return context;
  }

  FakeCounters counters_;
  std::shared_ptr<StrategyStore> store_;
  std::unique_ptr<BrainServer> server_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<pb::BrainAdmin::Stub> admin_;
  std::unique_ptr<pb::PlayerSession::Stub> player_;
};

TEST_F(AdminStrategyTest, StrategyCallsWithoutTokenAreRefused) {
  pb::SetStrategyRequest set;
  set.set_match_id("m1");
  set.set_team("T");
  set.set_strategy("b");
  pb::SetStrategyResponse set_response;
  EXPECT_EQ(admin_->SetStrategy(Context("").get(), set, &set_response).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(admin_->SetStrategy(Context("wrong").get(), set, &set_response).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  pb::ListStrategiesResponse list;
  EXPECT_EQ(admin_->ListStrategies(Context("").get(), {}, &list).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  pb::GetActiveStrategyResponse active;
  EXPECT_EQ(admin_->GetActiveStrategy(Context("").get(), {}, &active).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  pb::ReloadStrategiesResponse reload;
  EXPECT_EQ(admin_->ReloadStrategies(Context("").get(), {}, &reload).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  // Nothing was assigned.
  EXPECT_TRUE(store_->Assignments().empty());
}

TEST_F(AdminStrategyTest, ListSetGetAndErrors) {
  pb::ListStrategiesResponse list;
  ASSERT_TRUE(admin_->ListStrategies(Context(kToken).get(), {}, &list).ok());
  EXPECT_THAT(list.names(), ::testing::ElementsAre("a", "b", "c"));
  EXPECT_EQ(list.default_strategy(), "a");

  pb::SetStrategyRequest set;
  set.set_match_id("m1");
  set.set_team("T");
  set.set_strategy("nope");
  pb::SetStrategyResponse set_response;
  grpc::Status status = admin_->SetStrategy(Context(kToken).get(), set, &set_response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_THAT(status.error_message(), HasSubstr("no strategy named 'nope'"));

  set.set_strategy("c");
  ASSERT_TRUE(admin_->SetStrategy(Context(kToken).get(), set, &set_response).ok());
  EXPECT_EQ(set_response.previous(), "");
  set.set_strategy("b");
  ASSERT_TRUE(admin_->SetStrategy(Context(kToken).get(), set, &set_response).ok());
  EXPECT_EQ(set_response.previous(), "c");

  pb::GetActiveStrategyRequest get;
  get.set_match_id("m1");
  get.set_team("T");
  pb::GetActiveStrategyResponse active;
  ASSERT_TRUE(admin_->GetActiveStrategy(Context(kToken).get(), get, &active).ok());
  EXPECT_EQ(active.strategy(), "b");

  pb::SetStrategyRequest by_session;
  by_session.set_session_id("s404");
  by_session.set_strategy("a");
  status = admin_->SetStrategy(Context(kToken).get(), by_session, &set_response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_THAT(status.error_message(), HasSubstr("s404"));
  pb::SetStrategyRequest neither;
  neither.set_strategy("a");
  EXPECT_EQ(admin_->SetStrategy(Context(kToken).get(), neither, &set_response).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
  // No strategy directory: nothing to reload.
  pb::ReloadStrategiesResponse reload;
  EXPECT_EQ(admin_->ReloadStrategies(Context(kToken).get(), {}, &reload).error_code(),
            grpc::StatusCode::FAILED_PRECONDITION);
}

// A player streams decisions while the admin swaps its team: the answers
// and the metrics series move to the new name, no decision fails.
TEST_F(AdminStrategyTest, SwapDuringAStreamCountsUnderTheNewName) {
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
  auto stream = player_->Play(&context);
  pb::AgentMessage message;
  *message.mutable_hello() = MakeHello("m1", "T", 9);
  pb::BrainMessage reply;
  ASSERT_TRUE(stream->Write(message));
  ASSERT_TRUE(stream->Read(&reply));
  ASSERT_TRUE(reply.has_hello_ack());
  EXPECT_EQ(reply.hello_ack().strategy(), "a");
  const std::string session_id = reply.hello_ack().session_id();

  auto decide = [&](int cycle) {
    *message.mutable_decision() = Request(cycle);
    ASSERT_TRUE(stream->Write(message));
    ASSERT_TRUE(stream->Read(&reply));
    ASSERT_TRUE(reply.has_decision()) << reply.DebugString();
  };
  for (int cycle = 1; cycle <= 3; ++cycle) decide(cycle);

  pb::SetStrategyRequest set;
  set.set_match_id("m1");
  set.set_team("T");
  set.set_strategy("c");
  pb::SetStrategyResponse set_response;
  ASSERT_TRUE(admin_->SetStrategy(Context(kToken).get(), set, &set_response).ok());
  EXPECT_EQ(set_response.sessions_affected(), 1);
  for (int cycle = 4; cycle <= 8; ++cycle) decide(cycle);

  pb::GetActiveStrategyRequest get;
  get.set_session_id(session_id);
  pb::GetActiveStrategyResponse active;
  ASSERT_TRUE(admin_->GetActiveStrategy(Context(kToken).get(), get, &active).ok());
  EXPECT_EQ(active.strategy(), "c");
  ASSERT_EQ(active.sessions_size(), 1);
  EXPECT_EQ(active.sessions(0).via(), "team");

  // A per-session swap through the admin too.
  pb::SetStrategyRequest by_session;
  by_session.set_session_id(session_id);
  by_session.set_strategy("b");
  ASSERT_TRUE(admin_->SetStrategy(Context(kToken).get(), by_session, &set_response).ok());
  for (int cycle = 9; cycle <= 10; ++cycle) decide(cycle);

  stream->WritesDone();
  while (stream->Read(&reply)) {
  }
  ASSERT_TRUE(stream->Finish().ok());

  pb::GetStatsResponse stats;
  ASSERT_TRUE(admin_->GetStats(Context(kToken).get(), {}, &stats).ok());
  std::map<std::string, uint64_t> by_strategy;
  for (const pb::SeriesStats& series : stats.strategies()) {
    by_strategy[series.strategy()] = series.decisions();
  }
  EXPECT_EQ(by_strategy["a"], 3u);
  EXPECT_EQ(by_strategy["c"], 5u);
  EXPECT_EQ(by_strategy["b"], 2u);
  EXPECT_EQ(stats.errors(), 0u);
  const std::string text = server_->RenderMetrics();
  EXPECT_THAT(text, HasSubstr("ss2d_decisions_total{match=\"m1\",team=\"T\",strategy=\"c\"} 5"));
}

}  // namespace
}  // namespace ss2d::serving
