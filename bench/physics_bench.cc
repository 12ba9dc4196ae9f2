// Benchmarks of the physics models: the intercept table for all 22
// players, and the kick planner (one-kick and multi-kick cases).
#include <benchmark/benchmark.h>

#include <random>

#include "service/physics/intercept_table.h"
#include "service/physics/kick_planner.h"

namespace ss2d {
namespace {

MatchParams Params() {
  MatchParams p;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  p.types.push_back(PlayerType{}.Derive(p.server));
  for (int id = 1; id < 18; ++id) {
    PlayerType t;
    t.id = id;
    const double decay_delta = -0.1 + 0.2 * u(rng);
    t.player_decay = 0.4 + decay_delta;
    t.inertia_moment = 5.0 + 25.0 * decay_delta;
    const double dpr_delta = -0.0012 + 0.002 * u(rng);
    t.dash_power_rate = 0.006 + dpr_delta;
    t.stamina_inc_max = 45.0 - 6000.0 * dpr_delta;
    const double km_delta = -0.1 + 0.2 * u(rng);
    t.kickable_margin = 0.7 + km_delta;
    t.kick_rand = 0.1 + km_delta;
    const double es = 50.0 * u(rng);
    t.extra_stamina = 50.0 + es;
    t.effort_max = 1.0 - 0.004 * es;
    t.effort_min = 0.6 - 0.004 * es;
    t.catchable_area_l_stretch = 1.0 + 0.3 * u(rng);
    p.types.push_back(t.Derive(p.server));
  }
  return p;
}

WorldState RandomWorld(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  WorldState w;
  w.ball = {Vector2D(u(rng) * 45, u(rng) * 30), Vector2D::Polar(1.5 + 1.5 * u(rng), 180 * u(rng)),
            0, 0};
  w.self.pos = Vector2D(u(rng) * 50, u(rng) * 32);
  w.self.vel = Vector2D(u(rng), u(rng)) * 0.3;
  w.self.body = 180 * u(rng);
  w.self.type_id = 1;
  for (int i = 0; i < 11; ++i) {
    PlayerState p;
    p.type_id = 2 + i;
    p.pos = Vector2D(u(rng) * 50, u(rng) * 32);
    p.vel = Vector2D(u(rng), u(rng)) * 0.3;
    p.body = 180 * u(rng);
    p.goalie = i == 0;
    p.ours = i < 10;
    if (i < 10) w.teammates.push_back(p);
    p.ours = false;
    p.pos = -p.pos;
    w.opponents.push_back(p);
  }
  return w;
}

void BM_InterceptTable22(benchmark::State& state) {
  const MatchParams params = Params();
  const InterceptEstimator estimator(params);
  std::mt19937 rng(11);
  std::vector<WorldState> worlds;
  for (int i = 0; i < 64; ++i) worlds.push_back(RandomWorld(rng));
  size_t i = 0;
  for (auto _ : state) {
    InterceptTable t = estimator.Build(worlds[i++ % worlds.size()]);
    benchmark::DoNotOptimize(t);
  }
  state.SetLabel("self + 10 teammates + 11 opponents");
}
BENCHMARK(BM_InterceptTable22);

void BM_InterceptEstimatorSetup(benchmark::State& state) {
  const MatchParams params = Params();
  for (auto _ : state) {
    InterceptEstimator e(params);
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(BM_InterceptEstimatorSetup);

void BM_KickPlanner(benchmark::State& state) {
  const ServerParam sp;
  const PlayerType type = PlayerType{}.Derive(sp);
  const KickPlanner planner(sp, type);
  KickPlanRequest req;
  req.self = {Vector2D(0, 0), Vector2D(0.1, 0), 0.0};
  req.ball = {Vector2D(0.5, 0.2), Vector2D(0.1, 0.0)};
  // 0: one kick suffices; 1: full speed forward; 2: full speed backward.
  const double speed[] = {2.0, 3.0, 2.9};
  const double dir[] = {10.0, 0.0, 170.0};
  const auto c = static_cast<size_t>(state.range(0));
  req.target_vel = Vector2D::Polar(speed[c], dir[c]);
  size_t kicks = 0;
  for (auto _ : state) {
    KickPlan plan = planner.Plan(req);
    kicks = plan.kicks.size();
    benchmark::DoNotOptimize(plan);
  }
  state.SetLabel(std::to_string(kicks) + " kicks");
}
BENCHMARK(BM_KickPlanner)->Arg(0)->Arg(1)->Arg(2);

}  // namespace
}  // namespace ss2d

BENCHMARK_MAIN();
