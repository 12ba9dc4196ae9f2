#include "service/chain/pass_generator.h"

#include <algorithm>
#include <cmath>

#include "service/chain/pass_course.h"
#include "service/chain/reach_check.h"

namespace ss2d::chain {

PassGenerator::PassGenerator(const ChainModels& models) : PassGenerator(models, Options()) {}

PassGenerator::PassGenerator(const ChainModels& models, const Options& options)
    : models_(models), options_(options) {}

bool PassGenerator::Eligible(const PredictState& state, const PlayerSnap& r) const {
  if (r.unum <= 0 || r.unum == state.holder_unum || r.tackling) return false;
  if (r.pos.Dist(state.ball_pos) > options_.max_receiver_dist) return false;
  if (r.pos.x > state.offside_line_x) return false;
  const ServerParam& sp = models_.server();
  if (r.goalie && r.pos.x < -sp.pitch_length * 0.5 + sp.penalty_area_length &&
      std::abs(r.pos.y) < sp.penalty_area_width * 0.5) {
    return false;
  }
  return true;
}

void PassGenerator::Generate(const PredictState& state, int depth,
                             std::vector<CooperativeAction>* out) const {
  if (depth >= options_.max_depth) return;
  const PlayerSnap* kicker = state.holder();
  if (kicker == nullptr) return;
  const ServerParam& sp = models_.server();
  const double max_travel = models_.ball().MaxTravelDistance(models_.ball().speed_max());
  const double max_dist = options_.max_dist_factor * max_travel;
  const double through_max_dist = options_.through_max_dist_factor * max_travel;
  const bool lead_through = depth < options_.lead_through_max_depth;
  const Vector2D ball = state.ball_pos;

  for (int i = 0; i < state.num_teammates; ++i) {
    const PlayerSnap& r = state.teammates[static_cast<size_t>(i)];
    if (!Eligible(state, r)) continue;
    const TypeModels& rt = models_.type(r.type_id);
    // Where the receiver's drift takes it (HB: the inertia final point).
    const Vector2D home = state.exact ? rt.body.InertiaFinalPos(r.pos, r.vel) : r.pos;

    CooperativeAction a;
    if (options_.direct) {
      const double d = home.Dist(ball);
      if (d >= options_.direct_min_dist_kickable_factor * rt.type.kickable_area && d <= max_dist &&
          InsidePitch(sp, home, 0.0)) {
        PassCourseRequest req;
        req.pass_kind = PassKind::kDirect;
        req.target = home;
        req.receiver_cycles = 0;
        req.step_range = options_.direct_step_range;
        req.min_first_speed = options_.min_first_speed;
        req.max_receive_speed = options_.direct_max_receive_speed;
        req.opponent_margin = options_.opponent_margin;
        if (CheckPassCourse(models_, state, *kicker, r, req, &a)) out->push_back(a);
      }
    }
    if (!lead_through) continue;

    const size_t begin = out->size();
    auto try_point = [&](PassKind kind, const Vector2D& target, double min_dist, double max_d,
                         int range, double min_speed) {
      const double d = target.Dist(ball);
      if (d < min_dist || d > max_d || !InsidePitch(sp, target, options_.pitch_margin)) return;
      PassCourseRequest req;
      req.pass_kind = kind;
      req.target = target;
      req.receiver_cycles = CyclesToPoint(models_, r, true, target);
      if (req.receiver_cycles >= InterceptResult::kNever) return;
      req.step_range = range;
      req.min_first_speed = min_speed;
      req.max_receive_speed = options_.max_receive_speed;
      req.opponent_margin = options_.opponent_margin;
      if (CheckPassCourse(models_, state, *kicker, r, req, &a)) out->push_back(a);
    };
    if (options_.lead) {
      for (int ring = 1; ring <= options_.lead_rings; ++ring) {
        const double rad = options_.lead_ring_step * ring;
        for (int k = 0; k < options_.lead_angles; ++k) {
          const double ang = 360.0 * k / options_.lead_angles;
          try_point(PassKind::kLead, home + Vector2D::Polar(rad, ang), options_.lead_min_dist,
                    max_dist, options_.lead_step_range, options_.min_first_speed);
        }
      }
    }
    if (options_.through) {
      for (int k = 0; k < options_.through_angles; ++k) {
        const double ang = options_.through_angles == 1 ? 0.0
                                                        : -options_.through_half_angle +
                                                              2.0 * options_.through_half_angle *
                                                                  k / (options_.through_angles - 1);
        for (double move = options_.through_min_move; move <= options_.through_max_move + 1e-9;
             move += options_.through_move_step) {
          try_point(PassKind::kThrough, home + Vector2D::Polar(move, ang),
                    options_.through_min_dist, through_max_dist, options_.through_step_range,
                    options_.through_min_first_speed);
        }
      }
    }
    // Keep the best max_per_receiver lead/through passes of this receiver.
    const size_t added = out->size() - begin;
    const size_t keep = static_cast<size_t>(std::max(0, options_.max_per_receiver));
    if (added > keep) {
      auto score = [](const CooperativeAction& c) { return c.target.x + 10.0 * c.safety; };
      std::partial_sort(out->begin() + static_cast<std::ptrdiff_t>(begin),
                        out->begin() + static_cast<std::ptrdiff_t>(begin + keep), out->end(),
                        [&](const CooperativeAction& x, const CooperativeAction& y) {
                          const double sx = score(x), sy = score(y);
                          if (sx != sy) return sx > sy;
                          if (x.target.x != y.target.x) return x.target.x > y.target.x;
                          return x.target.y > y.target.y;
                        });
      out->resize(begin + keep);
    }
  }
}

}  // namespace ss2d::chain
