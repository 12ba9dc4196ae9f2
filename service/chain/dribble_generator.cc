#include "service/chain/dribble_generator.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "service/chain/reach_check.h"

namespace ss2d::chain {
namespace {

constexpr int kMaxDash = 32;

}  // namespace

DribbleGenerator::DribbleGenerator(const ChainModels& models)
    : DribbleGenerator(models, Options()) {}

DribbleGenerator::DribbleGenerator(const ChainModels& models, const Options& options)
    : models_(models), options_(options) {
  options_.max_dash = std::clamp(options_.max_dash, 1, kMaxDash);
  options_.min_dash = std::clamp(options_.min_dash, 1, options_.max_dash);
  options_.dash_step = std::max(1, options_.dash_step);
  options_.directions = std::max(1, options_.directions);
  options_.deep_directions = std::max(1, options_.deep_directions);
}

void DribbleGenerator::Generate(const PredictState& state, int depth,
                                std::vector<CooperativeAction>* out) const {
  if (depth >= options_.max_depth) return;
  const PlayerSnap* h = state.holder();
  if (h == nullptr) return;
  const ServerParam& sp = models_.server();
  const TypeModels& tm = models_.type(h->type_id);
  const PlayerModel& body = tm.body;
  const BallModel& ballm = models_.ball();
  const double ahead =
      tm.type.player_size + sp.ball_size + options_.trap_margin_factor * tm.type.kickable_margin;
  const double effort = tm.type.effort_max;
  const Vector2D ball = state.ball_pos;

  // The kick cycle: the holder only drifts.
  const BodyKinematics after_kick = body.Step({h->pos, h->vel, h->body});
  std::array<Vector2D, kMaxDash + 1> pos{};

  const int directions = state.exact ? options_.directions : options_.deep_directions;
  for (int k = 0; k < directions; ++k) {
    const double rel = NormalizeAngle(360.0 * k / directions);
    const double dir = NormalizeAngle(h->body + rel);
    const int turns =
        std::abs(rel) < 1e-9 ? 0 : body.TurnCycles(std::abs(rel), after_kick.vel.Length());
    if (turns > options_.max_turns) continue;
    BodyKinematics b = after_kick;
    for (int t = 0; t < turns; ++t) b = body.Step(b);
    b.body = dir;
    pos[0] = b.pos;
    for (int n = 1; n <= options_.max_dash; ++n) {
      b = body.StepDash(b, sp.max_dash_power, 0.0, effort);
      pos[static_cast<size_t>(n)] = b.pos;
    }
    for (int n = options_.max_dash; n >= options_.min_dash; n -= options_.dash_step) {
      const Vector2D trap = pos[static_cast<size_t>(n)] + Vector2D::Polar(ahead, dir);
      if (!InsidePitch(sp, trap, options_.pitch_margin)) continue;
      const int cycles = 1 + turns + n;
      const Vector2D diff = trap - ball;
      const double dist = diff.Length();
      const double speed = ballm.FirstSpeedForDistance(dist, cycles);
      const Vector2D vel = dist > 1e-9 ? diff * (speed / dist) : Vector2D();
      FirstStep first;
      if (state.exact) {
        KickGeometry g{h->pos, h->body, ball, state.ball_vel};
        const std::optional<KickCommand> cmd = tm.kick.KickForVelocity(g, vel);
        if (!cmd) continue;
        // The kicked ball must not run into the holder in the kick cycle.
        if ((ball + vel).Dist(after_kick.pos) < tm.type.player_size + sp.ball_size) continue;
        first.type = FirstStep::Type::kKick;
        first.kick = *cmd;
      } else if (speed > tm.typical_one_kick_speed) {
        continue;
      }
      const int horizon = cycles + options_.opponent_margin;
      const OpponentReach reach =
          FirstOpponentReach(models_, state, {ball, vel}, horizon + kSafetyWindow);
      if (reach.cycles <= horizon) continue;

      CooperativeAction a;
      a.kind = ActionKind::kDribble;
      a.kicker_unum = h->unum;
      a.receiver_unum = h->unum;
      a.ball_start = ball;
      a.target = trap;
      a.first_ball_speed = speed;
      a.kick_count = 1;
      a.ball_cycles = cycles;
      a.duration_cycles = cycles;
      a.dash_dir = dir;
      a.turn_count = turns;
      a.dash_count = n;
      a.opponent_margin = std::min(reach.cycles - cycles, 100);
      a.safety =
          reach.cycles >= InterceptResult::kNever ? 1.0 : SafetyFromMargin(a.opponent_margin);
      a.first_step = first;
      out->push_back(a);
      break;  // the longest safe dribble of this direction
    }
  }
}

}  // namespace ss2d::chain
