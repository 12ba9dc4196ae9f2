#include "service/chain/reach_check.h"

#include <algorithm>
#include <cmath>

namespace ss2d::chain {
namespace {

// Distance from `p` to the segment a-b.
double SegmentDist(const Vector2D& p, const Vector2D& a, const Vector2D& b) {
  const Vector2D ab = b - a;
  const double len2 = ab.SquaredLength();
  if (len2 <= 1e-12) return p.Dist(a);
  const double t = std::clamp((p - a).Dot(ab) / len2, 0.0, 1.0);
  return p.Dist(a + ab * t);
}

// Frozen cycles assumed for an opponent seen tackling (as
// InterceptEstimator::Options::seen_tackling_frozen).
constexpr int kTacklingFrozen = 5;

}  // namespace

InterceptPlayer ToInterceptPlayer(const PlayerSnap& p, bool ours) {
  InterceptPlayer ip;
  ip.body = {p.pos, p.vel, p.body};
  ip.type_id = p.type_id;
  ip.goalie = p.goalie;
  ip.ours = ours;
  ip.frozen = p.tackling ? kTacklingFrozen : 0;
  return ip;
}

OpponentReach FirstOpponentReach(const ChainModels& models, const PredictState& state,
                                 const BallKinematics& ball, int horizon) {
  OpponentReach best;
  horizon = std::clamp(horizon, 0, ChainModels::kMaxCycles);
  const Vector2D end = models.ball().FuturePos(ball.pos, ball.vel, horizon);
  const double ball_decay = models.ball().decay();
  for (int i = 0; i < state.num_opponents; ++i) {
    const PlayerSnap& o = state.opponents[static_cast<size_t>(i)];
    const TypeModels& tm = models.type(o.type_id);
    // A stale opponent reaches the ball stale_cycles sooner than its
    // position shows: it may look up to that many cycles further ahead.
    const int stale = std::clamp(o.stale_cycles, 0, ChainModels::kMaxCycles);
    const int look = std::min(horizon + stale, ChainModels::kMaxCycles);
    auto reach_at = [&](int n) {
      return tm.dash_reach[static_cast<size_t>(std::min(n, ChainModels::kMaxCycles))];
    };
    const double control = o.goalie ? std::max(tm.type.kickable_area, tm.type.max_catchable_dist)
                                    : tm.type.kickable_area;
    const double pdecay = tm.type.player_decay;
    // Coarse bound: the whole segment is out of the opponent's reach.
    const double drift = o.vel.Length() / std::max(1e-6, 1.0 - pdecay);
    const double reach = reach_at(horizon + stale) + drift + control + 0.01;
    if (SegmentDist(o.pos, ball.pos, end) > reach) continue;
    // Fine bound, cycle by cycle without square roots: the estimator's own
    // quick test (distance from the drift position minus the control
    // radius beyond the dash reach of the cycles left).
    const int frozen = o.tackling ? kTacklingFrozen : 0;
    Vector2D bpos = ball.pos, bvel = ball.vel, ipos = o.pos, ivel = o.vel;
    bool maybe = false;
    int first = 0;
    for (int n = 0; n <= horizon && !maybe; ++n) {
      first = n;
      if (n > 0) {
        bpos += bvel;
        bvel *= ball_decay;
        ipos += ivel;
        ivel *= pdecay;
      }
      const int avail = std::max(0, n - frozen) + stale;
      const double r = control + reach_at(avail) + 0.01;
      maybe = bpos.SquaredDist(ipos) <= r * r;
    }
    if (!maybe) continue;
    const InterceptResult res = models.intercept(look).Estimate(ToInterceptPlayer(o, false), ball);
    int cycles = InterceptResult::kNever;
    if (res.cycles <= look) {
      cycles = stale > 0 ? std::max(first, res.cycles - stale) : res.cycles;
    } else if (stale > 0) {
      // Out of reach from where it was seen, but it may be nearer: the
      // first cycle the ball comes within its inflated dash reach.
      cycles = first;
    }
    if (cycles <= horizon && cycles < best.cycles) {
      best.cycles = cycles;
      best.index = i;
    }
  }
  return best;
}

int CyclesToPoint(const ChainModels& models, const PlayerSnap& player, bool ours,
                  const Vector2D& point) {
  return models.intercept().Estimate(ToInterceptPlayer(player, ours), {point, Vector2D()}).cycles;
}

double OneKickSpeed(const ChainModels& models, const PredictState& state, const PlayerSnap& kicker,
                    double dir) {
  const TypeModels& tm = models.type(kicker.type_id);
  if (!state.exact) return tm.typical_one_kick_speed;
  KickGeometry g;
  g.player_pos = kicker.pos;
  g.body = kicker.body;
  g.ball_pos = state.ball_pos;
  g.ball_vel = state.ball_vel;
  const OneKickResult r = tm.kick.BestOneKick(g, dir);
  return r.possible ? r.speed : 0.0;
}

int KickCountFor(double speed, double one_kick_speed, double speed_max) {
  if (speed > speed_max + 1e-9) return 0;
  if (speed <= one_kick_speed + 1e-9) return 1;
  return speed > 2.5 ? 3 : 2;
}

}  // namespace ss2d::chain
