#include "service/serving/admin_service.h"

#include <cstdlib>
#include <map>
#include <tuple>
#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"

namespace ss2d::serving {
namespace {

namespace pb = ::ss2d::brain::v1;

bool ConstantTimeEquals(absl::string_view a, absl::string_view b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (size_t i = 0; i < a.size(); ++i) {
    diff |= static_cast<unsigned char>(a[i] ^ (i < b.size() ? b[i] : 0));
  }
  return diff == 0;
}

void FillSeries(const StageHistograms::Snapshot& snapshot, bool buckets, pb::SeriesStats* out) {
  out->set_decisions(snapshot.decisions);
  out->set_errors(snapshot.errors);
  for (int i = 0; i < kStageCount; ++i) {
    const HistogramSnapshot& h = snapshot.stages[i];
    pb::StageStats* stage = out->add_stages();
    stage->set_stage(std::string(StageName(StageAt(i))));
    stage->set_count(h.count);
    stage->set_mean(h.Mean());
    stage->set_p50(h.Percentile(0.50));
    stage->set_p95(h.Percentile(0.95));
    stage->set_p99(h.Percentile(0.99));
    stage->set_max(static_cast<double>(h.max));
    stage->set_sum(static_cast<double>(h.sum));
    if (buckets) {
      for (const uint64_t n : h.buckets) stage->add_bucket_counts(n);
    }
  }
}

}  // namespace

std::string AdminTokenFrom(const std::string& flag_value) {
  if (!flag_value.empty()) return flag_value;
  const char* env = std::getenv("SS2D_ADMIN_TOKEN");
  return env == nullptr ? "" : env;
}

absl::Status CheckAdminToken(const std::multimap<grpc::string_ref, grpc::string_ref>& metadata,
                             const std::string& token) {
  if (token.empty()) {
    return absl::PermissionDeniedError(
        "the admin service is disabled: start ss2d-brain with --admin_token or "
        "SS2D_ADMIN_TOKEN to enable it");
  }
  const auto it = metadata.find("authorization");
  if (it == metadata.end()) {
    return absl::UnauthenticatedError("admin calls need 'authorization: Bearer <token>' metadata");
  }
  const absl::string_view value(it->second.data(), it->second.size());
  constexpr absl::string_view kBearer = "Bearer ";
  if (!absl::StartsWith(value, kBearer) ||
      !ConstantTimeEquals(value.substr(kBearer.size()), token)) {
    return absl::UnauthenticatedError("wrong admin token");
  }
  return absl::OkStatus();
}

pb::GetStatsResponse BuildStats(const pb::GetStatsRequest& request, const MetricsRegistry& metrics,
                                const SessionRegistry& registry, int64_t open_streams) {
  const MetricsRegistry::Snapshot snapshot = metrics.Take();
  const bool buckets = request.include_buckets();
  pb::GetStatsResponse response;
  response.set_uptime_ms(absl::ToInt64Milliseconds(snapshot.uptime));
  response.set_errors(snapshot.errors);
  for (const auto& [code, n] : snapshot.errors_by_code)
    (*response.mutable_errors_by_code())[code] = n;
  response.set_open_streams(static_cast<uint64_t>(std::max<int64_t>(0, open_streams)));
  for (const double bound : BucketUpperBounds()) response.add_bucket_upper_bounds(bound);

  StageHistograms::Snapshot overall;
  std::map<std::pair<std::string, std::string>, StageHistograms::Snapshot> teams;
  std::map<std::string, StageHistograms::Snapshot> strategies;
  for (const auto& [key, series] : snapshot.series) {
    overall.Merge(series);
    teams[{key.match_id, key.team}].Merge(series);
    strategies[key.strategy].Merge(series);
  }
  response.set_decisions(overall.decisions);
  FillSeries(overall, buckets, response.mutable_overall());
  for (const auto& [team, series] : teams) {
    pb::SeriesStats* out = response.add_teams();
    out->set_match_id(team.first);
    out->set_team(team.second);
    FillSeries(series, buckets, out);
  }
  for (const auto& [strategy, series] : strategies) {
    pb::SeriesStats* out = response.add_strategies();
    out->set_strategy(strategy);
    FillSeries(series, buckets, out);
  }

  for (const TeamState::Snapshot& team : registry.TeamSnapshots()) {
    pb::TeamStateStats* out = response.add_team_states();
    out->set_match_id(team.key.match_id);
    out->set_team(team.key.team_name);
    out->set_sessions(static_cast<uint32_t>(team.sessions));
    out->set_sessions_joined(team.sessions_joined);
    out->set_decisions(team.decisions);
    out->set_cycles(team.cycles);
    for (const uint64_t n : team.cycles_by_decisions) out->add_cycles_by_decisions(n);
    out->set_marking_computed(team.marking_computed);
    out->set_marking_reused(team.marking_reused);
    out->set_marking_waited(team.marking_waited);
    out->set_marking_published(team.marking_published);
  }

  std::vector<std::shared_ptr<Session>> sessions = registry.Sessions();
  response.set_sessions_alive(sessions.size());
  if (request.include_sessions()) {
    std::sort(sessions.begin(), sessions.end(), [](const auto& a, const auto& b) {
      return std::tie(a->key().match_id, a->key().team_name, a->key().unum) <
             std::tie(b->key().match_id, b->key().team_name, b->key().unum);
    });
    for (const std::shared_ptr<Session>& session : sessions) {
      pb::SeriesStats* out = response.add_sessions();
      out->set_session_id(session->id());
      out->set_match_id(session->key().match_id);
      out->set_team(session->key().team_name);
      out->set_unum(session->key().unum);
      out->set_strategy(session->strategy_name());
      FillSeries(session->metrics()->Take(), buckets, out);
    }
  }
  return response;
}

pb::ListSessionsResponse BuildSessionList(const SessionRegistry& registry) {
  std::vector<std::shared_ptr<Session>> sessions = registry.Sessions();
  std::sort(sessions.begin(), sessions.end(), [](const auto& a, const auto& b) {
    return std::tie(a->key().match_id, a->key().team_name, a->key().unum) <
           std::tie(b->key().match_id, b->key().team_name, b->key().unum);
  });
  pb::ListSessionsResponse response;
  for (const std::shared_ptr<Session>& session : sessions) {
    pb::SessionInfo* info = response.add_sessions();
    info->set_session_id(session->id());
    info->set_match_id(session->key().match_id);
    info->set_team(session->key().team_name);
    info->set_unum(session->key().unum);
    info->set_strategy(session->strategy_name());
    info->set_attached(session->attached());
    info->set_decisions(session->decisions());
    info->set_last_active_unix_ms(absl::ToUnixMillis(session->last_active()));
    info->set_use_fullstate(session->use_fullstate());
  }
  return response;
}

namespace {

bool SessionMatchesTeam(const Session& session, const std::string& match_id,
                        const std::string& team) {
  return session.key().team_name == team && (match_id == "*" || session.key().match_id == match_id);
}

std::shared_ptr<Session> FindSessionById(const SessionRegistry& registry, const std::string& id) {
  for (std::shared_ptr<Session>& session : registry.Sessions()) {
    if (session->id() == id) return std::move(session);
  }
  return nullptr;
}

void FillSessionStrategy(const Session& session, pb::SessionStrategy* out) {
  out->set_session_id(session.id());
  out->set_match_id(session.key().match_id);
  out->set_team(session.key().team_name);
  out->set_unum(session.key().unum);
  out->set_strategy(session.strategy_name());
  out->set_via(session.strategy_via());
}

std::vector<std::shared_ptr<Session>> SortedSessions(const SessionRegistry& registry) {
  std::vector<std::shared_ptr<Session>> sessions = registry.Sessions();
  std::sort(sessions.begin(), sessions.end(), [](const auto& a, const auto& b) {
    return std::tie(a->key().match_id, a->key().team_name, a->key().unum) <
           std::tie(b->key().match_id, b->key().team_name, b->key().unum);
  });
  return sessions;
}

}  // namespace

pb::ListStrategiesResponse BuildStrategyList(const StrategyStore& store) {
  pb::ListStrategiesResponse response;
  for (const StrategyStore::DefinitionPtr& definition : store.List()) {
    response.add_names(definition->name);
    pb::StrategyInfo* info = response.add_strategies();
    info->set_name(definition->name);
    info->set_description(definition->description);
    info->set_source(definition->source);
    info->set_planner(definition->planner);
    info->set_spec_text(definition->spec_text);
  }
  response.set_default_strategy(store.default_name());
  for (const StrategyStore::Assignment& a : store.Assignments()) {
    pb::StrategyAssignment* out = response.add_assignments();
    out->set_match_id(a.match_id);
    out->set_team(a.team);
    out->set_session_id(a.session_id);
    out->set_strategy(a.strategy);
  }
  return response;
}

absl::StatusOr<pb::GetActiveStrategyResponse> BuildActiveStrategy(
    const pb::GetActiveStrategyRequest& request, const StrategyStore& store,
    const SessionRegistry& registry) {
  pb::GetActiveStrategyResponse response;
  if (!request.session_id().empty()) {
    std::shared_ptr<Session> session = FindSessionById(registry, request.session_id());
    if (session == nullptr) {
      return absl::NotFoundError(
          absl::StrCat("no session '", request.session_id(), "' (see ListSessions)"));
    }
    response.set_strategy(session->strategy_name());
    FillSessionStrategy(*session, response.add_sessions());
    return response;
  }
  if (request.team().empty()) {
    return absl::InvalidArgumentError(
        "GetActiveStrategy needs a team (and match_id) or a session_id");
  }
  response.set_strategy(store.TeamAssignment(request.match_id(), request.team()));
  for (const std::shared_ptr<Session>& session : SortedSessions(registry)) {
    if (SessionMatchesTeam(*session, request.match_id(), request.team())) {
      FillSessionStrategy(*session, response.add_sessions());
    }
  }
  return response;
}

absl::StatusOr<pb::SetStrategyResponse> ApplySetStrategy(const pb::SetStrategyRequest& request,
                                                         StrategyStore* store,
                                                         const SessionRegistry& registry) {
  pb::SetStrategyResponse response;
  if (!request.session_id().empty()) {
    if (FindSessionById(registry, request.session_id()) == nullptr) {
      return absl::NotFoundError(
          absl::StrCat("no session '", request.session_id(), "' (see ListSessions)"));
    }
    absl::StatusOr<std::string> previous =
        store->AssignSession(request.session_id(), request.strategy());
    if (!previous.ok()) return previous.status();
    response.set_previous(*previous);
    response.set_sessions_affected(1);
    return response;
  }
  if (request.team().empty()) {
    return absl::InvalidArgumentError("SetStrategy needs a team (and match_id) or a session_id");
  }
  absl::StatusOr<std::string> previous =
      store->AssignTeam(request.match_id(), request.team(), request.strategy());
  if (!previous.ok()) return previous.status();
  response.set_previous(*previous);
  int affected = 0;
  for (const std::shared_ptr<Session>& session : registry.Sessions()) {
    if (SessionMatchesTeam(*session, request.match_id(), request.team())) ++affected;
  }
  response.set_sessions_affected(affected);
  return response;
}

pb::ReloadStrategiesResponse ToReloadResponse(const StrategyFiles::Report& report,
                                              const std::string& dir) {
  pb::ReloadStrategiesResponse response;
  for (const std::string& name : report.loaded) response.add_loaded(name);
  for (const std::string& name : report.removed) response.add_removed(name);
  for (const StrategyFileError& error : report.errors) {
    pb::StrategyFileError* out = response.add_errors();
    out->set_file(error.file);
    out->set_line(error.line);
    out->set_column(error.column);
    out->set_field(error.field);
    out->set_reason(error.reason);
  }
  response.set_strategy_dir(dir);
  return response;
}

AdminService::AdminService(Options options, const SessionRegistry* registry,
                           const MetricsRegistry* metrics, const BrainService* brain,
                           std::shared_ptr<StrategyStore> strategies, StrategyFiles* files)
    : options_(std::move(options)),
      registry_(registry),
      metrics_(metrics),
      brain_(brain),
      strategies_(std::move(strategies)),
      files_(files) {}

absl::Status AdminService::Authorize(const grpc::CallbackServerContext& context) const {
  return CheckAdminToken(context.client_metadata(), options_.token);
}

absl::Status AdminService::StrategyCallAllowed(const grpc::CallbackServerContext& context) const {
  if (absl::Status status = Authorize(context); !status.ok()) return status;
  if (strategies_ == nullptr) {
    return absl::FailedPreconditionError("this brain has no strategy store");
  }
  return absl::OkStatus();
}

grpc::ServerUnaryReactor* AdminService::Finish(grpc::CallbackServerContext* context,
                                               const absl::Status& status) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  reactor->Finish(ToGrpcStatus(status));
  return reactor;
}

grpc::ServerUnaryReactor* AdminService::GetStats(grpc::CallbackServerContext* context,
                                                 const pb::GetStatsRequest* request,
                                                 pb::GetStatsResponse* response) {
  if (absl::Status status = Authorize(*context); !status.ok()) return Finish(context, status);
  *response = BuildStats(*request, *metrics_, *registry_, brain_->open_streams());
  return Finish(context, absl::OkStatus());
}

grpc::ServerUnaryReactor* AdminService::ListSessions(grpc::CallbackServerContext* context,
                                                     const pb::ListSessionsRequest* /*request*/,
                                                     pb::ListSessionsResponse* response) {
  if (absl::Status status = Authorize(*context); !status.ok()) return Finish(context, status);
  *response = BuildSessionList(*registry_);
  return Finish(context, absl::OkStatus());
}

grpc::ServerUnaryReactor* AdminService::ListStrategies(grpc::CallbackServerContext* context,
                                                       const pb::ListStrategiesRequest* /*request*/,
                                                       pb::ListStrategiesResponse* response) {
  if (absl::Status status = StrategyCallAllowed(*context); !status.ok()) {
    return Finish(context, status);
  }
  *response = BuildStrategyList(*strategies_);
  return Finish(context, absl::OkStatus());
}

grpc::ServerUnaryReactor* AdminService::GetActiveStrategy(
    grpc::CallbackServerContext* context, const pb::GetActiveStrategyRequest* request,
    pb::GetActiveStrategyResponse* response) {
  if (absl::Status status = StrategyCallAllowed(*context); !status.ok()) {
    return Finish(context, status);
  }
  absl::StatusOr<pb::GetActiveStrategyResponse> active =
      BuildActiveStrategy(*request, *strategies_, *registry_);
  if (!active.ok()) return Finish(context, active.status());
  *response = *std::move(active);
  return Finish(context, absl::OkStatus());
}

grpc::ServerUnaryReactor* AdminService::SetStrategy(grpc::CallbackServerContext* context,
                                                    const pb::SetStrategyRequest* request,
                                                    pb::SetStrategyResponse* response) {
  if (absl::Status status = StrategyCallAllowed(*context); !status.ok()) {
    return Finish(context, status);
  }
  absl::StatusOr<pb::SetStrategyResponse> set =
      ApplySetStrategy(*request, strategies_.get(), *registry_);
  if (!set.ok()) return Finish(context, set.status());
  *response = *std::move(set);
  return Finish(context, absl::OkStatus());
}

grpc::ServerUnaryReactor* AdminService::ReloadStrategies(
    grpc::CallbackServerContext* context, const pb::ReloadStrategiesRequest* /*request*/,
    pb::ReloadStrategiesResponse* response) {
  if (absl::Status status = StrategyCallAllowed(*context); !status.ok()) {
    return Finish(context, status);
  }
  if (files_ == nullptr) {
    return Finish(context,
                  absl::FailedPreconditionError(
                      "no strategy files to reload: start ss2d-brain with --strategy_dir"));
  }
  // Reads a few small files; short enough for the gRPC thread.
  *response = ToReloadResponse(files_->Reload(), files_->dir());
  return Finish(context, absl::OkStatus());
}

}  // namespace ss2d::serving
