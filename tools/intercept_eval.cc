#include "tools/intercept_eval.h"

#include <cmath>

#include "absl/strings/str_format.h"
#include "service/physics/intercept_table.h"
#include "service/physics/tackle_and_catch.h"

namespace ss2d {
namespace intercept_eval {
namespace {

void Set(const std::map<std::string, double>& m, const char* key, double* v) {
  auto it = m.find(key);
  if (it != m.end()) *v = it->second;
}

double Dist(double ax, double ay, double bx, double by) { return std::hypot(ax - bx, ay - by); }

bool InOwnPenaltyArea(const ServerParam& sp, const rcg::Player& p, double bx, double by) {
  const double goal_x = p.side == 'l' ? -sp.pitch_length / 2 : sp.pitch_length / 2;
  return std::abs(bx - goal_x) <= sp.penalty_area_length &&
         std::abs(by) <= sp.penalty_area_width / 2;
}

// Whether `p` controls the ball of `show` (kickable, or catchable goalie).
bool Controls(const MatchParams& params, const rcg::Player& p, const rcg::Ball& b) {
  if (!p.on_field()) return false;
  const PlayerType& t = params.Type(p.type);
  const double d = Dist(p.x, p.y, b.x, b.y);
  if (d <= t.kickable_area) return true;
  return p.goalie() && d <= t.max_catchable_dist && InOwnPenaltyArea(params.server, p, b.x, b.y);
}

// A player of `cur` whose kick/tackle/catch counter rose since `prev`
// and who could touch `prev`'s ball (see the header); `touch` gets how.
const rcg::Player* Kicker(const MatchParams& params, const rcg::Show& prev, const rcg::Show& cur,
                          bool legacy, Touch* touch) {
  const rcg::Player* best = nullptr;
  double best_d = 1e18;
  for (const rcg::Player& p : cur.players) {
    const rcg::Player* q = prev.Find(p.side, p.unum);
    if (q == nullptr) continue;
    const bool kicked = p.kick_count > q->kick_count;
    const bool tackled = p.tackle_count > q->tackle_count;
    const bool caught = p.catch_count > q->catch_count;
    if (!kicked && !tackled && !caught) continue;
    Touch how = kicked ? Touch::kKick : tackled ? Touch::kTackle : Touch::kCatch;
    if (legacy) {
      if (touch != nullptr) *touch = how;
      return &p;
    }
    const PlayerType& t = params.Type(q->type);
    const double d = Dist(q->x, q->y, prev.ball.x, prev.ball.y);
    bool can = false;
    if (kicked) can = d <= t.kickable_area + 1e-6;
    if (!can && tackled) {
      can = TackleSuccessProbability(params.server, Vector2D(q->x, q->y), q->body,
                                     Vector2D(prev.ball.x, prev.ball.y)) > 0.0;
      if (can) how = Touch::kTackle;
    }
    if (!can && caught) {
      can = d <= t.max_catchable_dist + 1e-6;
      if (can) how = Touch::kCatch;
    }
    if (can && d < best_d) {
      best = &p;
      best_d = d;
      if (touch != nullptr) *touch = how;
    }
  }
  return best;
}

bool BallDeflected(const ServerParam& sp, const rcg::Show& prev, const rcg::Show& cur) {
  return Dist(cur.ball.vx, cur.ball.vy, prev.ball.vx * sp.ball_decay,
              prev.ball.vy * sp.ball_decay) > 1e-3;
}

}  // namespace

MatchParams ParamsFromLog(const rcg::Log& log) {
  MatchParams params;
  for (const auto& m : log.player_types) {
    PlayerType t;
    double id = static_cast<double>(params.types.size());
    Set(m, "id", &id);
    t.id = static_cast<int>(id);
    Set(m, "player_speed_max", &t.player_speed_max);
    Set(m, "stamina_inc_max", &t.stamina_inc_max);
    Set(m, "player_decay", &t.player_decay);
    Set(m, "inertia_moment", &t.inertia_moment);
    Set(m, "dash_power_rate", &t.dash_power_rate);
    Set(m, "player_size", &t.player_size);
    Set(m, "kickable_margin", &t.kickable_margin);
    Set(m, "kick_rand", &t.kick_rand);
    Set(m, "extra_stamina", &t.extra_stamina);
    Set(m, "effort_max", &t.effort_max);
    Set(m, "effort_min", &t.effort_min);
    Set(m, "kick_power_rate", &t.kick_power_rate);
    Set(m, "foul_detect_probability", &t.foul_detect_probability);
    Set(m, "catchable_area_l_stretch", &t.catchable_area_l_stretch);
    params.types.push_back(t.Derive(params.server));
  }
  if (params.types.empty()) params.types.push_back(PlayerType{}.Derive(params.server));
  return params;
}

const char* TouchName(Touch t) {
  switch (t) {
    case Touch::kKickable:
      return "kickable";
    case Touch::kKick:
      return "kick";
    case Touch::kTackle:
      return "tackle";
    case Touch::kCatch:
      return "catch";
  }
  return "?";
}

Result Evaluate(const rcg::Log& log, const MatchParams& params, const EvalOptions& options) {
  Result r;
  const int horizon = options.horizon;
  const bool legacy = options.legacy_attribution;
  const InterceptEstimator estimator(params, options.estimator);
  const ServerParam& sp = params.server;
  for (size_t i = 1; i < log.shows.size(); ++i) {
    const rcg::Show& prev = log.shows[i - 1];
    const rcg::Show& cur = log.shows[i];
    if (cur.play_mode != "play_on" || prev.play_mode != "play_on" || cur.cycle != prev.cycle + 1) {
      continue;
    }
    const rcg::Player* kicker = Kicker(params, prev, cur, legacy, nullptr);
    if (kicker == nullptr || !BallDeflected(sp, prev, cur)) continue;
    ++r.kicks;
    bool free = true;
    for (const rcg::Player& p : cur.players) free = free && !Controls(params, p, cur.ball);
    if (!free) {
      ++r.not_free;
      continue;
    }
    // Prediction from the true state of show i.
    Event e;
    e.cycle = cur.cycle;
    e.kicker_side = kicker->side;
    e.kicker_unum = kicker->unum;
    const BallKinematics ball{Vector2D(cur.ball.x, cur.ball.y), Vector2D(cur.ball.vx, cur.ball.vy)};
    std::vector<int> cycles(cur.players.size(), InterceptResult::kNever);
    std::vector<bool> by_tackle(cur.players.size(), false);
    std::vector<double> margin(cur.players.size(), 0.0);
    std::vector<InterceptPlayer> players(cur.players.size());
    int best = -1;
    double best_d = 0.0;
    for (size_t k = 0; k < cur.players.size(); ++k) {
      const rcg::Player& p = cur.players[k];
      if (!p.on_field()) continue;
      InterceptPlayer ip;
      ip.body = {Vector2D(p.x, p.y), Vector2D(p.vx, p.vy), p.body};
      ip.type_id = p.type;
      ip.goalie = p.goalie();
      ip.ours = p.side == 'l';
      if ((p.state & (rcg::kStateTackle | rcg::kStateFoulCharged)) != 0) ip.frozen = 5;

      players[k] = ip;
      const InterceptResult est = estimator.Estimate(ip, ball);
      cycles[k] = est.cycles;
      by_tackle[k] = est.by_tackle;
      margin[k] = est.margin;
      // Ties: the larger margin (EvalOptions::tie_by_margin), else the
      // nearer player.
      const double d = options.tie_by_margin ? -margin[k] : Dist(p.x, p.y, cur.ball.x, cur.ball.y);
      if (best < 0 || cycles[k] < cycles[static_cast<size_t>(best)] ||
          (cycles[k] == cycles[static_cast<size_t>(best)] && d < best_d)) {
        best = static_cast<int>(k);
        best_d = d;
      }
    }
    if (best < 0) continue;
    // The tackle team's policy: tackle only when the other team would get
    // the ball first; then its earliest tackle before that cycle wins.
    if (options.tackle_team_side != 0 &&
        cur.players[static_cast<size_t>(best)].side != options.tackle_team_side) {
      const int theirs = cycles[static_cast<size_t>(best)];
      const double own_x = options.tackle_team_side == 'l' ? cur.ball.x : -cur.ball.x;
      const double p_need = own_x < options.team_danger_x ? options.team_tackle_probability_danger
                                                          : options.team_tackle_probability;
      int tackler = -1;
      int tackle_cycles = theirs;
      for (size_t k = 0; k < cur.players.size(); ++k) {
        const rcg::Player& p = cur.players[k];
        if (!p.on_field() || p.side != options.tackle_team_side) continue;
        InterceptPlayer ip = players[k];
        ip.tackle_probability = p_need;
        const InterceptResult est = estimator.Estimate(ip, ball);
        if (est.by_tackle && est.cycles < tackle_cycles &&
            est.cycles <= options.team_tackle_max_cycles) {
          tackler = static_cast<int>(k);
          tackle_cycles = est.cycles;
        }
      }
      if (tackler >= 0) {
        best = tackler;
        cycles[static_cast<size_t>(best)] = tackle_cycles;
        by_tackle[static_cast<size_t>(best)] = true;
      }
    }
    const rcg::Player& bp = cur.players[static_cast<size_t>(best)];
    e.predicted_side = bp.side;
    e.predicted_unum = bp.unum;
    e.predicted_cycles = cycles[static_cast<size_t>(best)];
    e.predicted_by_tackle = by_tackle[static_cast<size_t>(best)];
    e.tied = 0;
    for (int c : cycles) e.tied += c == e.predicted_cycles ? 1 : 0;
    // What happened.
    const rcg::Player* actual = nullptr;
    Touch touch = Touch::kKickable;
    bool out = false;
    size_t j = i + 1;
    for (; j < log.shows.size() && static_cast<int>(j - i) <= horizon; ++j) {
      const rcg::Show& s = log.shows[j];
      const rcg::Show& sp_prev = log.shows[j - 1];
      if (s.play_mode != "play_on" || s.cycle != sp_prev.cycle + 1) {
        out = true;
        break;
      }
      // Kicks/tackles of step j-1 -> j were executed on show j-1's ball.
      if (const rcg::Player* k = Kicker(params, sp_prev, s, legacy, &touch);
          k != nullptr && BallDeflected(sp, sp_prev, s)) {
        actual = sp_prev.Find(k->side, k->unum);
        --j;
        break;
      }
      double nearest = 1e18;
      for (const rcg::Player& p : s.players) {
        if (!Controls(params, p, s.ball)) continue;
        const double d = Dist(p.x, p.y, s.ball.x, s.ball.y);
        if (d < nearest) {
          nearest = d;
          actual = &p;
          touch = Touch::kKickable;
        }
      }
      if (actual != nullptr) break;
    }
    if (actual == nullptr) {
      (out ? r.out_of_play : r.unresolved) += 1;
      continue;
    }
    e.actual_side = actual->side;
    e.actual_unum = actual->unum;
    e.actual_cycles = static_cast<int>(j - i);
    e.touch = touch;
    {
      const rcg::Show& ts = log.shows[j < log.shows.size() ? j : log.shows.size() - 1];
      const rcg::Player* tp = ts.Find(actual->side, actual->unum);
      if (tp != nullptr) e.touch_dist = Dist(tp->x, tp->y, ts.ball.x, ts.ball.y);
    }
    for (size_t k = 0; k < cur.players.size(); ++k) {
      if (cur.players[k].side == actual->side && cur.players[k].unum == actual->unum) {
        e.actual_predicted_cycles = cycles[k];
      }
    }
    r.correct += e.correct() ? 1 : 0;
    r.team_correct += e.team_correct() ? 1 : 0;
    r.exact_cycles += e.actual_predicted_cycles == e.actual_cycles ? 1 : 0;
    r.not_too_slow += e.actual_predicted_cycles <= e.actual_cycles ? 1 : 0;
    r.near_fastest += e.actual_predicted_cycles <= e.predicted_cycles + 1 ? 1 : 0;
    if (!e.correct()) {
      if (e.actual_predicted_cycles > e.actual_cycles) {
        ++r.miss_model_slow;
        ++r.miss_slow_by_touch[static_cast<int>(e.touch)];
      } else if (e.actual_predicted_cycles == e.predicted_cycles) {
        ++r.miss_tie;
      } else {
        ++r.miss_not_taken;
        if (e.predicted_side == 'l') ++r.miss_not_taken_ours;
      }
    }
    r.events.push_back(e);
  }
  return r;
}

std::string ResultText(const Result& r, bool list_misses, bool list_all) {
  std::string out;
  const double n = static_cast<double>(r.events.size());
  const auto pct = [n](int k) { return n > 0 ? 100.0 * k / n : 0.0; };
  absl::StrAppendFormat(&out,
                        "kicks in play_on: %d; ball still controlled: %d; excluded: %d out of play "
                        "first, %d unresolved\n",
                        r.kicks, r.not_free, r.out_of_play, r.unresolved);
  absl::StrAppendFormat(&out,
                        "free-ball events scored: %d\n"
                        "  first player correct: %d (%.1f%%)\n"
                        "  first team correct:   %d (%.1f%%)\n"
                        "  actual player's predicted cycles == actual cycles: %d (%.1f%%)\n"
                        "  actual player's predicted cycles <= actual cycles: %d (%.1f%%)\n"
                        "  actual player within 1 cycle of the predicted fastest: %d (%.1f%%)\n",
                        r.events.size(), r.correct, pct(r.correct), r.team_correct,
                        pct(r.team_correct), r.exact_cycles, pct(r.exact_cycles), r.not_too_slow,
                        pct(r.not_too_slow), r.near_fastest, pct(r.near_fastest));
  absl::StrAppendFormat(&out,
                        "  misses: %d model too slow for the actual player (kickable %d, kick %d, "
                        "tackle %d, catch %d), %d ties, %d predicted player did not take it "
                        "(%d of them left team)\n",
                        r.miss_model_slow, r.miss_slow_by_touch[0], r.miss_slow_by_touch[1],
                        r.miss_slow_by_touch[2], r.miss_slow_by_touch[3], r.miss_tie,
                        r.miss_not_taken, r.miss_not_taken_ours);
  if (list_misses || list_all) {
    for (const Event& e : r.events) {
      const bool slow = e.actual_predicted_cycles > e.actual_cycles;
      if (e.correct() && !slow && !list_all) continue;
      absl::StrAppendFormat(&out,
                            "  %s t=%d kicker %c%d: predicted %c%d in %d%s (tied %d), actual %c%d "
                            "in %d (predicted %d) by %s at %.2f m\n",
                            !e.correct() ? "miss"
                            : slow       ? "slow"
                                         : "hit",
                            e.cycle, e.kicker_side, e.kicker_unum, e.predicted_side,
                            e.predicted_unum, e.predicted_cycles,
                            e.predicted_by_tackle ? " by tackle" : "", e.tied, e.actual_side,
                            e.actual_unum, e.actual_cycles, e.actual_predicted_cycles,
                            TouchName(e.touch), e.touch_dist);
    }
  }
  return out;
}

}  // namespace intercept_eval
}  // namespace ss2d
