#include "service/world/param_convert.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "absl/status/status.h"

namespace ss2d {
namespace {

namespace pb = brain::v1;

// Collects the first validation failure; later checks are no-ops.
class Checker {
 public:
  explicit Checker(std::string where) : where_(std::move(where)) {}

  // Requires a finite `v` in [lo, hi] (open ends when `open`).
  void Range(const char* name, double v, double lo, double hi, bool open_lo = false,
             bool open_hi = false) {
    if (!status_.ok()) return;
    const bool ok =
        std::isfinite(v) && (open_lo ? v > lo : v >= lo) && (open_hi ? v < hi : v <= hi);
    if (!ok) {
      status_ = absl::InvalidArgumentError(
          where_ + "." + name + " = " + std::to_string(v) + " is outside " + (open_lo ? "(" : "[") +
          std::to_string(lo) + ", " + std::to_string(hi) + (open_hi ? ")" : "]"));
    }
  }
  void Fail(const std::string& what) {
    if (status_.ok()) status_ = absl::InvalidArgumentError(where_ + ": " + what);
  }
  const absl::Status& status() const { return status_; }

 private:
  std::string where_;
  absl::Status status_;
};

constexpr double kBig = 1e9;  // an upper bound for "any sane positive value"

// Copies an optional proto field into `dst` when present.
#define SS2D_COPY(proto_field, dst)                   \
  do {                                                \
    if (p.has_##proto_field()) dst = p.proto_field(); \
  } while (false)

// Copies an optional numeric proto field into an int `dst` (rounded) when
// present and finite; a non-finite value is reported by the range check.
template <typename T>
int RoundToInt(T v) {
  if (!std::isfinite(static_cast<double>(v))) return 0;
  const double c = std::clamp(static_cast<double>(v), -1e9, 1e9);
  return static_cast<int>(std::lround(c));
}

}  // namespace

absl::StatusOr<ServerParam> ServerParamFromProto(const pb::ServerParam& p) {
  ServerParam sp;
  Checker c("server_param");
  SS2D_COPY(goal_width, sp.goal_width);
  SS2D_COPY(ball_size, sp.ball_size);
  SS2D_COPY(ball_decay, sp.ball_decay);
  SS2D_COPY(ball_rand, sp.ball_rand);
  SS2D_COPY(ball_speed_max, sp.ball_speed_max);
  SS2D_COPY(ball_accel_max, sp.ball_accel_max);
  SS2D_COPY(stopped_ball_vel, sp.stopped_ball_vel);
  SS2D_COPY(player_size, sp.player_size);
  SS2D_COPY(player_decay, sp.player_decay);
  SS2D_COPY(player_rand, sp.player_rand);
  SS2D_COPY(player_accel_max, sp.player_accel_max);
  SS2D_COPY(player_speed_max, sp.player_speed_max);
  SS2D_COPY(inertia_moment, sp.inertia_moment);
  SS2D_COPY(kickable_margin, sp.kickable_margin);
  SS2D_COPY(kick_rand, sp.kick_rand);
  SS2D_COPY(maxpower, sp.max_power);
  SS2D_COPY(minpower, sp.min_power);
  SS2D_COPY(max_dash_power, sp.max_dash_power);
  SS2D_COPY(min_dash_power, sp.min_dash_power);
  SS2D_COPY(max_dash_angle, sp.max_dash_angle);
  SS2D_COPY(min_dash_angle, sp.min_dash_angle);
  SS2D_COPY(dash_angle_step, sp.dash_angle_step);
  SS2D_COPY(side_dash_rate, sp.side_dash_rate);
  SS2D_COPY(back_dash_rate, sp.back_dash_rate);
  SS2D_COPY(maxmoment, sp.max_moment);
  SS2D_COPY(minmoment, sp.min_moment);
  SS2D_COPY(maxneckmoment, sp.max_neck_moment);
  SS2D_COPY(minneckmoment, sp.min_neck_moment);
  SS2D_COPY(maxneckang, sp.max_neck_angle);
  SS2D_COPY(minneckang, sp.min_neck_angle);
  SS2D_COPY(kick_power_rate, sp.kick_power_rate);
  SS2D_COPY(dash_power_rate, sp.dash_power_rate);
  SS2D_COPY(stamina_max, sp.stamina_max);
  SS2D_COPY(stamina_inc_max, sp.stamina_inc_max);
  SS2D_COPY(stamina_capacity, sp.stamina_capacity);
  SS2D_COPY(extra_stamina, sp.extra_stamina);
  SS2D_COPY(recover_dec_thr, sp.recover_dec_thr);
  SS2D_COPY(recover_dec, sp.recover_dec);
  SS2D_COPY(recover_min, sp.recover_min);
  SS2D_COPY(recover_init, sp.recover_init);
  SS2D_COPY(effort_dec_thr, sp.effort_dec_thr);
  SS2D_COPY(effort_dec, sp.effort_dec);
  SS2D_COPY(effort_inc_thr, sp.effort_inc_thr);
  SS2D_COPY(effort_inc, sp.effort_inc);
  SS2D_COPY(effort_min, sp.effort_min);
  SS2D_COPY(effort_init, sp.effort_init);
  SS2D_COPY(tackle_dist, sp.tackle_dist);
  SS2D_COPY(tackle_back_dist, sp.tackle_back_dist);
  SS2D_COPY(tackle_width, sp.tackle_width);
  SS2D_COPY(tackle_exponent, sp.tackle_exponent);
  SS2D_COPY(foul_exponent, sp.foul_exponent);
  SS2D_COPY(tackle_power_rate, sp.tackle_power_rate);
  SS2D_COPY(max_tackle_power, sp.max_tackle_power);
  SS2D_COPY(max_back_tackle_power, sp.max_back_tackle_power);
  SS2D_COPY(tackle_rand_factor, sp.tackle_rand_factor);
  SS2D_COPY(catchable_area_l, sp.catchable_area_l);
  SS2D_COPY(catchable_area_w, sp.catchable_area_w);
  SS2D_COPY(catch_probability, sp.catch_probability);
  SS2D_COPY(max_catch_angle, sp.max_catch_angle);
  SS2D_COPY(min_catch_angle, sp.min_catch_angle);
  SS2D_COPY(visible_angle, sp.visible_angle);
  SS2D_COPY(visible_distance, sp.visible_distance);
  SS2D_COPY(quantize_step, sp.quantize_step);
  SS2D_COPY(quantize_step_l, sp.quantize_step_l);
  SS2D_COPY(audio_cut_dist, sp.audio_cut_dist);
  SS2D_COPY(offside_active_area_size, sp.offside_active_area_size);
  SS2D_COPY(offside_kick_margin, sp.offside_kick_margin);
  SS2D_COPY(use_offside, sp.use_offside);
  SS2D_COPY(synch_mode, sp.synch_mode);
  SS2D_COPY(fullstate_l, sp.fullstate_l);
  SS2D_COPY(fullstate_r, sp.fullstate_r);

  // Integer-valued parameters (sent as numbers); checked before rounding.
  struct IntField {
    const char* name;
    bool present;
    double value;
    double lo, hi;
    int* dst;
  };
  const IntField ints[] = {
      {"tackle_cycles", p.has_tackle_cycles(), p.tackle_cycles(), 0, 1000, &sp.tackle_cycles},
      {"catch_ban_cycle", p.has_catch_ban_cycle(), p.catch_ban_cycle(), 0, 1000,
       &sp.catch_ban_cycle},
      {"goalie_max_moves", p.has_goalie_max_moves(), p.goalie_max_moves(), 0, 1000,
       &sp.goalie_max_moves},
      {"say_msg_size", p.has_say_msg_size(), p.say_msg_size(), 0, 8192, &sp.say_msg_size},
      {"nr_normal_halfs", p.has_nr_normal_halfs(), p.nr_normal_halfs(), 0, 100,
       &sp.nr_normal_halfs},
      {"simulator_step", p.has_simulator_step(), p.simulator_step(), 1, 10000,
       &sp.simulator_step_ms},
      {"synch_offset", p.has_synch_offset(), p.synch_offset(), 0, 10000, &sp.synch_offset_ms},
      {"drop_ball_time", p.has_drop_ball_time(), p.drop_ball_time(), 0, 1e6, &sp.drop_ball_time},
  };
  for (const IntField& f : ints) {
    if (!f.present) continue;
    c.Range(f.name, f.value, f.lo, f.hi);
    *f.dst = RoundToInt(f.value);
  }
  if (p.has_half_time()) {
    // Seconds; the server allows -1 style "no limit" values only via 0 here.
    c.Range("half_time", p.half_time(), 0, 1e6);
    if (c.status().ok()) {
      sp.half_time_cycles =
          RoundToInt(p.half_time() * 1000.0 / static_cast<double>(sp.simulator_step_ms));
    }
  }

  // Ranges.
  c.Range("goal_width", sp.goal_width, 0, sp.pitch_width, true);
  c.Range("ball_size", sp.ball_size, 0, 10, true);
  c.Range("ball_decay", sp.ball_decay, 0, 1, true, true);
  c.Range("ball_rand", sp.ball_rand, 0, 1);
  c.Range("ball_speed_max", sp.ball_speed_max, 0, kBig, true);
  c.Range("ball_accel_max", sp.ball_accel_max, 0, kBig, true);
  c.Range("stopped_ball_vel", sp.stopped_ball_vel, 0, kBig);
  c.Range("player_size", sp.player_size, 0, 10, true);
  c.Range("player_decay", sp.player_decay, 0, 1, true, true);
  c.Range("player_rand", sp.player_rand, 0, 1);
  c.Range("player_accel_max", sp.player_accel_max, 0, kBig, true);
  c.Range("player_speed_max", sp.player_speed_max, 0, kBig, true);
  c.Range("inertia_moment", sp.inertia_moment, 0, kBig);
  c.Range("kickable_margin", sp.kickable_margin, 0, 10, true);
  c.Range("kick_rand", sp.kick_rand, 0, kBig);
  c.Range("maxpower", sp.max_power, 0, kBig, true);
  c.Range("minpower", sp.min_power, -kBig, sp.max_power);
  c.Range("max_dash_power", sp.max_dash_power, 0, kBig, true);
  c.Range("min_dash_power", sp.min_dash_power, -kBig, sp.max_dash_power);
  c.Range("max_dash_angle", sp.max_dash_angle, -360, 360);
  c.Range("min_dash_angle", sp.min_dash_angle, -360, sp.max_dash_angle);
  c.Range("dash_angle_step", sp.dash_angle_step, 0, 360);
  c.Range("side_dash_rate", sp.side_dash_rate, 0, 1);
  c.Range("back_dash_rate", sp.back_dash_rate, 0, 1);
  c.Range("maxmoment", sp.max_moment, 0, 360, true);
  c.Range("minmoment", sp.min_moment, -360, sp.max_moment);
  c.Range("maxneckmoment", sp.max_neck_moment, 0, 360, true);
  c.Range("minneckmoment", sp.min_neck_moment, -360, sp.max_neck_moment);
  c.Range("maxneckang", sp.max_neck_angle, 0, 180);
  c.Range("minneckang", sp.min_neck_angle, -180, sp.max_neck_angle);
  c.Range("kick_power_rate", sp.kick_power_rate, 0, 10, true);
  c.Range("dash_power_rate", sp.dash_power_rate, 0, 10, true);
  c.Range("stamina_max", sp.stamina_max, 0, kBig, true);
  c.Range("stamina_inc_max", sp.stamina_inc_max, 0, kBig);
  c.Range("stamina_capacity", sp.stamina_capacity, -1, kBig);
  c.Range("extra_stamina", sp.extra_stamina, 0, kBig);
  c.Range("recover_dec_thr", sp.recover_dec_thr, 0, 1);
  c.Range("recover_dec", sp.recover_dec, 0, 1);
  c.Range("recover_min", sp.recover_min, 0, 1);
  c.Range("recover_init", sp.recover_init, 0, 1);
  c.Range("effort_dec_thr", sp.effort_dec_thr, 0, 1);
  c.Range("effort_dec", sp.effort_dec, 0, 1);
  c.Range("effort_inc_thr", sp.effort_inc_thr, 0, 1);
  c.Range("effort_inc", sp.effort_inc, 0, 1);
  c.Range("effort_min", sp.effort_min, 0, 1);
  c.Range("effort_init", sp.effort_init, 0, 1);
  c.Range("tackle_dist", sp.tackle_dist, 0, kBig);
  c.Range("tackle_back_dist", sp.tackle_back_dist, 0, kBig);
  c.Range("tackle_width", sp.tackle_width, 0, kBig, true);
  c.Range("tackle_exponent", sp.tackle_exponent, 0, kBig);
  c.Range("foul_exponent", sp.foul_exponent, 0, kBig);
  c.Range("tackle_power_rate", sp.tackle_power_rate, 0, kBig);
  c.Range("max_tackle_power", sp.max_tackle_power, 0, kBig);
  c.Range("max_back_tackle_power", sp.max_back_tackle_power, 0, kBig);
  c.Range("tackle_rand_factor", sp.tackle_rand_factor, 0, kBig);
  c.Range("catchable_area_l", sp.catchable_area_l, 0, kBig);
  c.Range("catchable_area_w", sp.catchable_area_w, 0, kBig);
  c.Range("catch_probability", sp.catch_probability, 0, 1);
  c.Range("max_catch_angle", sp.max_catch_angle, -360, 360);
  c.Range("min_catch_angle", sp.min_catch_angle, -360, sp.max_catch_angle);
  c.Range("visible_angle", sp.visible_angle, 0, 360, true);
  c.Range("visible_distance", sp.visible_distance, 0, kBig);
  c.Range("quantize_step", sp.quantize_step, 0, kBig);
  c.Range("quantize_step_l", sp.quantize_step_l, 0, kBig);
  c.Range("audio_cut_dist", sp.audio_cut_dist, 0, kBig);
  c.Range("offside_active_area_size", sp.offside_active_area_size, 0, kBig);
  c.Range("offside_kick_margin", sp.offside_kick_margin, 0, kBig);
  if (!c.status().ok()) return c.status();
  return sp;
}

absl::StatusOr<PlayerType> PlayerTypeFromProto(const pb::PlayerType& p, const ServerParam& sp) {
  PlayerType t;
  // Absent fields fall back to the server's defaults.
  t.player_speed_max = sp.player_speed_max;
  t.stamina_inc_max = sp.stamina_inc_max;
  t.player_decay = sp.player_decay;
  t.inertia_moment = sp.inertia_moment;
  t.dash_power_rate = sp.dash_power_rate;
  t.player_size = sp.player_size;
  t.kickable_margin = sp.kickable_margin;
  t.kick_rand = sp.kick_rand;
  t.extra_stamina = sp.extra_stamina;
  t.kick_power_rate = sp.kick_power_rate;
  SS2D_COPY(id, t.id);
  SS2D_COPY(player_speed_max, t.player_speed_max);
  SS2D_COPY(stamina_inc_max, t.stamina_inc_max);
  SS2D_COPY(player_decay, t.player_decay);
  SS2D_COPY(inertia_moment, t.inertia_moment);
  SS2D_COPY(dash_power_rate, t.dash_power_rate);
  SS2D_COPY(player_size, t.player_size);
  SS2D_COPY(kickable_margin, t.kickable_margin);
  SS2D_COPY(kick_rand, t.kick_rand);
  SS2D_COPY(extra_stamina, t.extra_stamina);
  SS2D_COPY(effort_max, t.effort_max);
  SS2D_COPY(effort_min, t.effort_min);
  SS2D_COPY(kick_power_rate, t.kick_power_rate);
  SS2D_COPY(foul_detect_probability, t.foul_detect_probability);
  SS2D_COPY(catchable_area_l_stretch, t.catchable_area_l_stretch);

  Checker c("player_type[" + std::to_string(t.id) + "]");
  if (t.id < 0 || t.id >= kMaxPlayerTypes) c.Fail("id " + std::to_string(t.id) + " out of range");
  c.Range("player_speed_max", t.player_speed_max, 0, kBig, true);
  c.Range("stamina_inc_max", t.stamina_inc_max, 0, kBig);
  c.Range("player_decay", t.player_decay, 0, 1, true, true);
  c.Range("inertia_moment", t.inertia_moment, 0, kBig);
  c.Range("dash_power_rate", t.dash_power_rate, 0, 10, true);
  c.Range("player_size", t.player_size, 0, 10, true);
  c.Range("kickable_margin", t.kickable_margin, 0, 10, true);
  c.Range("kick_rand", t.kick_rand, 0, kBig);
  c.Range("extra_stamina", t.extra_stamina, 0, kBig);
  c.Range("effort_max", t.effort_max, 0, 1, true);
  c.Range("effort_min", t.effort_min, 0, t.effort_max, true);
  c.Range("kick_power_rate", t.kick_power_rate, 0, 10, true);
  c.Range("foul_detect_probability", t.foul_detect_probability, 0, 1);
  c.Range("catchable_area_l_stretch", t.catchable_area_l_stretch, 0, 10, true);
  if (!c.status().ok()) return c.status();
  return t.Derive(sp);
}

#undef SS2D_COPY

absl::StatusOr<MatchParams> MatchParamsFromProto(const pb::InitParams& init) {
  MatchParams mp;
  absl::StatusOr<ServerParam> sp = ServerParamFromProto(init.server_param());
  if (!sp.ok()) return sp.status();
  mp.server = *sp;

  const int n = init.player_types_size();
  if (n > kMaxPlayerTypes) {
    return absl::InvalidArgumentError("too many player types: " + std::to_string(n) + " > " +
                                      std::to_string(kMaxPlayerTypes));
  }
  const pb::PlayerParam& pp = init.player_param();
  if (n > 0 && pp.has_player_types() && pp.player_types() != static_cast<double>(n)) {
    return absl::InvalidArgumentError(
        "player_param.player_types = " + std::to_string(pp.player_types()) + " but " +
        std::to_string(n) + " player_type messages");
  }
  if (n == 0) {
    pb::PlayerType def;
    def.set_id(0);
    absl::StatusOr<PlayerType> t = PlayerTypeFromProto(def, mp.server);
    if (!t.ok()) return t.status();
    mp.types.push_back(*t);
    return mp;
  }
  mp.types.resize(static_cast<size_t>(n));
  std::vector<bool> seen(static_cast<size_t>(n), false);
  for (const pb::PlayerType& proto : init.player_types()) {
    if (!proto.has_id()) return absl::InvalidArgumentError("player_type without an id");
    if (proto.id() < 0 || proto.id() >= n) {
      return absl::InvalidArgumentError("player_type id " + std::to_string(proto.id()) +
                                        " outside 0.." + std::to_string(n - 1));
    }
    const size_t idx = static_cast<size_t>(proto.id());
    if (seen[idx]) {
      return absl::InvalidArgumentError("duplicate player_type id " + std::to_string(proto.id()));
    }
    seen[idx] = true;
    absl::StatusOr<PlayerType> t = PlayerTypeFromProto(proto, mp.server);
    if (!t.ok()) return t.status();
    mp.types[idx] = *t;
  }
  return mp;
}

}  // namespace ss2d
