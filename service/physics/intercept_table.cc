#include "service/physics/intercept_table.h"

#include <algorithm>
#include <cmath>

#include "service/physics/tackle_and_catch.h"

namespace ss2d {
namespace {

InterceptResult Reached(int cycles, int turns, int dashes, const Vector2D& ball_pos) {
  InterceptResult r;
  r.cycles = cycles;
  r.turn_cycles = turns;
  r.dash_cycles = dashes;
  r.ball_pos = ball_pos;
  return r;
}

int MinCycles(const std::vector<InterceptResult>& v) {
  int best = InterceptResult::kNever;
  for (const InterceptResult& r : v) best = std::min(best, r.cycles);
  return best;
}

int Fastest(const std::vector<InterceptResult>& v) {
  int idx = -1;
  for (size_t i = 0; i < v.size(); ++i) {
    if (v[i].reachable() && (idx < 0 || v[i].cycles < v[static_cast<size_t>(idx)].cycles)) {
      idx = static_cast<int>(i);
    }
  }
  return idx;
}

}  // namespace

int InterceptTable::teammate_cycles() const { return MinCycles(teammates_); }
int InterceptTable::opponent_cycles() const { return MinCycles(opponents_); }

InterceptEstimator::InterceptEstimator(const MatchParams& params)
    : InterceptEstimator(params, Options()) {}

InterceptEstimator::InterceptEstimator(const MatchParams& params, const Options& options)
    : sp_(params.server), options_(options), ball_(params.server) {
  std::vector<PlayerType> types = params.types;
  if (types.empty()) types.push_back(PlayerType{}.Derive(sp_));
  const PlayerModel probe(sp_, types[0]);
  const double back_rate = probe.DashDirRate(180.0);
  for (const PlayerType& t : types) {
    TypeTables tt;
    tt.type = t;
    tt.forward = DashTable(t, t.effort_max, 1.0);
    tt.back = DashTable(t, t.effort_max, back_rate);
    if (options_.allow_angled_dash) {
      for (double a = kAngledStep; a <= options_.side_dash_max_angle + 1e-9; a += kAngledStep) {
        tt.angled.push_back(DashTable(t, t.effort_max, probe.DashDirRate(a)));
      }
    }
    tt.kickable = t.player_size + sp_.ball_size + t.kickable_margin;
    tt.catchable = ReliableCatchDistance(sp_, t);
    types_.push_back(std::move(tt));
  }
}

std::vector<double> InterceptEstimator::DashTable(const PlayerType& type, double effort,
                                                  double dir_rate) const {
  // Full-power dashes from rest along one direction (PlayerModel::Step).
  std::vector<double> table(static_cast<size_t>(options_.max_cycles) + 1, 0.0);
  const double accel =
      std::min(sp_.max_dash_power * type.dash_power_rate * effort * dir_rate, sp_.player_accel_max);
  double speed = 0.0;
  double dist = 0.0;
  for (size_t m = 1; m < table.size(); ++m) {
    speed = std::min(speed + accel, type.player_speed_max);
    dist += speed;
    speed *= type.player_decay;
    table[m] = dist;
  }
  return table;
}

const InterceptEstimator::TypeTables& InterceptEstimator::Tables(int type_id) const {
  if (type_id >= 0 && static_cast<size_t>(type_id) < types_.size()) {
    return types_[static_cast<size_t>(type_id)];
  }
  return types_[0];
}

bool InterceptEstimator::InOwnPenaltyArea(const Vector2D& p, bool ours) const {
  const double x_edge = sp_.pitch_length * 0.5 - sp_.penalty_area_length;
  const double half_w = sp_.penalty_area_width * 0.5;
  if (std::fabs(p.y) > half_w) return false;
  const double half_l = sp_.pitch_length * 0.5;
  return ours ? (p.x <= -x_edge && p.x >= -half_l) : (p.x >= x_edge && p.x <= half_l);
}

InterceptResult InterceptEstimator::Estimate(const InterceptPlayer& player,
                                             const BallKinematics& ball) const {
  const TypeTables& tt = Tables(player.type_id);
  const bool own_effort =
      player.effort > 0.0 && std::fabs(player.effort - tt.type.effort_max) > 1e-6;
  std::vector<double> own_forward;
  if (own_effort) own_forward = DashTable(tt.type, player.effort, 1.0);
  const std::vector<double>& forward = own_effort ? own_forward : tt.forward;
  const std::vector<double>& back = tt.back;

  const double pdecay = tt.type.player_decay;
  const double speed0 = player.body.vel.Length();
  Vector2D bpos = ball.pos;
  Vector2D bvel = ball.vel;
  Vector2D ipos = player.body.pos;  // the player's drift position
  Vector2D ivel = player.body.vel;

  InterceptResult res;
  // PlayerModel::MaxTurn without building a model per call.
  auto max_turn = [&](double speed) {
    return sp_.max_moment / (1.0 + tt.type.inertia_moment * speed);
  };
  // The reach shape around the player in its body frame (x ahead, y
  // sideways): the largest x offset of the ball at lateral offset |y|
  // (negative: out of reach), and the largest |y|. Control: a circle of
  // radius r. Tackle: (x/L)^e + (y/W)^e <= 1 - p with the ball ahead.
  const double tackle_p =
      player.tackle_probability >= 0.0 ? player.tackle_probability : options_.tackle_probability;
  const double tackle_e = sp_.tackle_exponent;
  const double tackle_budget = 1.0 - tackle_p;
  const double tackle_w = sp_.tackle_width * std::pow(std::max(0.0, tackle_budget), 1.0 / tackle_e);
  auto tackle_x = [&](double y) {
    const double rest = tackle_budget - std::pow(std::fabs(y) / sp_.tackle_width, tackle_e);
    return rest <= 0.0 ? -1.0 : sp_.tackle_dist * std::pow(rest, 1.0 / tackle_e);
  };
  // Tries k turns then dashes along (body or body + 180): `diff` is the
  // angle to turn to face the target, `table` the dash distances.
  double margin = 0.0;
  auto try_dir = [&](double diff, double dist, double y_max, auto x_reach,
                     const std::vector<double>& table, int avail, int max_dash, int& turns,
                     int& dashes) {
    const double tol = y_max >= dist ? 180.0 : RadToDeg(std::asin(y_max / dist));
    int k = 0;
    double turned = 0.0;
    double s = speed0;
    while (diff - turned > tol && k < avail) {
      turned += max_turn(s);
      s *= pdecay;
      ++k;
    }
    if (diff - turned > tol) return false;
    for (int extra = 0; extra < 2 && k + extra <= avail; ++extra) {
      if (extra == 1) turned += max_turn(s);
      const double rest = DegToRad(std::max(0.0, diff - turned));
      const double x = dist * std::cos(rest);
      const double y = dist * std::sin(rest);
      const double reach = x_reach(y);
      if (reach < 0.0) continue;
      const double need = x - reach;
      const int m_avail = std::min(avail - k - extra, max_dash);
      if (table[static_cast<size_t>(m_avail)] >= need) {
        int m = 0;
        while (table[static_cast<size_t>(m)] < need) ++m;
        turns = k + extra;
        dashes = m;
        margin = table[static_cast<size_t>(m_avail)] - need;
        return true;
      }
    }
    return false;
  };

  for (int n = 0; n <= options_.max_cycles; ++n) {
    if (n > 0) {
      bpos += bvel;
      bvel *= ball_.decay();
      ipos += ivel;
      ivel *= pdecay;
    }
    double r = tt.kickable;
    if (player.goalie && options_.use_catch_area && InOwnPenaltyArea(bpos, player.ours)) {
      r = std::max(r, tt.catchable);
    }
    r = std::max(0.0, r - options_.control_buffer);
    const Vector2D rel = bpos - ipos;
    const double dist = rel.Length();
    if (dist <= r) {
      res.cycles = n;
      res.ball_pos = bpos;
      res.margin = r - dist;
      return res;
    }
    const int avail = n - std::max(0, player.frozen);
    const bool tackling = tackle_p > 0.0 && tackle_budget > 0.0;
    if (tackling && avail >= 0 &&
        TackleSuccessProbability(sp_, ipos, player.body.body, bpos) >= tackle_p) {
      res = InterceptResult{};
      res.cycles = n;
      res.ball_pos = bpos;
      res.by_tackle = true;
      res.margin = std::max(0.0, tackle_x(0.0) - dist);
      return res;
    }
    const double reach_max = tackling ? std::max(r, sp_.tackle_dist) : r;
    if (avail <= 0 || dist - reach_max > forward[static_cast<size_t>(avail)]) continue;
    const double signed_diff = AngleDiff(rel.Angle(), player.body.body);
    const double diff = std::fabs(signed_diff);
    const auto circle = [r](double y) {
      return std::fabs(y) > r ? -1.0 : std::sqrt(r * r - y * y);
    };
    int turns = 0, dashes = 0;
    if (try_dir(diff, dist, r, circle, forward, avail, avail, turns, dashes)) {
      res = Reached(n, turns, dashes, bpos);
      res.margin = margin;
      return res;
    }
    if (!tt.angled.empty() && diff > 0.5 && diff <= options_.side_dash_max_angle) {
      // An angled dash straight at the ball without turning; the table of
      // the next larger angle step (a lower rate) keeps it a lower bound.
      const size_t i = std::min(tt.angled.size() - 1,
                                static_cast<size_t>(std::ceil(diff / kAngledStep - 1e-9)) - 1);
      const std::vector<double>& table = tt.angled[i];
      if (table[static_cast<size_t>(avail)] >= dist - r) {
        int m = 0;
        while (table[static_cast<size_t>(m)] < dist - r) ++m;
        res = InterceptResult{};
        res.cycles = n;
        res.dash_cycles = m;
        res.ball_pos = bpos;
        res.dash_dir = signed_diff;
        res.margin = table[static_cast<size_t>(avail)] - (dist - r);
        return res;
      }
    }
    if (tackling && try_dir(diff, dist, tackle_w, tackle_x, forward, avail, avail, turns, dashes)) {
      res = Reached(n, turns, dashes, bpos);
      res.by_tackle = true;
      res.margin = margin;
      return res;
    }
    if (options_.allow_back_dash && try_dir(180.0 - diff, dist, r, circle, back, avail,
                                            options_.max_back_dash_cycles, turns, dashes)) {
      res = Reached(n, turns, dashes, bpos);
      res.back_dash = true;
      res.margin = margin;
      return res;
    }
  }
  return res;
}

InterceptPlayer SelfInterceptPlayer(const WorldState& world) {
  InterceptPlayer p;
  p.body = {world.self.pos, world.self.vel, world.self.body};
  p.type_id = world.self.type_id;
  p.goalie = world.self.goalie;
  p.ours = true;
  p.effort = world.self.effort;
  p.frozen = std::max(world.self.tackle_expires, world.self.foul_charged);
  return p;
}

InterceptTable InterceptEstimator::Build(const WorldState& world) const {
  InterceptTable table;
  BallKinematics ball{world.ball.pos, world.ball.vel};
  table.self_ = Estimate(SelfInterceptPlayer(world), ball);
  auto one = [&](const PlayerState& s) {
    InterceptPlayer p;
    p.body = {s.pos, s.vel, s.body};
    p.type_id = s.type_id;
    p.goalie = s.goalie;
    p.ours = s.ours;
    p.frozen = s.tackling ? options_.seen_tackling_frozen : 0;
    return Estimate(p, ball);
  };
  table.teammates_.reserve(world.teammates.size());
  for (const PlayerState& s : world.teammates) table.teammates_.push_back(one(s));
  table.opponents_.reserve(world.opponents.size());
  for (const PlayerState& s : world.opponents) table.opponents_.push_back(one(s));
  table.fastest_teammate_ = Fastest(table.teammates_);
  table.fastest_opponent_ = Fastest(table.opponents_);
  return table;
}

}  // namespace ss2d
