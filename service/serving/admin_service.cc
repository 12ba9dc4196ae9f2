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

AdminService::AdminService(Options options, const SessionRegistry* registry,
                           const MetricsRegistry* metrics, const BrainService* brain)
    : options_(std::move(options)), registry_(registry), metrics_(metrics), brain_(brain) {}

absl::Status AdminService::Authorize(const grpc::CallbackServerContext& context) const {
  return CheckAdminToken(context.client_metadata(), options_.token);
}

grpc::ServerUnaryReactor* AdminService::Finish(grpc::CallbackServerContext* context,
                                               const absl::Status& status) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  reactor->Finish(ToGrpcStatus(status));
  return reactor;
}

grpc::ServerUnaryReactor* AdminService::NotYet(grpc::CallbackServerContext* context,
                                               absl::string_view call) {
  if (absl::Status status = Authorize(*context); !status.ok()) return Finish(context, status);
  return Finish(context,
                absl::UnimplementedError(absl::StrCat(
                    call,
                    " is not implemented yet: strategies are compiled in and chosen per "
                    "session by Hello.strategy; strategy management arrives when strategies "
                    "are loaded from files")));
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
                                                       pb::ListStrategiesResponse* /*response*/) {
  return NotYet(context, "ListStrategies");
}

grpc::ServerUnaryReactor* AdminService::GetActiveStrategy(
    grpc::CallbackServerContext* context, const pb::GetActiveStrategyRequest* /*request*/,
    pb::GetActiveStrategyResponse* /*response*/) {
  return NotYet(context, "GetActiveStrategy");
}

grpc::ServerUnaryReactor* AdminService::SetStrategy(grpc::CallbackServerContext* context,
                                                    const pb::SetStrategyRequest* /*request*/,
                                                    pb::SetStrategyResponse* /*response*/) {
  return NotYet(context, "SetStrategy");
}

grpc::ServerUnaryReactor* AdminService::ReloadStrategies(
    grpc::CallbackServerContext* context, const pb::ReloadStrategiesRequest* /*request*/,
    pb::ReloadStrategiesResponse* /*response*/) {
  return NotYet(context, "ReloadStrategies");
}

}  // namespace ss2d::serving
