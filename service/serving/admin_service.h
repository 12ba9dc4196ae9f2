// AdminService: the BrainAdmin gRPC service (admin.proto, callback API):
// statistics and sessions now, strategy management later.
//
// Every call is authorized first: with no token configured the service is
// disabled (PERMISSION_DENIED, saying how to enable it); otherwise the call
// must carry the metadata `authorization: Bearer <token>` (compared in
// constant time), else UNAUTHENTICATED. The strategy calls then answer
// UNIMPLEMENTED until strategies are loaded from files. Handlers are
// non-blocking: they take snapshots of atomics and short-held locks, and
// finish inline.
//
// Ownership: the registry, metrics and brain service are not owned and must
// outlive this service. Thread-safe.
#ifndef SS2D_SERVICE_SERVING_ADMIN_SERVICE_H_
#define SS2D_SERVICE_SERVING_ADMIN_SERVICE_H_

#include <map>
#include <string>

#include "absl/status/status.h"
#include "grpcpp/grpcpp.h"
#include "service/serving/brain_service.h"
#include "service/serving/metrics.h"
#include "service/serving/session_registry.h"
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

class AdminService final : public brain::v1::BrainAdmin::CallbackService {
 public:
  struct Options {
    // "" disables the service (every call: PERMISSION_DENIED).
    std::string token;
  };

  AdminService(Options options, const SessionRegistry* registry, const MetricsRegistry* metrics,
               const BrainService* brain);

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
  grpc::ServerUnaryReactor* NotYet(grpc::CallbackServerContext* context, absl::string_view call);

  const Options options_;
  const SessionRegistry* const registry_;
  const MetricsRegistry* const metrics_;
  const BrainService* const brain_;
};

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_ADMIN_SERVICE_H_
