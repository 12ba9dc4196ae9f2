// Test doubles for the serving tests: a world model that follows the cycle
// and counts its calls, and a strategy that dashes with power = cycle, so a
// test can tell which request an answer belongs to. The counters are
// shared by every instance a FakeFactories made (thread-safe).
#ifndef SS2D_TESTS_SERVING_FAKES_H_
#define SS2D_TESTS_SERVING_FAKES_H_

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "absl/synchronization/mutex.h"
#include "absl/synchronization/notification.h"
#include "absl/time/time.h"
#include "service/behavior/strategy.h"
#include "service/serving/session.h"
#include "service/world/world_model.h"

namespace ss2d::serving::testing {

struct FakeCounters {
  std::atomic<int> world_models_made{0};
  std::atomic<int> strategies_made{0};
  std::atomic<int> inits{0};
  std::atomic<int> updates{0};
  std::atomic<int> commands_sent{0};
  std::atomic<int> decides{0};
  // The budget deadline of the latest Decide, steady_clock ticks.
  std::atomic<int64_t> last_deadline_ticks{0};
  // When set, Decide for player `gated_unum` notifies `gate_entered` (once)
  // and blocks until `gate` is notified: a decision stuck in a strategy.
  int gated_unum = 0;
  absl::Notification* gate_entered = nullptr;
  absl::Notification* gate = nullptr;
};

class FakeWorldModel final : public WorldModel {
 public:
  explicit FakeWorldModel(FakeCounters* counters) : counters_(counters) {}
  absl::Status Init(const brain::v1::Hello& hello) override {
    counters_->inits.fetch_add(1);
    if (hello.strategy() == "fail_init") return absl::InvalidArgumentError("init refused");
    state_.self.unum = hello.unum();
    return absl::OkStatus();
  }
  void Update(const brain::v1::DecisionRequest& request) override {
    counters_->updates.fetch_add(1);
    state_.cycle = request.cycle();
  }
  void OnCommandsSent(const PlayerCommands& /*commands*/) override {
    counters_->commands_sent.fetch_add(1);
  }
  const WorldState& state() const override { return state_; }
  const MatchParams& params() const override { return params_; }

 private:
  FakeCounters* counters_;
  WorldState state_;
  MatchParams params_;
};

class FakeStrategy final : public Strategy {
 public:
  explicit FakeStrategy(FakeCounters* counters) : counters_(counters) {}
  std::string name() const override { return "fake"; }
  PlayerCommands Decide(const WorldState& world, const MatchParams& /*params*/,
                        const DecisionBudget& budget, DecisionStats* /*stats*/) override {
    counters_->decides.fetch_add(1);
    counters_->last_deadline_ticks.store(budget.deadline.time_since_epoch().count());
    if (counters_->gate != nullptr && world.self.unum == counters_->gated_unum) {
      if (!counters_->gate_entered->HasBeenNotified()) counters_->gate_entered->Notify();
      counters_->gate->WaitForNotification();
    }
    PlayerCommands commands;
    commands.body = DashCmd{static_cast<double>(world.cycle), 0.0};
    return commands;
  }

 private:
  FakeCounters* counters_;
};

inline SessionFactories FakeFactories(FakeCounters* counters) {
  SessionFactories factories;
  factories.world_model =
      [counters](const brain::v1::Hello&) -> absl::StatusOr<std::unique_ptr<WorldModel>> {
    counters->world_models_made.fetch_add(1);
    return std::make_unique<FakeWorldModel>(counters);
  };
  factories.strategy =
      [counters](const brain::v1::Hello&) -> absl::StatusOr<std::unique_ptr<Strategy>> {
    counters->strategies_made.fetch_add(1);
    return std::make_unique<FakeStrategy>(counters);
  };
  return factories;
}

inline brain::v1::Hello MakeHello(const std::string& match, const std::string& team, int unum,
                                  brain::v1::Side side = brain::v1::SIDE_LEFT) {
  brain::v1::Hello hello;
  hello.set_match_id(match);
  hello.set_team_name(team);
  hello.set_side(side);
  hello.set_unum(unum);
  hello.set_protocol_version(18);
  hello.set_use_fullstate(true);
  return hello;
}

// A clock the test moves by hand.
class ManualClock {
 public:
  absl::Time Now() {
    absl::MutexLock lock(&mu_);
    return now_;
  }
  void Advance(absl::Duration d) {
    absl::MutexLock lock(&mu_);
    now_ += d;
  }
  Session::Clock AsClock() {
    return [this] { return Now(); };
  }

 private:
  absl::Mutex mu_;
  absl::Time now_ = absl::FromUnixSeconds(1'000'000);
};

}  // namespace ss2d::serving::testing

#endif  // SS2D_TESTS_SERVING_FAKES_H_
