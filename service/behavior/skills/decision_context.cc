#include "service/behavior/skills/decision_context.h"

#include <algorithm>
#include <limits>

namespace ss2d {
namespace {

// Frozen cycles assumed for a player seen tackling: half of tackle_cycles
// (10), as InterceptEstimator::Options::seen_tackling_frozen.
constexpr int kSeenTacklingFrozen = 5;

}  // namespace

DecisionContext::DecisionContext(const WorldState& world, const SkillModels& models)
    : world_(world), models_(models), intercept_(models.intercept().Build(world)) {
  kickable_ = world.self.pos.Dist(world.ball.pos) <= type().kickable_area;
}

int DecisionContext::HalfCyclesLeft() const {
  const int half = sp().half_time_cycles;
  if (half <= 0) return -1;
  return half - std::max(0, world_.cycle) % half;
}

BodyKinematics DecisionContext::SelfBody() const {
  return {world_.self.pos, world_.self.vel, world_.self.body};
}

StaminaState DecisionContext::SelfStamina() const {
  return {world_.self.stamina, world_.self.effort, world_.self.recovery,
          world_.self.stamina_capacity};
}

InterceptPlayer DecisionContext::AsInterceptPlayer(const PlayerState& p) const {
  InterceptPlayer ip;
  ip.body = {p.pos, p.vel, p.body};
  ip.type_id = p.type_id;
  ip.goalie = p.goalie;
  ip.ours = p.ours;
  ip.frozen = p.tackling ? kSeenTacklingFrozen : 0;
  return ip;
}

std::vector<Vector2D> DecisionContext::OpponentsNear(const Vector2D& center, double radius) const {
  std::vector<Vector2D> out;
  for (const PlayerState& o : world_.opponents) {
    if (o.pos.Dist(center) <= radius) out.push_back(o.pos + o.vel);
  }
  return out;
}

const PlayerState* DecisionContext::NearestOpponent(const Vector2D& p) const {
  const PlayerState* best = nullptr;
  double best_d = std::numeric_limits<double>::max();
  for (const PlayerState& o : world_.opponents) {
    const double d = o.pos.Dist(p);
    if (d < best_d) {
      best_d = d;
      best = &o;
    }
  }
  return best;
}

const PlayerState* DecisionContext::Teammate(int unum) const {
  for (const PlayerState& t : world_.teammates) {
    if (t.unum == unum) return &t;
  }
  return nullptr;
}

int DecisionContext::TeammateCycles(size_t i, double staleness_factor) const {
  const auto& tm = intercept_.teammates();
  if (i >= tm.size() || i >= world_.teammates.size() || !tm[i].reachable()) {
    return InterceptResult::kNever;
  }
  const int stale =
      static_cast<int>(staleness_factor * std::min(world_.teammates[i].pos_count, 10));
  return tm[i].cycles + stale;
}

Vector2D DecisionContext::TheirBallPoint() const {
  const int f = intercept_.fastest_opponent();
  if (f >= 0 && static_cast<size_t>(f) < intercept_.opponents().size() &&
      intercept_.opponents()[static_cast<size_t>(f)].reachable()) {
    return intercept_.opponents()[static_cast<size_t>(f)].ball_pos;
  }
  return world_.ball.pos;
}

int DecisionContext::OurCycles() const {
  return std::min(intercept_.self_cycles(), intercept_.teammate_cycles());
}

}  // namespace ss2d
