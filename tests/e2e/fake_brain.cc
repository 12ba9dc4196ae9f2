#include "tests/e2e/fake_brain.h"

#include <chrono>
#include <thread>

namespace ss2d::e2e {

using brain::v1::AgentMessage;
using brain::v1::BrainMessage;

FakeBrain::FakeBrain(int late_every, int late_ms, int fail_at_request)
    : late_every_(late_every), late_ms_(late_ms), fail_at_request_(fail_at_request) {
  grpc::ServerBuilder builder;
  builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port_);
  builder.RegisterService(this);
  server_ = builder.BuildAndStart();
}

FakeBrain::~FakeBrain() {
  if (server_) server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(1));
}

grpc::Status FakeBrain::Play(grpc::ServerContext* /*context*/,
                             grpc::ServerReaderWriter<BrainMessage, AgentMessage>* stream) {
  AgentMessage message;
  uint64_t expected = 1;
  while (stream->Read(&message)) {
    if (message.has_hello()) {
      std::lock_guard<std::mutex> lock(mu_);
      hellos_.push_back(message.hello());
      expected = 1;
      BrainMessage ack;
      ack.mutable_hello_ack()->set_session_id("fake");
      stream->Write(ack);
      continue;
    }
    if (message.has_goodbye()) {
      std::lock_guard<std::mutex> lock(mu_);
      got_goodbye_ = true;
      continue;
    }
    if (!message.has_decision()) continue;
    const uint64_t sequence = message.decision().sequence();
    {
      std::lock_guard<std::mutex> lock(mu_);
      ++requests_;
      if (sequence != expected) ++sequence_errors_;
      expected = sequence + 1;
      if (requests_ == fail_at_request_) {
        return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "fake brain: refused on purpose");
      }
    }
    if (late_every_ > 0 && sequence % static_cast<uint64_t>(late_every_) == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(late_ms_));
    }
    BrainMessage answer;
    answer.mutable_decision()->set_sequence(sequence);
    answer.mutable_decision()->set_cycle(message.decision().cycle());
    auto* commands = answer.mutable_decision()->mutable_commands();
    commands->mutable_body()->mutable_turn()->set_moment(7);
    commands->mutable_say()->set_message("s" + std::to_string(sequence));
    if (!stream->Write(answer)) break;
  }
  return grpc::Status::OK;
}

brain::v1::Hello FakeBrain::hello() const {
  std::lock_guard<std::mutex> lock(mu_);
  return hellos_.empty() ? brain::v1::Hello() : hellos_.back();
}

std::vector<brain::v1::Hello> FakeBrain::hellos() const {
  std::lock_guard<std::mutex> lock(mu_);
  return hellos_;
}

int FakeBrain::requests() const {
  std::lock_guard<std::mutex> lock(mu_);
  return requests_;
}

int FakeBrain::sequence_errors() const {
  std::lock_guard<std::mutex> lock(mu_);
  return sequence_errors_;
}

bool FakeBrain::got_goodbye() const {
  std::lock_guard<std::mutex> lock(mu_);
  return got_goodbye_;
}

}  // namespace ss2d::e2e
