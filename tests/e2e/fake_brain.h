// FakeBrain: an in-process PlayerSession server on 127.0.0.1 (port 0) for
// tests that need a brain that misbehaves on purpose.
//
// Contract: every DecisionRequest with sequence N gets a Decision for N with
// (turn 7) and (say "sN"); when late_every > 0 and N % late_every == 0 the
// answer is sent `late_ms` after the request (past the proxy's deadline).
// It records every Hello and checks that sequences go 1, 2, 3, ... per
// stream. Thread-safe accessors; the destructor shuts the server down.
#ifndef SS2D_TESTS_E2E_FAKE_BRAIN_H_
#define SS2D_TESTS_E2E_FAKE_BRAIN_H_

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "grpcpp/grpcpp.h"
#include "ss2d/brain/v1/session.grpc.pb.h"

namespace ss2d::e2e {

class FakeBrain final : public brain::v1::PlayerSession::Service {
 public:
  // fail_at_request > 0: the request with that number (counted over all
  // streams) ends its stream with INVALID_ARGUMENT instead of an answer.
  FakeBrain(int late_every, int late_ms, int fail_at_request = 0);
  ~FakeBrain() override;
  int port() const { return port_; }

  grpc::Status Play(
      grpc::ServerContext* context,
      grpc::ServerReaderWriter<brain::v1::BrainMessage, brain::v1::AgentMessage>* stream) override;

  brain::v1::Hello hello() const;  // the latest
  std::vector<brain::v1::Hello> hellos() const;
  int requests() const;
  int sequence_errors() const;
  bool got_goodbye() const;

 private:
  const int late_every_;
  const int late_ms_;
  const int fail_at_request_;
  int port_ = 0;
  std::unique_ptr<grpc::Server> server_;
  mutable std::mutex mu_;
  std::vector<brain::v1::Hello> hellos_;
  int requests_ = 0;
  int sequence_errors_ = 0;
  bool got_goodbye_ = false;
};

}  // namespace ss2d::e2e

#endif  // SS2D_TESTS_E2E_FAKE_BRAIN_H_
