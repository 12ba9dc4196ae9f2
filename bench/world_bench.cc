// Benchmarks of the world models on recorded rcssserver 19 transcripts:
// one perception world-model update per cycle (sense_body + see + hear of
// tests/data/player_v18_vs_helios.txt), one fullstate world-model update
// per cycle (tests/data/player_v18_fullstate.txt), and the intercept table
// for 22 players built on the perception estimate; and the ball filter
// alone on synthetic sees with the v18 focus point on the ball (what our
// players send in a match; the transcript has no focus).
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "client-agent/protocol/server_message_parser.h"
#include "service/geom/angle.h"
#include "service/physics/intercept_table.h"
#include "service/world/fullstate_world_model.h"
#include "service/world/perception/ball_tracker.h"
#include "service/world/perception/perception_world_model.h"

namespace ss2d {
namespace {

struct Transcript {
  brain::v1::Hello hello;
  // One request per cycle: the messages from one sense_body to the next.
  std::vector<brain::v1::DecisionRequest> cycles;
};

Transcript Load(const std::string& name) {
  Transcript t;
  t.hello.set_team_name("TestTeam");
  t.hello.set_protocol_version(18);
  std::ifstream in(std::string(SS2D_TEST_DATA_DIR) + "/" + name);
  std::string line;
  bool started = false;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    absl::StatusOr<brain::v1::ServerMessage> m = agent::ParseServerMessage(line);
    if (!m.ok()) continue;
    if (!started) {
      if (m->has_init()) {
        *t.hello.mutable_init()->mutable_init() = m->init();
        t.hello.set_side(m->init().side());
        t.hello.set_unum(m->init().unum());
      } else if (m->has_server_param()) {
        *t.hello.mutable_init()->mutable_server_param() = m->server_param();
      } else if (m->has_player_param()) {
        *t.hello.mutable_init()->mutable_player_param() = m->player_param();
      } else if (m->has_player_type()) {
        *t.hello.mutable_init()->add_player_types() = m->player_type();
      }
      if (!m->has_sense_body()) continue;
      started = true;
    }
    if (m->has_sense_body() || t.cycles.empty()) {
      t.cycles.emplace_back();
      t.cycles.back().set_sequence(t.cycles.size());
    }
    *t.cycles.back().add_messages() = *std::move(m);
  }
  return t;
}

template <typename Model>
void RunUpdates(benchmark::State& state, const std::string& transcript) {
  const Transcript t = Load(transcript);
  if (t.cycles.empty()) {
    state.SkipWithError("empty transcript");
    return;
  }
  Model model;
  if (!model.Init(t.hello).ok()) {
    state.SkipWithError("init failed");
    return;
  }
  size_t i = 0;
  for (auto _ : state) {
    if (i == t.cycles.size()) {
      // Start the match over: the models expect time to move forward.
      state.PauseTiming();
      model = Model();
      benchmark::DoNotOptimize(model.Init(t.hello));
      i = 0;
      state.ResumeTiming();
    }
    model.Update(t.cycles[i++]);
    benchmark::DoNotOptimize(model.state());
  }
  state.SetLabel(std::to_string(t.cycles.size()) + " cycles");
}

void BM_PerceptionUpdatePerCycle(benchmark::State& state) {
  RunUpdates<PerceptionWorldModel>(state, "player_v18_vs_helios.txt");
}
BENCHMARK(BM_PerceptionUpdatePerCycle);

void BM_FullstateUpdatePerCycle(benchmark::State& state) {
  RunUpdates<FullStateWorldModel>(state, "player_v18_fullstate.txt");
}
BENCHMARK(BM_FullstateUpdatePerCycle);

// Fills `w` up to 10 teammates and 11 opponents (the recorded transcript
// has only one player per team connected) on a spread grid, bodies
// towards the ball.
void PadTo22(WorldState* w) {
  int k = 0;
  for (auto* list : {&w->teammates, &w->opponents}) {
    const bool ours = list == &w->teammates;
    const size_t want = ours ? 10 : 11;
    while (list->size() < want) {
      PlayerState p;
      p.ours = ours;
      p.unum = static_cast<int>(list->size()) + 2;
      p.pos = Vector2D(-45.0 + 9.0 * (k % 11), -25.0 + 12.5 * (k / 11 % 5));
      p.body = (w->ball.pos - p.pos).Angle();
      p.pos_count = p.vel_count = p.body_count = 0;
      list->push_back(p);
      ++k;
    }
  }
}

// The intercept table for self + 10 teammates + 11 opponents, on the
// fullstate transcript's states (ball, self and the recorded players; the
// rest padded by PadTo22).
void BM_InterceptTable22FromTranscript(benchmark::State& state) {
  const Transcript t = Load("player_v18_fullstate.txt");
  FullStateWorldModel model;
  if (!model.Init(t.hello).ok()) {
    state.SkipWithError("init failed");
    return;
  }
  std::vector<WorldState> worlds;
  for (const auto& c : t.cycles) {
    model.Update(c);
    if (!model.has_fullstate()) continue;
    worlds.push_back(model.state());
    PadTo22(&worlds.back());
  }
  if (worlds.empty()) {
    state.SkipWithError("no fullstate in the transcript");
    return;
  }
  const InterceptEstimator estimator(model.params());
  size_t i = 0;
  for (auto _ : state) {
    InterceptTable table = estimator.Build(worlds[i++ % worlds.size()]);
    benchmark::DoNotOptimize(table);
  }
  state.SetLabel(std::to_string(worlds.size()) + " states");
}
BENCHMARK(BM_InterceptTable22FromTranscript);

// One cycle of the ball filter: a step, then a see of a ball rolling past
// the observer, quantized as rcssserver does with the focus point on the
// ball (BallTracker::ObservedDist, then the 0.1 rounding; direction to the
// degree; DistChg / DirChg to their steps).
void BM_BallFilterFocusedSeePerCycle(benchmark::State& state) {
  const ServerParam sp;
  BallTracker tracker;
  const Vector2D self(0.0, 0.0);
  Vector2D ball(8.0, -6.0), vel(0.4, 0.3);
  auto quantize = [](double v, double q) { return std::rint(v / q) * q; };
  for (auto _ : state) {
    tracker.Predict(sp, true);
    ball += vel;
    vel *= sp.ball_decay;
    if (vel.Length() < 0.05) {
      ball = Vector2D(8.0, -6.0);
      vel = Vector2D(0.4, 0.3);
    }
    const Vector2D rel = ball - self;
    const double d = rel.Length();
    const Vector2D focus = ball + Vector2D(0.3, -0.2);
    brain::v1::SeenBall seen;
    seen.set_in_view(true);
    seen.set_distance(quantize(BallTracker::ObservedDist(d, ball.Dist(focus), 0.1), 0.1));
    seen.set_direction(std::rint(RadToDeg(std::atan2(rel.y, rel.x))));
    const Vector2D e = rel / d;
    seen.set_dist_change(d * quantize(vel.Dot(e) / d, 0.02));
    seen.set_dir_change(quantize(RadToDeg((vel.y * e.x - vel.x * e.y) / d), 0.1));
    tracker.OnSee(seen, self, 0.0, Vector2D(), sp, focus);
    benchmark::DoNotOptimize(tracker);
  }
}
BENCHMARK(BM_BallFilterFocusedSeePerCycle);

}  // namespace
}  // namespace ss2d

BENCHMARK_MAIN();
