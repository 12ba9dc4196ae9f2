#include "service/chain/predict_state.h"

#include <algorithm>
#include <cmath>

namespace ss2d::chain {
namespace {

// `staleness_factor` > 0: the snap's stale_cycles from the player's
// pos_count (capped at 10 cycles).
PlayerSnap Snap(const PlayerState& p, double staleness_factor) {
  PlayerSnap s;
  if (staleness_factor > 0.0) {
    s.stale_cycles = static_cast<int>(staleness_factor * std::min(p.pos_count, 10));
  }
  s.unum = p.unum;
  s.type_id = p.type_id;
  s.goalie = p.goalie;
  s.tackling = p.tackling;
  s.pos = p.pos;
  s.vel = p.vel;
  s.body = p.body;
  return s;
}

// Copies up to `cap` of `players` into `out`, nearest to `ball` first when
// there are more than `cap` (otherwise in their original order).
template <size_t N>
int CopyPlayers(const std::vector<PlayerState>& players, const Vector2D& ball, int cap,
                std::array<PlayerSnap, N>* out, int start, double staleness_factor) {
  const int room = cap - start;
  if (static_cast<int>(players.size()) <= room) {
    int n = start;
    for (const PlayerState& p : players)
      (*out)[static_cast<size_t>(n++)] = Snap(p, staleness_factor);
    return n;
  }
  std::vector<const PlayerState*> sorted;
  sorted.reserve(players.size());
  for (const PlayerState& p : players) sorted.push_back(&p);
  std::stable_sort(sorted.begin(), sorted.end(), [&](const PlayerState* a, const PlayerState* b) {
    return a->pos.SquaredDist(ball) < b->pos.SquaredDist(ball);
  });
  int n = start;
  for (int i = 0; i < room; ++i)
    (*out)[static_cast<size_t>(n++)] = Snap(*sorted[static_cast<size_t>(i)], staleness_factor);
  return n;
}

}  // namespace

PredictState PredictState::FromWorld(const WorldState& world, const ChainModels& models,
                                     double staleness_factor) {
  PredictState s;
  s.ball_pos = world.ball.pos;
  s.ball_vel = world.ball.vel;
  s.self_unum = world.self.unum;
  s.exact = true;

  PlayerSnap self;
  self.unum = world.self.unum;
  self.type_id = world.self.type_id;
  self.goalie = world.self.goalie;
  self.tackling = world.self.tackle_expires > 0;
  self.pos = world.self.pos;
  self.vel = world.self.vel;
  self.body = world.self.body;
  s.teammates[0] = self;
  s.num_teammates = CopyPlayers(world.teammates, s.ball_pos, kMaxTeammates, &s.teammates, 1, 0.0);
  s.num_opponents = CopyPlayers(world.opponents, s.ball_pos, kMaxOpponents, &s.opponents, 0,
                                world.from_fullstate ? 0.0 : staleness_factor);
  const double self_kickable = models.type(self.type_id).type.kickable_area;
  if (self.pos.Dist(s.ball_pos) <= self_kickable) {
    s.holder_unum = self.unum;
  } else {
    double best = 1e9;
    for (int i = 1; i < s.num_teammates; ++i) {
      const PlayerSnap& t = s.teammates[static_cast<size_t>(i)];
      const double d = t.pos.Dist(s.ball_pos);
      if (t.unum > 0 && d <= models.type(t.type_id).type.kickable_area && d < best) {
        best = d;
        s.holder_unum = t.unum;
      }
    }
  }
  s.UpdateOffsideLine();
  return s;
}

const PlayerSnap* PredictState::FindTeammate(int unum) const {
  if (unum <= 0) return nullptr;
  for (int i = 0; i < num_teammates; ++i) {
    if (teammates[static_cast<size_t>(i)].unum == unum) return &teammates[static_cast<size_t>(i)];
  }
  return nullptr;
}

PlayerSnap* PredictState::FindTeammate(int unum) {
  return const_cast<PlayerSnap*>(static_cast<const PredictState*>(this)->FindTeammate(unum));
}

void PredictState::UpdateOffsideLine() {
  double first = -1e9, second = -1e9;
  for (int i = 0; i < num_opponents; ++i) {
    const double x = opponents[static_cast<size_t>(i)].pos.x;
    if (x > first) {
      second = first;
      first = x;
    } else if (x > second) {
      second = x;
    }
  }
  offside_line_x = std::max({0.0, ball_pos.x, second});
}

SimpleOpponentPredictor::SimpleOpponentPredictor(const ChainModels& models)
    : SimpleOpponentPredictor(models, Options()) {}

SimpleOpponentPredictor::SimpleOpponentPredictor(const ChainModels& models, const Options& options)
    : models_(models), options_(options) {}

void SimpleOpponentPredictor::Predict(const PredictState& parent, const CooperativeAction& action,
                                      PredictState* child) const {
  (void)parent;
  if (options_.mode == Mode::kStay) return;
  const Vector2D ball = child->ball_pos;
  const int n = child->num_opponents;
  const double cycles = static_cast<double>(action.duration_cycles);
  // Rank by distance to the new ball position (stable for ties: index).
  std::array<int, kMaxOpponents> order{};
  for (int i = 0; i < n; ++i) order[static_cast<size_t>(i)] = i;
  std::stable_sort(order.begin(), order.begin() + n, [&](int a, int b) {
    return child->opponents[static_cast<size_t>(a)].pos.SquaredDist(ball) <
           child->opponents[static_cast<size_t>(b)].pos.SquaredDist(ball);
  });
  for (int rank = 0; rank < n; ++rank) {
    PlayerSnap& o = child->opponents[static_cast<size_t>(order[static_cast<size_t>(rank)])];
    const double speed = models_.type(o.type_id).type.real_speed_max *
                         (rank < options_.max_chasers ? 1.0 : options_.follow_factor);
    const Vector2D to_ball = ball - o.pos;
    const double dist = to_ball.Length();
    const double move = std::min(speed * cycles, std::max(0.0, dist - options_.stop_distance));
    if (move > 0.0) o.pos += to_ball * (move / dist);
    o.vel = Vector2D();
    if (dist > 1e-9) o.body = (ball - o.pos).Angle();
    o.tackling = false;
  }
}

void PredictAfter(const PredictState& parent, const CooperativeAction& action,
                  const OpponentPredictor& predictor, PredictState* child) {
  *child = parent;
  child->exact = false;
  child->spent_cycles = parent.spent_cycles + action.duration_cycles;
  child->ball_vel = Vector2D();
  switch (action.kind) {
    case ActionKind::kPass:
    case ActionKind::kCross:
    case ActionKind::kDribble: {
      child->ball_pos = action.target;
      child->holder_unum = action.receiver_unum;
      if (PlayerSnap* r = child->FindTeammate(action.receiver_unum)) {
        r->pos = action.target;
        r->vel = Vector2D();
        r->body = action.kind == ActionKind::kDribble ? action.dash_dir : action.BallDir();
        r->tackling = false;
      }
      break;
    }
    case ActionKind::kShoot:
      child->ball_pos = action.target;
      child->holder_unum = 0;
      child->goal_scored = true;
      break;
    case ActionKind::kClear:
      child->ball_pos = action.target;
      child->holder_unum = 0;
      break;
    case ActionKind::kHold:
      break;
  }
  predictor.Predict(parent, action, child);
  child->UpdateOffsideLine();
}

}  // namespace ss2d::chain
