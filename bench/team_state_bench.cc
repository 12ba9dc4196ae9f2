// Team state: the cost of one team's marking per cycle with and without
// shared marking -- 10 field players each running ProximityAssigner on
// their own world (off) vs one computing it and 9 reusing it through
// serving::TeamState (on) -- and a TeamState::CountDecision.
#include <benchmark/benchmark.h>

#include <vector>

#include "service/behavior/team/defensive_assigner.h"
#include "service/behavior/team/team_decisions.h"
#include "service/params/server_param.h"
#include "service/serving/team_state.h"

namespace ss2d {
namespace {

PlayerState Player(bool ours, int unum, Vector2D pos) {
  PlayerState p;
  p.ours = ours;
  p.unum = unum;
  p.goalie = unum == 1;
  p.pos = pos;
  p.pos_count = p.vel_count = p.body_count = 0;
  return p;
}

// They attack down our right, ten of them in our half.
WorldState DefendingWorld() {
  WorldState w;
  w.cycle = 100;
  w.our_side = Side::kLeft;
  w.play_mode = PlayMode{GameMode::kPlayOn, ModeSide::kNone};
  w.self.unum = 4;
  w.self.pos = Vector2D(-36, -16);
  w.ball.pos = Vector2D(-38, 22);
  const Vector2D theirs[] = {{-38, 22.5}, {-33, 4},  {-34, -6}, {-30, 12}, {-25, -14},
                             {-15, 5},    {-12, 20}, {-40, 25}, {-44, 8},  {5, -20}};
  int n = 1;
  for (const Vector2D& p : theirs) w.opponents.push_back(Player(false, ++n, p));
  return w;
}

TeamHomes Homes() {
  TeamHomes h{};
  const Vector2D ours[12] = {{},       {-50, 0},   {-38, -6}, {-38, 6},   {-36, -16}, {-36, 16},
                             {-28, 0}, {-26, -10}, {-26, 10}, {-10, -15}, {-8, 0},    {-10, 15}};
  for (int u = 1; u <= 11; ++u) h[static_cast<size_t>(u)] = ours[u];
  return h;
}

void BM_TeamCycleMarkingAlone(benchmark::State& state) {
  const WorldState w = DefendingWorld();
  const TeamHomes homes = Homes();
  const ServerParam sp;
  const ProximityAssigner assigner;
  for (auto _ : state) {
    for (int player = 0; player < 10; ++player) {
      benchmark::DoNotOptimize(assigner.Assign(w, homes, /*chaser_unum=*/5, sp));
    }
  }
  state.SetLabel("10 players assign alone");
}
BENCHMARK(BM_TeamCycleMarkingAlone);

void BM_TeamCycleMarkingShared(benchmark::State& state) {
  const WorldState w = DefendingWorld();
  const TeamHomes homes = Homes();
  const ServerParam sp;
  const ProximityAssigner assigner;
  serving::TeamState team({"m", "A"});
  int cycle = 0;
  for (auto _ : state) {
    ++cycle;
    for (int player = 0; player < 10; ++player) {
      benchmark::DoNotOptimize(team.Marking({cycle, 0}, [&] {
        return TeamMarking::From(assigner.Assign(w, homes, 5, sp), w, {cycle, 0}, 4);
      }));
    }
  }
  state.SetLabel("1 computes, 9 reuse");
}
BENCHMARK(BM_TeamCycleMarkingShared);

void BM_TeamStateCountDecision(benchmark::State& state) {
  serving::TeamState team({"m", "A"});
  int64_t i = 0;
  for (auto _ : state) {
    team.CountDecision({static_cast<int>(++i / 11), 0});
  }
}
BENCHMARK(BM_TeamStateCountDecision);

}  // namespace
}  // namespace ss2d

BENCHMARK_MAIN();
