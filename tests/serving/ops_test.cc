// Operations equipment of the brain, in-process on 127.0.0.1 (port 0) with
// real clients: the admin service's token check, GetStats/ListSessions after
// real decisions, the strategy calls without a store, the Prometheus endpoint scraped with a
// raw socket, gRPC health checking and reflection (spoken with generic
// stubs, since their client code is not installed), the decision trace and
// the new DecisionTimings fields.
//
// Stats are checked after the player's stream has ended: the server
// finishes a stream only after its last write is done and recorded, so no
// test waits for a clock.
#include <arpa/inet.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/synchronization/notification.h"
#include "google/protobuf/unknown_field_set.h"
#include "grpcpp/generic/generic_stub.h"
#include "grpcpp/grpcpp.h"
#include "service/serving/server.h"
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
using ::ss2d::serving::testing::MakeHello;
using ::testing::HasSubstr;

constexpr char kToken[] = "s3cret-token";

std::chrono::system_clock::time_point Deadline() {
  return std::chrono::system_clock::now() + std::chrono::seconds(30);
}

// A strategy that reports a search: nodes = 40 + cycle, depth 3, search
// time 100 + cycle us.
class SearchingStrategy final : public Strategy {
 public:
  std::string name() const override { return "searching"; }
  PlayerCommands Decide(const WorldState& world, const MatchParams& /*params*/,
                        const DecisionBudget& /*budget*/, DecisionStats* stats) override {
    stats->nodes_expanded = 40 + world.cycle;
    stats->depth_reached = 3;
    stats->search_us = 100 + world.cycle;
    PlayerCommands commands;
    commands.body = TurnCmd{10.0};
    return commands;
  }
};

// One player: Hello, `decisions` requests, then a clean close. Returns the
// decisions it got.
std::vector<pb::Decision> Play(const std::shared_ptr<grpc::Channel>& channel,
                               const pb::Hello& hello, int decisions) {
  std::unique_ptr<pb::PlayerSession::Stub> stub = pb::PlayerSession::NewStub(channel);
  grpc::ClientContext context;
  context.set_deadline(Deadline());
  auto stream = stub->Play(&context);
  std::vector<pb::Decision> answers;
  pb::AgentMessage message;
  *message.mutable_hello() = hello;
  pb::BrainMessage reply;
  if (!stream->Write(message) || !stream->Read(&reply) || !reply.has_hello_ack()) return answers;
  for (int i = 1; i <= decisions; ++i) {
    pb::DecisionRequest* request = message.mutable_decision();
    request->Clear();
    request->set_sequence(static_cast<uint64_t>(i));
    request->set_cycle(i);
    request->set_trigger(pb::DECISION_TRIGGER_THINK);
    request->set_deadline_ms(80);
    request->add_messages()->mutable_think();
    if (!stream->Write(message) || !stream->Read(&reply) || !reply.has_decision()) break;
    answers.push_back(reply.decision());
  }
  stream->WritesDone();
  while (stream->Read(&reply)) {
  }
  EXPECT_TRUE(stream->Finish().ok());
  return answers;
}

class OpsTest : public ::testing::Test {
 protected:
  void Start(ServerOptions options) {
    server_.reset();
    options.listen_address = "127.0.0.1:0";
    options.workers = 2;
    SessionFactories factories = FakeFactories(&counters_);
    factories.strategy =
        [this](const pb::Hello& hello) -> absl::StatusOr<std::unique_ptr<Strategy>> {
      if (hello.strategy() == "searching") return std::make_unique<SearchingStrategy>();
      return std::make_unique<testing::FakeStrategy>(&counters_);
    };
    absl::StatusOr<std::unique_ptr<BrainServer>> server =
        BrainServer::Start(std::move(options), std::move(factories));
    ASSERT_TRUE(server.ok()) << server.status();
    server_ = *std::move(server);
    channel_ = grpc::CreateChannel(server_->address(), grpc::InsecureChannelCredentials());
    admin_ = pb::BrainAdmin::NewStub(channel_);
  }

  ServerOptions WithToken() {
    ServerOptions options;
    options.admin.token = kToken;
    return options;
  }

  // A context with `token` as the bearer token ("" = no metadata).
  static std::unique_ptr<grpc::ClientContext> Context(const std::string& token) {
    auto context = std::make_unique<grpc::ClientContext>();
    context->set_deadline(Deadline());
    if (!token.empty()) context->AddMetadata("authorization", absl::StrCat("Bearer ", token));
    return context;
  }

  pb::GetStatsResponse Stats(bool sessions = false) {
    pb::GetStatsRequest request;
    request.set_include_sessions(sessions);
    request.set_include_buckets(true);
    pb::GetStatsResponse response;
    const grpc::Status status = admin_->GetStats(Context(kToken).get(), request, &response);
    EXPECT_TRUE(status.ok()) << status.error_message();
    return response;
  }

  static const pb::StageStats* FindStage(const pb::SeriesStats& series, const std::string& name) {
    for (const pb::StageStats& stage : series.stages()) {
      if (stage.stage() == name) return &stage;
    }
    return nullptr;
  }

  FakeCounters counters_;
  std::unique_ptr<BrainServer> server_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<pb::BrainAdmin::Stub> admin_;
};

TEST_F(OpsTest, AdminRefusesMissingAndWrongTokens) {
  Start(WithToken());
  pb::GetStatsResponse response;
  grpc::Status status = admin_->GetStats(Context("").get(), {}, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_THAT(status.error_message(), HasSubstr("Bearer"));
  status = admin_->GetStats(Context("not-the-token").get(), {}, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAUTHENTICATED);
  pb::ListSessionsResponse sessions;
  status = admin_->ListSessions(Context(std::string(kToken) + "x").get(), {}, &sessions);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAUTHENTICATED);
  // Wrong scheme.
  auto basic = Context("");
  basic->AddMetadata("authorization", absl::StrCat("Basic ", kToken));
  status = admin_->GetStats(basic.get(), {}, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_TRUE(admin_->GetStats(Context(kToken).get(), {}, &response).ok());
}

TEST_F(OpsTest, AdminWithoutConfiguredTokenIsDisabled) {
  Start(ServerOptions{});
  pb::GetStatsResponse response;
  const grpc::Status status = admin_->GetStats(Context(kToken).get(), {}, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_THAT(status.error_message(), HasSubstr("--admin_token"));
}

TEST_F(OpsTest, StrategyCallsNeedAStrategyStore) {
  // FakeFactories have a strategy factory but no StrategyStore.
  Start(WithToken());
  pb::ListStrategiesResponse list;
  grpc::Status status = admin_->ListStrategies(Context(kToken).get(), {}, &list);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_THAT(status.error_message(), HasSubstr("strategy store"));
  pb::GetActiveStrategyResponse active;
  EXPECT_EQ(admin_->GetActiveStrategy(Context(kToken).get(), {}, &active).error_code(),
            grpc::StatusCode::FAILED_PRECONDITION);
  pb::SetStrategyResponse set;
  EXPECT_EQ(admin_->SetStrategy(Context(kToken).get(), {}, &set).error_code(),
            grpc::StatusCode::FAILED_PRECONDITION);
  pb::ReloadStrategiesResponse reload;
  EXPECT_EQ(admin_->ReloadStrategies(Context(kToken).get(), {}, &reload).error_code(),
            grpc::StatusCode::FAILED_PRECONDITION);
  // The token check comes first.
  EXPECT_EQ(admin_->SetStrategy(Context("").get(), {}, &set).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
}

TEST_F(OpsTest, DecisionTimingsCarryStagesAndSearchCounts) {
  Start(WithToken());
  pb::Hello hello = MakeHello("m1", "A", 7);
  hello.set_strategy("searching");
  const std::vector<pb::Decision> decisions = Play(channel_, hello, 3);
  ASSERT_EQ(decisions.size(), 3u);
  for (const pb::Decision& d : decisions) {
    const pb::DecisionTimings& t = d.timings();
    EXPECT_EQ(t.nodes_expanded(), 40 + d.cycle());
    EXPECT_EQ(t.depth_reached(), 3);
    EXPECT_EQ(t.search_us(), 100 + d.cycle());
    EXPECT_GE(t.validate_us(), 0);
    EXPECT_GE(t.reply_us(), 0);
    EXPECT_GE(t.total_us(), t.queued_us() + t.world_update_us() + t.decide_us() + t.reply_us());
  }
}

TEST_F(OpsTest, GetStatsReflectsDecisions) {
  Start(WithToken());
  pb::Hello a7 = MakeHello("m1", "A", 7);
  a7.set_strategy("searching");
  pb::Hello a8 = MakeHello("m1", "A", 8);
  a8.set_strategy("searching");
  const pb::Hello b1 = MakeHello("m1", "B", 1, pb::SIDE_RIGHT);
  ASSERT_EQ(Play(channel_, a7, 3).size(), 3u);
  ASSERT_EQ(Play(channel_, a8, 2).size(), 2u);
  ASSERT_EQ(Play(channel_, b1, 4).size(), 4u);

  const pb::GetStatsResponse stats = Stats(/*sessions=*/true);
  EXPECT_EQ(stats.decisions(), 9u);
  EXPECT_EQ(stats.sessions_alive(), 3u);
  EXPECT_EQ(stats.errors(), 0u);
  EXPECT_EQ(stats.bucket_upper_bounds_size(), kFiniteBuckets);
  EXPECT_EQ(stats.overall().decisions(), 9u);
  const pb::StageStats* total = FindStage(stats.overall(), "total");
  ASSERT_NE(total, nullptr);
  EXPECT_EQ(total->count(), 9u);
  EXPECT_LE(total->p50(), total->p99());
  EXPECT_LE(total->p99(), total->max());
  EXPECT_EQ(total->bucket_counts_size(), kBuckets);
  for (const char* stage : {"validate", "queued", "world_update", "decide", "reply", "send_wait",
                            "write", "nodes", "depth", "search"}) {
    ASSERT_NE(FindStage(stats.overall(), stage), nullptr) << stage;
    EXPECT_EQ(FindStage(stats.overall(), stage)->count(), 9u) << stage;
  }

  ASSERT_EQ(stats.teams_size(), 2);
  EXPECT_EQ(stats.teams(0).team(), "A");
  EXPECT_EQ(stats.teams(0).match_id(), "m1");
  EXPECT_EQ(stats.teams(0).decisions(), 5u);
  EXPECT_EQ(stats.teams(1).team(), "B");
  EXPECT_EQ(stats.teams(1).decisions(), 4u);

  ASSERT_EQ(stats.strategies_size(), 2);
  EXPECT_EQ(stats.strategies(0).strategy(), "fake");
  EXPECT_EQ(stats.strategies(0).decisions(), 4u);
  EXPECT_EQ(stats.strategies(1).strategy(), "searching");
  EXPECT_EQ(stats.strategies(1).decisions(), 5u);
  const pb::StageStats* nodes = FindStage(stats.strategies(1), "nodes");
  ASSERT_NE(nodes, nullptr);
  // Cycles 1..3 and 1..2: 41+42+43+41+42.
  EXPECT_EQ(nodes->sum(), 209.0);
  EXPECT_EQ(nodes->max(), 43.0);

  ASSERT_EQ(stats.sessions_size(), 3);
  EXPECT_EQ(stats.sessions(0).team(), "A");
  EXPECT_EQ(stats.sessions(0).unum(), 7);
  EXPECT_EQ(stats.sessions(0).decisions(), 3u);
  EXPECT_EQ(stats.sessions(2).team(), "B");
  EXPECT_EQ(stats.sessions(2).decisions(), 4u);

  pb::ListSessionsResponse list;
  ASSERT_TRUE(admin_->ListSessions(Context(kToken).get(), {}, &list).ok());
  ASSERT_EQ(list.sessions_size(), 3);
  EXPECT_EQ(list.sessions(0).unum(), 7);
  EXPECT_EQ(list.sessions(0).strategy(), "searching");
  EXPECT_EQ(list.sessions(0).decisions(), 3u);
  EXPECT_FALSE(list.sessions(0).attached());
  EXPECT_TRUE(list.sessions(0).use_fullstate());
  EXPECT_EQ(list.sessions(2).strategy(), "fake");
}

TEST_F(OpsTest, StreamErrorsAreCountedByCode) {
  Start(WithToken());
  {
    std::unique_ptr<pb::PlayerSession::Stub> stub = pb::PlayerSession::NewStub(channel_);
    grpc::ClientContext context;
    context.set_deadline(Deadline());
    auto stream = stub->Play(&context);
    pb::AgentMessage message;
    message.mutable_decision()->set_sequence(1);  // a decision before any hello
    stream->Write(message);
    stream->WritesDone();
    pb::BrainMessage ignored;
    while (stream->Read(&ignored)) {
    }
    EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  }
  const pb::GetStatsResponse stats = Stats();
  EXPECT_EQ(stats.errors(), 1u);
  EXPECT_EQ(stats.errors_by_code().at("INVALID_ARGUMENT"), 1u);
}

// GET `path` over a plain socket; the whole answer (headers and body).
std::string HttpGet(int port, const std::string& request_line) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return "";
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &address.sin_addr);
  std::string answer;
  if (connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0) {
    const std::string request =
        absl::StrCat(request_line, "\r\nHost: 127.0.0.1\r\nUser-Agent: ops_test\r\n\r\n");
    if (send(fd, request.data(), request.size(), MSG_NOSIGNAL) ==
        static_cast<ssize_t>(request.size())) {
      char buffer[4096];
      ssize_t n = 0;
      while ((n = recv(fd, buffer, sizeof(buffer), 0)) > 0) {
        answer.append(buffer, static_cast<size_t>(n));
      }
    }
  }
  close(fd);
  return answer;
}

TEST_F(OpsTest, MetricsEndpointServesStageHistograms) {
  ServerOptions options = WithToken();
  options.metrics_listen = "127.0.0.1:0";
  Start(options);
  ASSERT_GT(server_->metrics_port(), 0);
  pb::Hello hello = MakeHello("m1", "A", 7);
  hello.set_strategy("searching");
  ASSERT_EQ(Play(channel_, hello, 3).size(), 3u);

  const std::string answer = HttpGet(server_->metrics_port(), "GET /metrics HTTP/1.1");
  ASSERT_THAT(answer, HasSubstr("HTTP/1.1 200 OK\r\n"));
  EXPECT_THAT(answer, HasSubstr("Content-Type: text/plain; version=0.0.4"));
  const std::string body = answer.substr(answer.find("\r\n\r\n") + 4);
  EXPECT_THAT(answer, HasSubstr(absl::StrCat("Content-Length: ", body.size(), "\r\n")));
  EXPECT_THAT(body, HasSubstr("# TYPE ss2d_decision_stage_seconds histogram\n"));
  const std::string labels = "match=\"m1\",team=\"A\",strategy=\"searching\"";
  for (const char* stage :
       {"validate", "queued", "world_update", "decide", "reply", "send_wait", "write", "total"}) {
    const std::string series = absl::StrCat(labels, ",stage=\"", stage, "\"");
    EXPECT_THAT(body, HasSubstr(absl::StrCat("ss2d_decision_stage_seconds_bucket{", series,
                                             ",le=\"+Inf\"} 3\n")))
        << stage;
    EXPECT_THAT(body,
                HasSubstr(absl::StrCat("ss2d_decision_stage_seconds_count{", series, "} 3\n")));
    EXPECT_THAT(body, HasSubstr(absl::StrCat("ss2d_decision_stage_seconds_sum{", series, "} ")));
  }
  // 41, 42, 43 nodes: all in the bucket up to 50.
  EXPECT_THAT(body,
              HasSubstr(absl::StrCat("ss2d_decision_nodes_bucket{", labels, ",le=\"20\"} 0\n")));
  EXPECT_THAT(body,
              HasSubstr(absl::StrCat("ss2d_decision_nodes_bucket{", labels, ",le=\"50\"} 3\n")));
  EXPECT_THAT(body, HasSubstr(absl::StrCat("ss2d_decisions_total{", labels, "} 3\n")));
  EXPECT_THAT(body, HasSubstr("ss2d_sessions 1\n"));

  // Buckets are cumulative and end at the count.
  uint64_t previous = 0;
  int buckets = 0;
  for (absl::string_view line : absl::StrSplit(body, '\n')) {
    const std::string prefix =
        absl::StrCat("ss2d_decision_stage_seconds_bucket{", labels, ",stage=\"decide\",le=");
    if (!absl::StartsWith(line, prefix)) continue;
    uint64_t value = 0;
    ASSERT_TRUE(absl::SimpleAtoi(line.substr(line.rfind(' ') + 1), &value)) << line;
    EXPECT_GE(value, previous) << line;
    previous = value;
    ++buckets;
  }
  EXPECT_EQ(buckets, kBuckets);
  EXPECT_EQ(previous, 3u);

  EXPECT_THAT(HttpGet(server_->metrics_port(), "GET /nothing HTTP/1.1"),
              HasSubstr("HTTP/1.1 404 Not Found"));
  EXPECT_THAT(HttpGet(server_->metrics_port(), "POST /metrics HTTP/1.1"),
              HasSubstr("HTTP/1.1 405"));
  EXPECT_THAT(HttpGet(server_->metrics_port(), "nonsense"), HasSubstr("HTTP/1.1 400"));
}

std::string Flatten(const grpc::ByteBuffer& buffer) {
  std::vector<grpc::Slice> slices;
  std::string out;
  if (!buffer.Dump(&slices).ok()) return out;
  for (const grpc::Slice& slice : slices) {
    out.append(reinterpret_cast<const char*>(slice.begin()), slice.size());
  }
  return out;
}

grpc::ByteBuffer Buffer(const std::string& bytes) {
  grpc::Slice slice(bytes);
  return grpc::ByteBuffer(&slice, 1);
}

// grpc.health.v1.Health/Check for `service`; the ServingStatus number, or
// nullopt when the call failed.
std::optional<uint64_t> HealthCheck(const std::shared_ptr<grpc::Channel>& channel,
                                    const std::string& service, grpc::Status* status) {
  grpc::GenericStub stub(channel);
  grpc::ClientContext context;
  context.set_deadline(Deadline());
  // HealthCheckRequest { string service = 1; }
  std::string request;
  if (!service.empty()) {
    request = absl::StrCat(std::string(1, '\x0a'),
                           std::string(1, static_cast<char>(service.size())), service);
  }
  const grpc::ByteBuffer request_buffer = Buffer(request);
  grpc::ByteBuffer response;
  absl::Notification done;
  stub.UnaryCall(&context, "/grpc.health.v1.Health/Check", grpc::StubOptions(), &request_buffer,
                 &response, [&](grpc::Status s) {
                   *status = std::move(s);
                   done.Notify();
                 });
  done.WaitForNotification();
  if (!status->ok()) return std::nullopt;
  google::protobuf::UnknownFieldSet fields;
  if (!fields.ParseFromString(Flatten(response))) return std::nullopt;
  // HealthCheckResponse { ServingStatus status = 1; } (0 = UNKNOWN, omitted)
  for (int i = 0; i < fields.field_count(); ++i) {
    if (fields.field(i).number() == 1) return fields.field(i).varint();
  }
  return 0;
}

TEST_F(OpsTest, HealthCheckSaysServing) {
  Start(WithToken());
  constexpr uint64_t kServing = 1;
  grpc::Status status;
  EXPECT_EQ(HealthCheck(channel_, "", &status), kServing) << status.error_message();
  EXPECT_EQ(HealthCheck(channel_, "ss2d.brain.v1.PlayerSession", &status), kServing)
      << status.error_message();
  EXPECT_EQ(HealthCheck(channel_, "no.such.Service", &status), std::nullopt);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
}

// The services the reflection service lists (ServerReflectionInfo with
// list_services), through a generic bidi call.
std::vector<std::string> ReflectedServices(const std::shared_ptr<grpc::Channel>& channel) {
  std::vector<std::string> names;
  grpc::GenericStub stub(channel);
  grpc::ClientContext context;
  context.set_deadline(Deadline());
  grpc::CompletionQueue cq;
  auto call = stub.PrepareCall(
      &context, "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo", &cq);
  void* tag = nullptr;
  bool ok = false;
  auto step = [&](intptr_t expected) {
    return cq.Next(&tag, &ok) && ok && reinterpret_cast<intptr_t>(tag) == expected;
  };
  call->StartCall(reinterpret_cast<void*>(1));
  if (!step(1)) return names;
  // ServerReflectionRequest { string list_services = 7; }
  const grpc::ByteBuffer request = Buffer(std::string("\x3a\x01*", 3));
  call->Write(request, reinterpret_cast<void*>(2));
  if (!step(2)) return names;
  grpc::ByteBuffer response;
  call->Read(&response, reinterpret_cast<void*>(3));
  if (!step(3)) return names;
  call->WritesDone(reinterpret_cast<void*>(4));
  step(4);
  grpc::Status status;
  call->Finish(&status, reinterpret_cast<void*>(5));
  step(5);

  // ServerReflectionResponse { ListServiceResponse list_services_response = 6; }
  // ListServiceResponse { repeated ServiceResponse service = 1; }
  // ServiceResponse { string name = 1; }
  google::protobuf::UnknownFieldSet top;
  if (!top.ParseFromString(Flatten(response))) return names;
  for (int i = 0; i < top.field_count(); ++i) {
    if (top.field(i).number() != 6) continue;
    google::protobuf::UnknownFieldSet list;
    if (!list.ParseFromString(top.field(i).length_delimited())) continue;
    for (int j = 0; j < list.field_count(); ++j) {
      google::protobuf::UnknownFieldSet service;
      if (!service.ParseFromString(list.field(j).length_delimited())) continue;
      for (int k = 0; k < service.field_count(); ++k) {
        if (service.field(k).number() == 1) names.push_back(service.field(k).length_delimited());
      }
    }
  }
  cq.Shutdown();
  while (cq.Next(&tag, &ok)) {
  }
  return names;
}

TEST_F(OpsTest, ReflectionListsTheServices) {
  Start(WithToken());
  EXPECT_THAT(ReflectedServices(channel_),
              ::testing::IsSupersetOf({"ss2d.brain.v1.PlayerSession", "ss2d.brain.v1.BrainAdmin",
                                       "grpc.health.v1.Health"}));
}

TEST_F(OpsTest, DecisionTraceHasOneLinePerDecision) {
  const std::string path =
      absl::StrCat(::testing::TempDir(), "/ops_test_trace_", getpid(), ".jsonl");
  ServerOptions options = WithToken();
  options.decision_trace_file = path;
  Start(options);
  pb::Hello hello = MakeHello("m\"1", "A", 7);
  hello.set_strategy("searching");
  ASSERT_EQ(Play(channel_, hello, 4).size(), 4u);
  server_.reset();  // closes the trace

  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_THAT(lines[0], HasSubstr("\"match\":\"m\\\"1\",\"team\":\"A\",\"unum\":7"));
  EXPECT_THAT(lines[0], HasSubstr("\"strategy\":\"searching\",\"cycle\":1,\"seq\":1"));
  EXPECT_THAT(lines[3], HasSubstr("\"cycle\":4,\"seq\":4"));
  EXPECT_THAT(lines[3], HasSubstr("\"nodes\":44,\"depth\":3,\"search_us\":104}"));
  for (const char* field :
       {"\"t\":", "\"session\":", "\"validate_us\":", "\"queued_us\":", "\"world_update_us\":",
        "\"decide_us\":", "\"reply_us\":", "\"send_wait_us\":", "\"write_us\":", "\"total_us\":"}) {
    EXPECT_THAT(lines[1], HasSubstr(field));
  }
  std::remove(path.c_str());
}

std::string ReadTestFile(const std::string& name) {
  std::ifstream in(std::string(SS2D_OPS_TESTDATA_DIR) + "/" + name);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_F(OpsTest, TlsServesAdminAndPlayersAndRefusesPlaintext) {
  ServerOptions options = WithToken();
  options.tls_cert_file = std::string(SS2D_OPS_TESTDATA_DIR) + "/tls_cert.pem";
  options.tls_key_file = std::string(SS2D_OPS_TESTDATA_DIR) + "/tls_key.pem";
  Start(options);
  grpc::SslCredentialsOptions ssl;
  ssl.pem_root_certs = ReadTestFile("tls_cert.pem");
  ASSERT_FALSE(ssl.pem_root_certs.empty());
  grpc::ChannelArguments args;
  args.SetSslTargetNameOverride("localhost");
  std::shared_ptr<grpc::Channel> secure =
      grpc::CreateCustomChannel(server_->address(), grpc::SslCredentials(ssl), args);
  ASSERT_EQ(Play(secure, MakeHello("m1", "A", 7), 2).size(), 2u);
  pb::GetStatsResponse stats;
  std::unique_ptr<pb::BrainAdmin::Stub> admin = pb::BrainAdmin::NewStub(secure);
  ASSERT_TRUE(admin->GetStats(Context(kToken).get(), {}, &stats).ok());
  EXPECT_EQ(stats.decisions(), 2u);
  // The plaintext channel of the fixture cannot talk to a TLS port.
  EXPECT_FALSE(admin_->GetStats(Context(kToken).get(), {}, &stats).ok());
}

TEST_F(OpsTest, BadTlsOptionsAreRefused) {
  ServerOptions options;
  options.listen_address = "127.0.0.1:0";
  options.tls_cert_file = "/nonexistent/cert.pem";
  EXPECT_EQ(BrainServer::Start(options, FakeFactories(&counters_)).status().code(),
            absl::StatusCode::kInvalidArgument);
  options.tls_key_file = "/nonexistent/key.pem";
  EXPECT_EQ(BrainServer::Start(options, FakeFactories(&counters_)).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ss2d::serving
