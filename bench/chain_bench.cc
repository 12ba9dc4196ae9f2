// Benchmarks of the chain-action search on a realistic 22-player midfield
// state: decision time and nodes per millisecond at helios' default
// budget (500 nodes, depth 4) and at 4x that (2000 nodes, depth 4), plus
// the root expansion alone (all generators once on the observed state).
#include <benchmark/benchmark.h>

#include <chrono>

#include "service/chain/chain_planner.h"

namespace ss2d::chain {
namespace {

PlayerState Player(bool ours, int unum, const Vector2D& pos, double body, bool goalie) {
  PlayerState p;
  p.ours = ours;
  p.unum = unum;
  p.pos = pos;
  p.body = body;
  p.goalie = goalie;
  p.pos_count = 0;
  return p;
}

// Self (10) with the ball at (5, -3) facing 20 deg, teammates in a 4-3-3
// shape, opponents defending (same layout as tests/chain Midfield22, with
// some velocities).
WorldState Midfield22() {
  WorldState w;
  w.self.unum = 10;
  w.self.pos = Vector2D(5, -3);
  w.self.body = 20.0;
  w.self.vel = Vector2D(0.2, 0.05);
  w.ball.pos = w.self.pos + Vector2D::Polar(0.6, 20.0);
  w.ball.vel = Vector2D(0.1, 0.0);
  const Vector2D ours[10] = {{-48, 0}, {-20, -18}, {-22, -6}, {-22, 6}, {-20, 18},
                             {-5, 0},  {8, 12},    {22, -22}, {25, 2},  {20, 20}};
  for (int i = 0; i < 10; ++i) {
    PlayerState p = Player(true, i < 9 ? i + 1 : 11, ours[i], 0.0, i == 0);
    p.vel = Vector2D(0.3, 0.0);
    w.teammates.push_back(p);
  }
  const Vector2D theirs[11] = {{49, 0}, {30, -15}, {32, -5},  {32, 5}, {30, 15}, {18, -8},
                               {16, 4}, {15, 14},  {10, -12}, {2, 6},  {0, -10}};
  for (int i = 0; i < 11; ++i) {
    PlayerState p = Player(false, i + 1, theirs[i], 180.0, i == 0);
    p.vel = Vector2D(-0.2, 0.0);
    w.opponents.push_back(p);
  }
  return w;
}

MatchParams Params() {
  MatchParams p;
  p.types.push_back(PlayerType{}.Derive(p.server));
  return p;
}

void BM_ChainSearch(benchmark::State& state) {
  const ChainModels models(Params());
  ChainPlanner planner(models, ChainConfig());
  const PredictState root = PredictState::FromWorld(Midfield22(), models);
  SearchLimits limits;
  limits.max_nodes = static_cast<int>(state.range(0));
  limits.max_depth = static_cast<int>(state.range(1));
  int64_t nodes = 0;
  int depth = 0;
  for (auto _ : state) {
    ChainResult r = planner.Plan(root, limits);
    nodes += r.nodes_evaluated;
    depth = r.depth_reached;
    benchmark::DoNotOptimize(r);
  }
  // nodes_per_ms: evaluated nodes per millisecond of wall time.
  state.counters["nodes_per_ms"] =
      benchmark::Counter(static_cast<double>(nodes) / 1000.0, benchmark::Counter::kIsRate);
  state.counters["nodes"] = static_cast<double>(nodes) / static_cast<double>(state.iterations());
  state.counters["depth"] = depth;
}
BENCHMARK(BM_ChainSearch)
    ->Args({500, 4})
    ->Args({2000, 4})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RootExpansion(benchmark::State& state) {
  const ChainModels models(Params());
  ChainPlanner planner(models, ChainConfig());
  const PredictState root = PredictState::FromWorld(Midfield22(), models);
  SearchLimits limits;
  limits.max_nodes = 100000;
  limits.max_depth = 1;
  int64_t nodes = 0;
  for (auto _ : state) {
    ChainResult r = planner.Plan(root, limits);
    nodes += r.nodes_evaluated;
    benchmark::DoNotOptimize(r);
  }
  state.counters["children"] = static_cast<double>(nodes) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_RootExpansion)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace ss2d::chain

BENCHMARK_MAIN();
