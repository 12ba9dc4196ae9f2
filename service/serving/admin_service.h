// AdminService: the BrainAdmin gRPC service (admin.proto, callback API):
// statistics, sessions and strategy management (StrategyStore: list, show
// and set the active strategy per team or session, reload the files).
//
// Every call is authorized first: with no token configured the service is
// disabled (PERMISSION_DENIED, saying how to enable it); otherwise the call
// must carry the metadata `authorization: Bearer <token>` (compared in
// constant time), else UNAUTHENTICATED. Without a strategy store the
// strategy calls answer FAILED_PRECONDITION. Handlers are
// non-blocking: they take snapshots of atomics and short-held locks, and
// finish inline.
//
// Ownership: the registry, metrics and brain service are not owned and must
// outlive this service; the strategy store is shared. Thread-safe.
#ifndef SS2D_SERVICE_SERVING_ADMIN_SERVICE_H_
#define SS2D_SERVICE_SERVING_ADMIN_SERVICE_H_

#include <map>
#include <string>

#include "absl/status/status.h"
#include "grpcpp/grpcpp.h"
#include "service/serving/brain_service.h"
#include "service/serving/metrics.h"
#include "service/serving/session_registry.h"
#include "service/strategy/strategy_files.h"
#include "service/strategy/strategy_store.h"
// The generated service hides the sync overloads (-Woverloaded-virtual).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Woverloaded-virtual"
#include "ss2d/brain/v1/admin.grpc.pb.h"
#pragma GCC diagnostic pop

namespace ss2d::serving {

// The admin token in effect: `flag_value` if not empty, else the
// SS2D_ADMIN_TOKEN environment variable, else "" (admin disabled).
std::string AdminTokenFrom(const std::string& flag_value);

// OK when `metadata` carries `authorization: Bearer <token>`. An empty
// `token` means the service is disabled: PERMISSION_DENIED.
absl::Status CheckAdminToken(const std::multimap<grpc::string_ref, grpc::string_ref>& metadata,
                             const std::string& token);

// The GetStats answer from the current metrics.
brain::v1::GetStatsResponse BuildStats(const brain::v1::GetStatsRequest& request,
                                       const MetricsRegistry& metrics,
                                       const SessionRegistry& registry, int64_t open_streams);
brain::v1::ListSessionsResponse BuildSessionList(const SessionRegistry& registry);

// The strategy calls on `store` (not null) and `registry`, without the
// authorization (the service does that first). Errors: NOT_FOUND for an
// unknown strategy or session, INVALID_ARGUMENT for a request naming
// neither a team nor a session.
brain::v1::ListStrategiesResponse BuildStrategyList(const StrategyStore& store);
absl::StatusOr<brain::v1::GetActiveStrategyResponse> BuildActiveStrategy(
    const brain::v1::GetActiveStrategyRequest& request, const StrategyStore& store,
    const SessionRegistry& registry);
brain::v1::ReloadStrategiesResponse ToReloadResponse(const StrategyFiles::Report& report,
                                                     const std::string& dir);
absl::StatusOr<brain::v1::SetStrategyResponse> ApplySetStrategy(
    const brain::v1::SetStrategyRequest& request, StrategyStore* store,
    const SessionRegistry& registry);

class AdminService final : public brain::v1::BrainAdmin::CallbackService {
 public:
  struct Options {
    // "" disables the service (every call: PERMISSION_DENIED).
    std::string token;
  };

  // `strategies` may be null (the strategy calls: FAILED_PRECONDITION);
  // `files` too (ReloadStrategies: FAILED_PRECONDITION); not owned.
  AdminService(Options options, const SessionRegistry* registry, const MetricsRegistry* metrics,
               const BrainService* brain, std::shared_ptr<StrategyStore> strategies = nullptr,
               StrategyFiles* files = nullptr);

  grpc::ServerUnaryReactor* GetStats(grpc::CallbackServerContext* context,
                                     const brain::v1::GetStatsRequest* request,
                                     brain::v1::GetStatsResponse* response) override;
  grpc::ServerUnaryReactor* ListSessions(grpc::CallbackServerContext* context,
                                         const brain::v1::ListSessionsRequest* request,
                                         brain::v1::ListSessionsResponse* response) override;
  grpc::ServerUnaryReactor* ListStrategies(grpc::CallbackServerContext* context,
                                           const brain::v1::ListStrategiesRequest* request,
                                           brain::v1::ListStrategiesResponse* response) override;
  grpc::ServerUnaryReactor* GetActiveStrategy(
      grpc::CallbackServerContext* context, const brain::v1::GetActiveStrategyRequest* request,
      brain::v1::GetActiveStrategyResponse* response) override;
  grpc::ServerUnaryReactor* SetStrategy(grpc::CallbackServerContext* context,
                                        const brain::v1::SetStrategyRequest* request,
                                        brain::v1::SetStrategyResponse* response) override;
  grpc::ServerUnaryReactor* ReloadStrategies(
      grpc::CallbackServerContext* context, const brain::v1::ReloadStrategiesRequest* request,
      brain::v1::ReloadStrategiesResponse* response) override;

 private:
  // Finishes the call with `status` (after authorization) and returns its
  // reactor.
  grpc::ServerUnaryReactor* Finish(grpc::CallbackServerContext* context,
                                   const absl::Status& status);
  absl::Status Authorize(const grpc::CallbackServerContext& context) const;
  // Authorization and a store; OK when the strategy call may proceed.
  absl::Status StrategyCallAllowed(const grpc::CallbackServerContext& context) const;

  const Options options_;
  const SessionRegistry* const registry_;
  const MetricsRegistry* const metrics_;
  const BrainService* const brain_;
  const std::shared_ptr<StrategyStore> strategies_;
  StrategyFiles* const files_;
};

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_ADMIN_SERVICE_H_
