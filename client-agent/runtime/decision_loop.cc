#include "client-agent/runtime/decision_loop.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "absl/strings/str_cat.h"
#include "client-agent/protocol/command_writer.h"
#include "client-agent/runtime/log.h"

namespace ss2d::agent {

using brain::v1::DecisionRequest;
using brain::v1::DecisionTrigger;
using brain::v1::PlayerCommands;
using brain::v1::ServerMessage;

namespace {

constexpr int kIdlePollMs = 100;

// Messages worth keeping for the brain when a request could not be sent:
// play mode changes and scores (sensations of a past cycle are not).
bool KeepWhenUndelivered(const ServerMessage& message) {
  return (message.has_hear() && message.hear().has_referee()) || message.has_score() ||
         message.has_change_player_type() || message.has_init();
}

int SensationTime(const ServerMessage& message, int fallback) {
  if (message.has_sense_body()) return message.sense_body().time();
  if (message.has_see()) return message.see().time();
  if (message.has_fullstate()) return message.fullstate().time();
  if (message.has_hear()) return message.hear().time();
  return fallback;
}

}  // namespace

DecisionLoop::DecisionLoop(ServerConnection& server, BrainClient& brain, FallbackPolicy& fallback,
                           Stats& stats, LoopOptions options)
    : server_(server), brain_(brain), fallback_(fallback), stats_(stats), options_(options) {}

absl::Status DecisionLoop::Run(const std::atomic<bool>& stop) {
  const bool synch = server_.synch_mode();
  Log(LogLevel::kInfo, synch ? "synch mode: deciding on (think)"
                             : "real-time mode: deciding on see or sense_body + see_wait");
  double last_heard_ms = MonotonicMs();
  // Real-time mode: the current cycle's state.
  bool cycle_open = false;     // a sense_body came and no decision yet
  double see_deadline_ms = 0;  // when to decide without a see
  while (!stop.load()) {
    const double now = MonotonicMs();
    int timeout = kIdlePollMs;
    if (!synch && cycle_open) {
      timeout = std::clamp(static_cast<int>(see_deadline_ms - now) + 1, 0, kIdlePollMs);
    }
    auto next = server_.Next(timeout);
    if (!next.ok()) return next.status();
    if (!*next) {
      if (!synch && cycle_open && MonotonicMs() >= see_deadline_ms) {
        cycle_open = false;
        if (absl::Status s = Decide(brain::v1::DECISION_TRIGGER_SENSE_BODY_TIMEOUT, MonotonicMs());
            !s.ok()) {
          return s;
        }
      }
      if (MonotonicMs() - last_heard_ms > options_.server_silence_ms) {
        return absl::UnavailableError(absl::StrCat(
            "rcssserver silent for ", options_.server_silence_ms, " ms; it went away"));
      }
      continue;
    }
    ServerMessage message = std::move(**next);
    last_heard_ms = message.receive_time_ms();
    cycle_ = SensationTime(message, cycle_);
    fallback_.Observe(message);
    if (message.has_change_player_type()) brain_.AddChange(message.change_player_type());
    if (IsEndOfMatch(message)) {
      Log(LogLevel::kInfo, "end of match");
      return absl::OkStatus();
    }
    const double received = message.receive_time_ms();
    if (synch) {
      const bool think = message.has_think();
      pending_.push_back(std::move(message));
      if (think) {
        if (absl::Status s = Decide(brain::v1::DECISION_TRIGGER_THINK, received); !s.ok()) {
          return s;
        }
      }
      continue;
    }
    // Real-time mode.
    const bool sense_body = message.has_sense_body();
    const bool see = message.has_see();
    pending_.push_back(std::move(message));
    if (sense_body) {
      if (cycle_open) {
        // The previous cycle's see-wait did not run out before this one
        // began (the server or this process was late): its commands would
        // land in this cycle, so that cycle is skipped.
        stats_.RecordSkippedCycle();
        Log(LogLevel::kDebug, absl::StrCat("skipped an undecided cycle before ", cycle_));
      }
      cycle_open = true;
      see_deadline_ms = received + options_.see_wait_ms;
    } else if (see && cycle_open) {
      cycle_open = false;
      if (absl::Status s = Decide(brain::v1::DECISION_TRIGGER_SEE, received); !s.ok()) return s;
    }
  }
  return absl::OkStatus();
}

absl::Status DecisionLoop::Decide(DecisionTrigger trigger, double trigger_time_ms) {
  const bool synch = trigger == brain::v1::DECISION_TRIGGER_THINK;
  DecisionRequest request;
  request.set_cycle(cycle_);
  request.set_trigger(trigger);
  request.set_deadline_ms(options_.deadline_ms);
  // The messages move into the request; copies of the few worth keeping
  // stay in case it is not delivered.
  std::vector<ServerMessage> kept;
  for (ServerMessage& m : pending_) {
    if (KeepWhenUndelivered(m)) kept.push_back(m);
    *request.add_messages() = std::move(m);
  }
  pending_.clear();
  if (have_previous_) {
    *request.mutable_previous_sent() = previous_sent_;
    request.set_previous_was_fallback(previous_was_fallback_);
  }
  const BrainClient::Ticket ticket = brain_.Submit(std::move(request));
  // The brain never saw these; keep the play-mode changes for it.
  if (!ticket.sent) pending_ = std::move(kept);
  const double deadline_ms = trigger_time_ms + options_.deadline_ms;
  const auto deadline =
      BrainClient::Clock::now() +
      std::chrono::microseconds(static_cast<int64_t>((deadline_ms - MonotonicMs()) * 1000.0));
  std::optional<brain::v1::Decision> decision = brain_.Await(ticket, deadline);

  PlayerCommands commands;
  const bool from_brain = decision.has_value();
  if (from_brain) {
    commands = std::move(*decision->mutable_commands());
  } else {
    commands = fallback_.Decide();
    Log(LogLevel::kDebug, absl::StrCat("fallback at cycle ", cycle_,
                                       ticket.sent ? " (brain late)" : " (no brain stream)"));
  }
  const std::string text = WriteCommands(commands, synch);
  if (!synch) {
    // Real time: when the next cycle already began, these commands would
    // be executed in it, on top of that cycle's own: drop them.
    absl::StatusOr<bool> new_cycle = server_.PollForNewCycle();
    if (!new_cycle.ok()) return new_cycle.status();
    if (*new_cycle) {
      stats_.RecordStaleDecision();
      Log(LogLevel::kDebug, absl::StrCat("dropped the decision for cycle ", cycle_,
                                         ": the next cycle already began"));
      previous_sent_.Clear();
      previous_was_fallback_ = !from_brain;
      have_previous_ = true;
      return absl::OkStatus();
    }
  }
  if (!text.empty()) {
    if (absl::Status s = server_.Send(text); !s.ok()) {
      Log(LogLevel::kWarning, absl::StrCat("sending commands failed: ", s.message()));
    }
  }
  stats_.RecordDecision(MonotonicMs() - trigger_time_ms, from_brain,
                        from_brain && ticket.stream > 1, trigger);
  fallback_.NoteSent(commands);
  previous_sent_ = std::move(commands);
  previous_was_fallback_ = !from_brain;
  have_previous_ = true;
  return absl::OkStatus();
}

}  // namespace ss2d::agent
