// ss2d-admin: the command line for a running brain's BrainAdmin service
// (proto/ss2d/brain/v1/admin.proto), plus two local commands on strategy
// files.
//
//   ss2d-admin [--brain HOST:PORT] [--token T] [--tls_ca PEM] COMMAND ...
//     stats [--sessions]          decisions and latency percentiles
//     sessions                    the player sessions
//     strategies [--spec]         strategies (with --spec their files' text)
//                                 and the team / session assignments
//     active --match M --team T   a team's assignment and what its sessions play
//     active --session S          what one session plays
//     set --match M --team T NAME      assign NAME to a team ("*" = every
//     set --session S NAME             match); or to one session; NAME "-"
//                                      clears the assignment
//     reload                      re-read --strategy_dir now
//   local, no brain:
//     dump NAME                   a compiled-in strategy as a complete file
//     check FILE...               parse and validate strategy files
//
// The token comes from --token or SS2D_ADMIN_TOKEN. Exit codes: 0 done,
// 1 other error, 2 usage, 3 refused (UNAUTHENTICATED / PERMISSION_DENIED),
// 4 bad request (NOT_FOUND, INVALID_ARGUMENT, FAILED_PRECONDITION; a file
// rejected by check or reload), 5 brain unreachable (UNAVAILABLE,
// DEADLINE_EXCEEDED).
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/time.h"
#include "grpcpp/grpcpp.h"
#include "service/strategy/strategy_definition.h"
#include "service/strategy/strategy_spec.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Woverloaded-virtual"
#include "ss2d/brain/v1/admin.grpc.pb.h"
#pragma GCC diagnostic pop

ABSL_FLAG(std::string, brain, "127.0.0.1:50051", "the brain's gRPC address, HOST:PORT");
ABSL_FLAG(std::string, token, "", "admin token; empty: the SS2D_ADMIN_TOKEN environment variable");
ABSL_FLAG(std::string, tls_ca, "",
          "PEM file of the CA that signed the brain's certificate: connect with TLS");
ABSL_FLAG(std::string, tls_server_name, "", "with --tls_ca: expected name in the certificate");
ABSL_FLAG(absl::Duration, timeout, absl::Seconds(5), "deadline of each call");
ABSL_FLAG(std::string, match, "", "match id (set/active for a team; \"*\" = every match)");
ABSL_FLAG(std::string, team, "", "team name (set/active)");
ABSL_FLAG(std::string, session, "", "session id (set/active for one session; see `sessions`)");
ABSL_FLAG(bool, sessions, false, "stats: also one line per session");
ABSL_FLAG(bool, spec, false, "strategies: also print each strategy's file text");

namespace {

namespace pb = ::ss2d::brain::v1;

enum Exit { kOk = 0, kError = 1, kUsage = 2, kRefused = 3, kBadRequest = 4, kUnreachable = 5 };

int Usage(const std::string& why) {
  std::fprintf(stderr,
               "ss2d-admin: %s\n"
               "usage: ss2d-admin [--brain HOST:PORT] [--token T] [--tls_ca PEM] COMMAND\n"
               "  stats [--sessions] | sessions | strategies [--spec] | reload\n"
               "  active (--match M --team T | --session S)\n"
               "  set (--match M --team T | --session S) NAME    (NAME \"-\" clears)\n"
               "  dump NAME | check FILE...                       (local)\n"
               "see ss2d-admin --help and docs/OPERATIONS.md\n",
               why.c_str());
  return kUsage;
}

int ExitFor(const grpc::Status& status) {
  switch (status.error_code()) {
    case grpc::StatusCode::OK:
      return kOk;
    case grpc::StatusCode::UNAUTHENTICATED:
    case grpc::StatusCode::PERMISSION_DENIED:
      return kRefused;
    case grpc::StatusCode::NOT_FOUND:
    case grpc::StatusCode::INVALID_ARGUMENT:
    case grpc::StatusCode::FAILED_PRECONDITION:
      return kBadRequest;
    case grpc::StatusCode::UNAVAILABLE:
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      return kUnreachable;
    default:
      return kError;
  }
}

const char* CodeName(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::UNAUTHENTICATED:
      return "UNAUTHENTICATED";
    case grpc::StatusCode::PERMISSION_DENIED:
      return "PERMISSION_DENIED";
    case grpc::StatusCode::NOT_FOUND:
      return "NOT_FOUND";
    case grpc::StatusCode::INVALID_ARGUMENT:
      return "INVALID_ARGUMENT";
    case grpc::StatusCode::FAILED_PRECONDITION:
      return "FAILED_PRECONDITION";
    case grpc::StatusCode::UNAVAILABLE:
      return "UNAVAILABLE";
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      return "DEADLINE_EXCEEDED";
    case grpc::StatusCode::UNIMPLEMENTED:
      return "UNIMPLEMENTED";
    default:
      return "ERROR";
  }
}

int Failed(const std::string& call, const grpc::Status& status) {
  std::string hint;
  if (status.error_code() == grpc::StatusCode::UNAVAILABLE ||
      status.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED) {
    hint = absl::StrCat(" (is a brain listening on ", absl::GetFlag(FLAGS_brain),
                        "? TLS brains need --tls_ca)");
  } else if (status.error_code() == grpc::StatusCode::UNAUTHENTICATED) {
    hint = " (pass --token or set SS2D_ADMIN_TOKEN)";
  }
  std::fprintf(stderr, "ss2d-admin: %s: %s: %s%s\n", call.c_str(), CodeName(status.error_code()),
               status.error_message().c_str(), hint.c_str());
  return ExitFor(status);
}

absl::StatusOr<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read ", path));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class Client {
 public:
  static absl::StatusOr<Client> Connect() {
    std::shared_ptr<grpc::ChannelCredentials> credentials = grpc::InsecureChannelCredentials();
    grpc::ChannelArguments args;
    const std::string ca = absl::GetFlag(FLAGS_tls_ca);
    if (!ca.empty()) {
      absl::StatusOr<std::string> pem = ReadFile(ca);
      if (!pem.ok()) return pem.status();
      grpc::SslCredentialsOptions ssl;
      ssl.pem_root_certs = *pem;
      credentials = grpc::SslCredentials(ssl);
      const std::string name = absl::GetFlag(FLAGS_tls_server_name);
      if (!name.empty()) args.SetSslTargetNameOverride(name);
    }
    std::string token = absl::GetFlag(FLAGS_token);
    if (token.empty()) {
      const char* env = std::getenv("SS2D_ADMIN_TOKEN");
      if (env != nullptr) token = env;
    }
    Client client;
    client.token_ = token;
    client.stub_ = pb::BrainAdmin::NewStub(
        grpc::CreateCustomChannel(absl::GetFlag(FLAGS_brain), credentials, args));
    return client;
  }

  std::unique_ptr<grpc::ClientContext> Context() const {
    auto context = std::make_unique<grpc::ClientContext>();
    context->set_deadline(std::chrono::system_clock::now() +
                          absl::ToChronoMilliseconds(absl::GetFlag(FLAGS_timeout)));
    if (!token_.empty()) context->AddMetadata("authorization", absl::StrCat("Bearer ", token_));
    return context;
  }
  pb::BrainAdmin::Stub& stub() { return *stub_; }

 private:
  std::string token_;
  std::unique_ptr<pb::BrainAdmin::Stub> stub_;
};

const pb::StageStats* Stage(const pb::SeriesStats& series, const std::string& name) {
  for (const pb::StageStats& stage : series.stages()) {
    if (stage.stage() == name) return &stage;
  }
  return nullptr;
}

void PrintSeriesLine(const std::string& label, const pb::SeriesStats& series) {
  const pb::StageStats* total = Stage(series, "total");
  const pb::StageStats* decide = Stage(series, "decide");
  std::printf("%-40s %9llu %6llu", label.c_str(),
              static_cast<unsigned long long>(series.decisions()),
              static_cast<unsigned long long>(series.errors()));
  for (const pb::StageStats* s : {total, decide}) {
    if (s == nullptr) {
      std::printf(" %8s %8s %8s", "-", "-", "-");
    } else {
      std::printf(" %8.0f %8.0f %8.0f", s->p50(), s->p99(), s->max());
    }
  }
  std::printf("\n");
}

int Stats(Client& client) {
  pb::GetStatsRequest request;
  request.set_include_sessions(absl::GetFlag(FLAGS_sessions));
  pb::GetStatsResponse response;
  const grpc::Status status = client.stub().GetStats(client.Context().get(), request, &response);
  if (!status.ok()) return Failed("GetStats", status);
  std::printf("uptime %.1f s, %llu decisions, %llu stream errors, %llu sessions, %llu streams\n",
              static_cast<double>(response.uptime_ms()) / 1000.0,
              static_cast<unsigned long long>(response.decisions()),
              static_cast<unsigned long long>(response.errors()),
              static_cast<unsigned long long>(response.sessions_alive()),
              static_cast<unsigned long long>(response.open_streams()));
  std::printf("%-40s %9s %6s %8s %8s %8s %8s %8s %8s\n", "series (us)", "decisions", "errors",
              "tot p50", "tot p99", "tot max", "dec p50", "dec p99", "dec max");
  PrintSeriesLine("overall", response.overall());
  for (const pb::SeriesStats& s : response.teams()) {
    PrintSeriesLine(absl::StrCat("team ", s.match_id(), "/", s.team()), s);
  }
  for (const pb::SeriesStats& s : response.strategies()) {
    PrintSeriesLine(absl::StrCat("strategy ", s.strategy()), s);
  }
  for (const pb::SeriesStats& s : response.sessions()) {
    PrintSeriesLine(absl::StrCat("session ", s.session_id(), " (", s.strategy(), ")"), s);
  }
  if (response.team_states_size() > 0) {
    std::printf("%-40s %8s %9s %8s %8s %8s %8s %9s\n", "team state", "sessions", "decisions",
                "cycles", "mark cmp", "mark use", "mark wait", "mark pub");
  }
  for (const pb::TeamStateStats& t : response.team_states()) {
    std::printf("%-40s %8u %9llu %8llu %8llu %8llu %8llu %9llu\n",
                absl::StrCat("team ", t.match_id(), "/", t.team()).c_str(), t.sessions(),
                static_cast<unsigned long long>(t.decisions()),
                static_cast<unsigned long long>(t.cycles()),
                static_cast<unsigned long long>(t.marking_computed()),
                static_cast<unsigned long long>(t.marking_reused()),
                static_cast<unsigned long long>(t.marking_waited()),
                static_cast<unsigned long long>(t.marking_published()));
  }
  return kOk;
}

int Sessions(Client& client) {
  pb::ListSessionsResponse response;
  const grpc::Status status = client.stub().ListSessions(client.Context().get(), {}, &response);
  if (!status.ok()) return Failed("ListSessions", status);
  std::printf("%-22s %-24s %-14s %4s %-16s %8s %9s\n", "session", "match", "team", "unum",
              "strategy", "attached", "decisions");
  for (const pb::SessionInfo& s : response.sessions()) {
    std::printf("%-22s %-24s %-14s %4d %-16s %8s %9llu\n", s.session_id().c_str(),
                s.match_id().c_str(), s.team().c_str(), s.unum(), s.strategy().c_str(),
                s.attached() ? "yes" : "no", static_cast<unsigned long long>(s.decisions()));
  }
  return kOk;
}

int Strategies(Client& client) {
  pb::ListStrategiesResponse response;
  const grpc::Status status = client.stub().ListStrategies(client.Context().get(), {}, &response);
  if (!status.ok()) return Failed("ListStrategies", status);
  std::printf("%-20s %-9s %-40s %s\n", "strategy", "planner", "source", "description");
  for (const pb::StrategyInfo& s : response.strategies()) {
    std::printf("%-20s %-9s %-40s %s%s\n", s.name().c_str(), s.planner().c_str(),
                s.source().c_str(), s.description().c_str(),
                s.name() == response.default_strategy() ? " (default)" : "");
    if (absl::GetFlag(FLAGS_spec) && !s.spec_text().empty()) {
      std::printf("--- %s\n%s---\n", s.source().c_str(), s.spec_text().c_str());
    }
  }
  if (response.assignments_size() > 0) std::printf("\nassignments:\n");
  for (const pb::StrategyAssignment& a : response.assignments()) {
    if (!a.session_id().empty()) {
      std::printf("  session %s -> %s\n", a.session_id().c_str(), a.strategy().c_str());
    } else {
      std::printf("  match %s team %s -> %s\n", a.match_id().c_str(), a.team().c_str(),
                  a.strategy().c_str());
    }
  }
  return kOk;
}

int Active(Client& client) {
  pb::GetActiveStrategyRequest request;
  request.set_match_id(absl::GetFlag(FLAGS_match));
  request.set_team(absl::GetFlag(FLAGS_team));
  request.set_session_id(absl::GetFlag(FLAGS_session));
  if (request.session_id().empty() && request.team().empty()) {
    return Usage("active needs --match M --team T or --session S");
  }
  pb::GetActiveStrategyResponse response;
  const grpc::Status status =
      client.stub().GetActiveStrategy(client.Context().get(), request, &response);
  if (!status.ok()) return Failed("GetActiveStrategy", status);
  if (request.session_id().empty()) {
    std::printf("assignment: %s\n",
                response.strategy().empty() ? "(none)" : response.strategy().c_str());
  }
  for (const pb::SessionStrategy& s : response.sessions()) {
    std::printf("%-22s %-24s %-14s %4d %-16s via %s\n", s.session_id().c_str(),
                s.match_id().c_str(), s.team().c_str(), s.unum(), s.strategy().c_str(),
                s.via().c_str());
  }
  return kOk;
}

int Set(Client& client, const std::vector<std::string>& args) {
  if (args.size() != 1) return Usage("set needs exactly one strategy NAME (\"-\" clears)");
  pb::SetStrategyRequest request;
  request.set_match_id(absl::GetFlag(FLAGS_match));
  request.set_team(absl::GetFlag(FLAGS_team));
  request.set_session_id(absl::GetFlag(FLAGS_session));
  request.set_strategy(args[0] == "-" ? "" : args[0]);
  if (request.session_id().empty() && request.team().empty()) {
    return Usage("set needs --match M --team T or --session S");
  }
  pb::SetStrategyResponse response;
  const grpc::Status status = client.stub().SetStrategy(client.Context().get(), request, &response);
  if (!status.ok()) return Failed("SetStrategy", status);
  std::printf("%s: %s -> %s (%d session(s) switch at their next decision)\n",
              request.session_id().empty()
                  ? absl::StrCat("match ", request.match_id(), " team ", request.team()).c_str()
                  : absl::StrCat("session ", request.session_id()).c_str(),
              response.previous().empty() ? "(none)" : response.previous().c_str(),
              request.strategy().empty() ? "(none)" : request.strategy().c_str(),
              response.sessions_affected());
  return kOk;
}

void PrintFileError(const pb::StrategyFileError& e) {
  ss2d::StrategyFileError error{e.file(), e.line(), e.column(), e.field(), e.reason()};
  std::fprintf(stderr, "rejected: %s\n", error.ToString().c_str());
}

int Reload(Client& client) {
  pb::ReloadStrategiesResponse response;
  const grpc::Status status = client.stub().ReloadStrategies(client.Context().get(), {}, &response);
  if (!status.ok()) return Failed("ReloadStrategies", status);
  std::printf("%s: %d loaded, %d removed, %d rejected\n", response.strategy_dir().c_str(),
              response.loaded_size(), response.removed_size(), response.errors_size());
  for (const std::string& name : response.loaded()) std::printf("loaded: %s\n", name.c_str());
  for (const std::string& name : response.removed()) std::printf("removed: %s\n", name.c_str());
  for (const pb::StrategyFileError& e : response.errors()) PrintFileError(e);
  return response.errors_size() > 0 ? kBadRequest : kOk;
}

int Dump(const std::vector<std::string>& args) {
  if (args.size() != 1) return Usage("dump needs one compiled-in strategy NAME");
  std::shared_ptr<const ss2d::StrategyDefinition> definition = ss2d::CompiledInDefinition(args[0]);
  if (definition == nullptr) {
    std::fprintf(stderr,
                 "ss2d-admin: no compiled-in strategy '%s' (rules, chain, rules_classic, "
                 "rules_goal_side_marks, "
                 "baseline)\n",
                 args[0].c_str());
    return kBadRequest;
  }
  pb::StrategySpec spec = ss2d::SpecFromDefinition(*definition);
  spec.set_base(args[0]);
  std::printf(
      "# proto-file: proto/ss2d/brain/v1/strategy.proto\n"
      "# proto-message: ss2d.brain.v1.StrategySpec\n"
      "# Every parameter of the compiled-in \"%s\" strategy (ss2d-admin dump %s).\n%s",
      args[0].c_str(), args[0].c_str(), ss2d::SpecText(spec).c_str());
  return kOk;
}

int Check(const std::vector<std::string>& files) {
  if (files.empty()) return Usage("check needs strategy FILE arguments");
  int bad = 0;
  for (const std::string& file : files) {
    absl::StatusOr<std::string> text = ReadFile(file);
    std::vector<ss2d::StrategyFileError> errors;
    ss2d::ParsedStrategyFile parsed;
    if (!text.ok()) {
      errors.push_back({file, 0, 0, "", "cannot be read"});
    } else if (ss2d::ParseStrategyText(file, *text, &parsed, &errors)) {
      const std::string dir =
          file.find('/') == std::string::npos ? "." : file.substr(0, file.rfind('/'));
      std::shared_ptr<const ss2d::StrategyDefinition> definition =
          ss2d::DefinitionFromSpec(parsed, dir, &errors);
      if (definition != nullptr) {
        std::printf("%s: ok: strategy '%s' (planner %s)\n", file.c_str(), definition->name.c_str(),
                    definition->planner.c_str());
      }
    }
    for (const ss2d::StrategyFileError& e : errors) {
      std::fprintf(stderr, "rejected: %s\n", e.ToString().c_str());
    }
    if (!errors.empty()) ++bad;
  }
  return bad > 0 ? kBadRequest : kOk;
}

}  // namespace

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage(
      "ss2d-admin: manage a running ss2d-brain (stats, sessions, strategies, active, set, "
      "reload) and check strategy files (dump, check); see docs/OPERATIONS.md");
  std::vector<char*> positional = absl::ParseCommandLine(argc, argv);
  if (positional.size() < 2) return Usage("no command given");
  const std::string command = positional[1];
  const std::vector<std::string> args(positional.begin() + 2, positional.end());
  if (command == "dump") return Dump(args);
  if (command == "check") return Check(args);

  absl::StatusOr<Client> client = Client::Connect();
  if (!client.ok()) {
    std::fprintf(stderr, "ss2d-admin: %s\n", std::string(client.status().message()).c_str());
    return kUsage;
  }
  const bool no_args = args.empty();
  if (command == "stats" && no_args) return Stats(*client);
  if (command == "sessions" && no_args) return Sessions(*client);
  if (command == "strategies" && no_args) return Strategies(*client);
  if (command == "active" && no_args) return Active(*client);
  if (command == "reload" && no_args) return Reload(*client);
  if (command == "set") return Set(*client, args);
  if (no_args) return Usage(absl::StrCat("unknown command '", command, "'"));
  return Usage(absl::StrCat("'", command, "' takes no arguments"));
}
