#include "service/serving/session.h"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "google/protobuf/util/message_differencer.h"
#include "service/serving/proto_convert.h"

namespace ss2d::serving {
namespace {

namespace pb = ::ss2d::brain::v1;
using SteadyClock = std::chrono::steady_clock;

int64_t Micros(SteadyClock::duration d) {
  return std::chrono::duration_cast<std::chrono::microseconds>(d).count();
}

// The body command as its server text without parentheses ("dash 100 0").
std::string BodyText(const BodyCmd& body) {
  struct Visitor {
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(const DashCmd& c) const {
      return absl::StrFormat("dash %.1f %.1f", c.power, c.direction);
    }
    std::string operator()(const TurnCmd& c) const {
      return absl::StrFormat("turn %.1f", c.moment);
    }
    std::string operator()(const KickCmd& c) const {
      return absl::StrFormat("kick %.1f %.1f", c.power, c.direction);
    }
    std::string operator()(const TackleCmd& c) const {
      return absl::StrFormat("tackle %.1f%s", c.direction, c.foul ? " on" : "");
    }
    std::string operator()(const CatchCmd& c) const {
      return absl::StrFormat("catch %.1f", c.direction);
    }
    std::string operator()(const MoveCmd& c) const {
      return absl::StrFormat("move %.2f %.2f", c.pos.x, c.pos.y);
    }
  };
  return std::visit(Visitor{}, body);
}

// The world trace's "decision" member (WorldTraceWriter::Write).
std::string DecisionTraceJson(const PlayerCommands& commands, const DecisionStats& stats) {
  std::string target;
  if (stats.target)
    target = absl::StrFormat(",\"target\":[%.2f,%.2f]", stats.target->x, stats.target->y);
  return absl::StrFormat(
      "{\"intent\":\"%s\",\"body\":\"%s\",\"self_cycles\":%d,\"teammate_cycles\":%d,"
      "\"opponent_cycles\":%d,\"nodes\":%d%s}",
      stats.intent != nullptr ? stats.intent : "", BodyText(commands.body), stats.self_cycles,
      stats.teammate_cycles, stats.opponent_cycles, stats.nodes_expanded, target);
}

}  // namespace

std::string SessionKey::ToString() const {
  return absl::StrCat(match_id, "/", team_name, "/", unum);
}

SteadyClock::time_point DecisionDeadline(SteadyClock::time_point received, int deadline_ms,
                                         const DecisionTimingOptions& options) {
  absl::Duration budget = options.max_budget;
  if (deadline_ms > 0) budget = std::min(budget, absl::Milliseconds(deadline_ms));
  budget = std::max(budget - options.margin, absl::ZeroDuration());
  return received + absl::ToChronoMicroseconds(budget);
}

Session::Session(SessionKey key, std::string id, const SessionFactories& factories, Clock clock)
    : key_(std::move(key)), id_(std::move(id)), factories_(factories), clock_(std::move(clock)) {
  Touch();
}

absl::StatusOr<std::unique_ptr<Session>> Session::Create(SessionKey key, std::string id,
                                                         const pb::Hello& hello,
                                                         const SessionFactories& factories,
                                                         Clock clock) {
  absl::StatusOr<std::unique_ptr<WorldModel>> world_model = factories.world_model(hello);
  if (!world_model.ok()) return world_model.status();
  if (absl::Status status = (*world_model)->Init(hello); !status.ok()) return status;
  std::unique_ptr<Strategy> strategy;
  if (factories.strategies == nullptr) {
    absl::StatusOr<std::unique_ptr<Strategy>> made = factories.strategy(hello);
    if (!made.ok()) return made.status();
    strategy = *std::move(made);
  }

  std::unique_ptr<Session> session(
      new Session(std::move(key), std::move(id), factories, std::move(clock)));
  absl::MutexLock lock(&session->mu_);
  session->hello_ = hello;
  session->world_model_ = *std::move(world_model);
  if (factories.strategies != nullptr) {
    absl::StatusOr<bool> synced = session->SyncStrategyLocked(/*force=*/true);
    if (!synced.ok()) return synced.status();
  } else {
    session->strategy_ = std::move(strategy);
    session->SetInfo(hello, session->strategy_->name(), "factory");
  }
  if (!factories.world_trace_dir.empty()) {
    // A trace that cannot be opened is reported, not fatal: play goes on.
    if (absl::Status st =
            session->trace_.Open(factories.world_trace_dir, hello.team_name(), hello.unum());
        !st.ok()) {
      std::fprintf(stderr, "ss2d-brain: world trace: %s\n", st.ToString().c_str());
    }
  }
  if (!factories.record_dir.empty()) {
    // Like the trace: a recording that cannot be opened does not stop play.
    absl::StatusOr<std::unique_ptr<SessionRecorder>> recorder = SessionRecorder::Open(
        factories.record_dir, session->id_, hello, SessionRecorder::Options{});
    if (recorder.ok()) {
      session->recorder_ = *std::move(recorder);
    } else {
      std::fprintf(stderr, "ss2d-brain: recording: %s\n", recorder.status().ToString().c_str());
    }
  }
  return session;
}

absl::StatusOr<bool> Session::SyncStrategyLocked(bool force) {
  const StrategyStore& store = *factories_.strategies;
  // The version first: a change after this read is seen next decision.
  const uint64_t version = store.version();
  if (!force && version == strategy_version_) return false;
  StrategyStore::Resolved resolved =
      store.Resolve({key_.match_id, key_.team_name, id_, hello_.strategy()});
  strategy_version_ = version;
  if (resolved.definition == definition_ && strategy_ != nullptr) {
    SetInfo(hello_, definition_->name, std::move(resolved.via));
    return false;
  }
  absl::StatusOr<std::unique_ptr<Strategy>> built = BuildStrategy(*resolved.definition);
  if (!built.ok()) {
    if (strategy_ == nullptr) return built.status();
    std::fprintf(stderr, "ss2d-brain: session %s keeps strategy '%s': %s\n", id_.c_str(),
                 definition_->name.c_str(), built.status().ToString().c_str());
    return false;
  }
  strategy_ = *std::move(built);
  strategy_->SetTeam(team());
  // The old definition is released here unless another session holds it.
  definition_ = std::move(resolved.definition);
  if (resolved.via == "default" && !hello_.strategy().empty() &&
      hello_.strategy() != definition_->name) {
    // Said once per change: a misspelt name or a rejected file would
    // otherwise pass for the strategy it names.
    std::fprintf(stderr,
                 "ss2d-brain: session %s asked for strategy '%s', which is not loaded; "
                 "playing '%s'\n",
                 id_.c_str(), hello_.strategy().c_str(), definition_->name.c_str());
  }
  SetInfo(hello_, definition_->name, std::move(resolved.via));
  return true;
}

absl::Status Session::Resume(const pb::Hello& hello) {
  absl::MutexLock lock(&mu_);
  Touch();
  if (google::protobuf::util::MessageDifferencer::Equals(hello_, hello)) return absl::OkStatus();
  if (recorder_ != nullptr) recorder_->RecordHello(hello, SteadyClock::now());

  std::unique_ptr<WorldModel> world_model;
  if (hello.use_fullstate() != hello_.use_fullstate()) {
    absl::StatusOr<std::unique_ptr<WorldModel>> made = factories_.world_model(hello);
    if (!made.ok()) return made.status();
    world_model = *std::move(made);
  }
  WorldModel& model = world_model != nullptr ? *world_model : *world_model_;
  if (absl::Status status = model.Init(hello); !status.ok()) return status;

  const bool strategy_changed = hello.strategy() != hello_.strategy();
  if (strategy_changed && factories_.strategies == nullptr) {
    absl::StatusOr<std::unique_ptr<Strategy>> strategy = factories_.strategy(hello);
    if (!strategy.ok()) return strategy.status();
    strategy_ = *std::move(strategy);
    strategy_->SetTeam(team());
  }
  if (world_model != nullptr) world_model_ = std::move(world_model);
  hello_ = hello;
  if (factories_.strategies != nullptr) {
    if (strategy_changed) SyncStrategyLocked(/*force=*/true).IgnoreError();
    SetInfo(hello_, definition_->name, strategy_via());
  } else {
    SetInfo(hello_, strategy_->name(), "factory");
  }
  return absl::OkStatus();
}

absl::StatusOr<pb::Decision> Session::Decide(uint64_t owner, const pb::DecisionRequest& request,
                                             SteadyClock::time_point received,
                                             const DecisionTimingOptions& timing,
                                             DecisionInfo* info) {
  absl::MutexLock lock(&mu_);
  // After the lock: waiting for the session is part of the queueing.
  const SteadyClock::time_point started = SteadyClock::now();
  if (!IsOwner(owner)) {
    return absl::AbortedError(
        absl::StrCat("session ", id_, " (", key_.ToString(), ") was taken over by a newer stream"));
  }
  Touch();
  bool swapped = false;
  if (factories_.strategies != nullptr) {
    // Never fails once the session has a strategy (see SyncStrategyLocked).
    absl::StatusOr<bool> synced = SyncStrategyLocked(/*force=*/false);
    swapped = synced.ok() && *synced;
  }
  if (request.has_previous_sent()) world_model_->OnCommandsSent(FromProto(request.previous_sent()));
  world_model_->Update(request);
  const SteadyClock::time_point updated = SteadyClock::now();

  DecisionBudget budget;
  budget.deadline = DecisionDeadline(received, request.deadline_ms(), timing);
  DecisionStats stats;
  const PlayerCommands commands =
      strategy_->Decide(world_model_->state(), world_model_->params(), budget, &stats);
  const SteadyClock::time_point decided = SteadyClock::now();
  if (trace_.is_open()) {
    // After the decision, so the line carries it; the world is unchanged.
    trace_
        .Write(world_model_->state(), world_model_->ground_truth(),
               DecisionTraceJson(commands, stats))
        .IgnoreError();
  }
  if (const std::shared_ptr<TeamState> team = this->team()) {
    team->CountDecision(TeamCycle::Of(world_model_->state()));
  }

  pb::Decision decision;
  decision.set_sequence(request.sequence());
  decision.set_cycle(request.cycle());
  *decision.mutable_commands() = ToProto(commands);
  const SteadyClock::time_point built = SteadyClock::now();
  pb::DecisionTimings* timings = decision.mutable_timings();
  timings->set_queued_us(Micros(started - received));
  timings->set_world_update_us(Micros(updated - started));
  timings->set_decide_us(Micros(decided - updated));
  timings->set_reply_us(Micros(built - decided));
  timings->set_total_us(Micros(built - received));
  timings->set_nodes_expanded(stats.nodes_expanded);
  timings->set_depth_reached(stats.depth_reached);
  timings->set_search_us(stats.search_us);
  if (info != nullptr) {
    info->stats = stats;
    info->strategy = definition_ != nullptr ? definition_->name : strategy_->name();
    info->strategy_swapped = swapped;
  }
  if (recorder_ != nullptr) {
    recorder_->RecordDecision(request, received, decision, strategy_->name());
    if (!recorder_->ok()) recorder_.reset();  // it said why, once
  }
  decisions_.fetch_add(1);
  return decision;
}

uint64_t Session::Attach() {
  static std::atomic<uint64_t> next_token{1};
  const uint64_t token = next_token.fetch_add(1);
  owner_.store(token);
  attached_.store(true);
  Touch();
  return token;
}

void Session::Detach(uint64_t owner) {
  if (IsOwner(owner)) {
    attached_.store(false);
    Touch();
  }
}

void Session::JoinTeam(std::shared_ptr<TeamState> team) {
  absl::MutexLock lock(&mu_);
  {
    absl::MutexLock info_lock(&info_mu_);
    team_ = team;
  }
  if (strategy_ != nullptr) strategy_->SetTeam(std::move(team));
}

std::shared_ptr<TeamState> Session::team() const {
  absl::MutexLock lock(&info_mu_);
  return team_;
}

void Session::SetInfo(const pb::Hello& hello, std::string strategy, std::string via) {
  absl::MutexLock lock(&info_mu_);
  strategy_name_ = std::move(strategy);
  strategy_via_ = std::move(via);
  use_fullstate_ = hello.use_fullstate();
}

std::string Session::strategy_name() const {
  absl::MutexLock lock(&info_mu_);
  return strategy_name_;
}

std::string Session::strategy_via() const {
  absl::MutexLock lock(&info_mu_);
  return strategy_via_;
}

bool Session::use_fullstate() const {
  absl::MutexLock lock(&info_mu_);
  return use_fullstate_;
}

}  // namespace ss2d::serving
